meta:
  last_updated: 2024-03-01_10-00-00
metric_map: library_floor1
name: library_example
nodes:
- meta:
    map: library_floor1
    node: ChargingPoint
    pointset: library_example
  node:
    edges:
    - action: undocking
      action_type: move_base_msgs/MoveBaseGoal
      config: []
      edge_id: ChargingPoint_Corridor1
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: Corridor1
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: ChargingPoint
    parent_frame: map
    pose:
      orientation:
        w: 1.0
        x: 0.0
        y: 0.0
        z: 0.0
      position:
        x: 0.0
        y: 0.0
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: 'True'
    restrictions_runtime: 'True'
    verts:
    - x: 0.692909649383
      y: 0.287012574274
    - x: 0.287012574274
      y: 0.692909649383
    - x: -0.287012574274
      y: 0.692909649383
    - x: -0.692909649383
      y: 0.287012574274
    - x: -0.692909649383
      y: -0.287012574274
    - x: -0.287012574274
      y: -0.692909649383
    - x: 0.287012574274
      y: -0.692909649383
    - x: 0.692909649383
      y: -0.287012574274
- meta:
    map: library_floor1
    node: Corridor1
    pointset: library_example
  node:
    edges:
    - action: docking
      action_type: move_base_msgs/MoveBaseGoal
      config: []
      edge_id: Corridor1_ChargingPoint
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: ChargingPoint
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: move_base
      action_type: move_base_msgs/MoveBaseGoal
      config: []
      edge_id: Corridor1_Corridor2
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: Corridor2
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: move_base
      action_type: move_base_msgs/MoveBaseGoal
      config:
      - name: max_vel_x
        namespace: move_base/DWAPlannerROS
        value: 0.4
      edge_id: Corridor1_WayPoint1
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint1
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: Corridor1
    parent_frame: map
    pose:
      orientation:
        w: 1.0
        x: 0.0
        y: 0.0
        z: 0.0
      position:
        x: 2.0
        y: 0.0
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: 'True'
    restrictions_runtime: 'True'
    verts:
    - x: 0.692909649383
      y: 0.287012574274
    - x: 0.287012574274
      y: 0.692909649383
    - x: -0.287012574274
      y: 0.692909649383
    - x: -0.692909649383
      y: 0.287012574274
    - x: -0.692909649383
      y: -0.287012574274
    - x: -0.287012574274
      y: -0.692909649383
    - x: 0.287012574274
      y: -0.692909649383
    - x: 0.692909649383
      y: -0.287012574274
- meta:
    map: library_floor1
    node: Corridor2
    pointset: library_example
  node:
    edges:
    - action: move_base
      action_type: move_base_msgs/MoveBaseGoal
      config: []
      edge_id: Corridor2_Corridor1
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: Corridor1
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: move_base
      action_type: move_base_msgs/MoveBaseGoal
      config: []
      edge_id: Corridor2_Corridor3
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: Corridor3
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: move_base
      action_type: move_base_msgs/MoveBaseGoal
      config:
      - name: max_vel_x
        namespace: move_base/DWAPlannerROS
        value: 0.4
      edge_id: Corridor2_WayPoint3
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint3
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: Corridor2
    parent_frame: map
    pose:
      orientation:
        w: 1.0
        x: 0.0
        y: 0.0
        z: 0.0
      position:
        x: 6.0
        y: 0.0
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: 'True'
    restrictions_runtime: 'True'
    verts:
    - x: 0.692909649383
      y: 0.287012574274
    - x: 0.287012574274
      y: 0.692909649383
    - x: -0.287012574274
      y: 0.692909649383
    - x: -0.692909649383
      y: 0.287012574274
    - x: -0.692909649383
      y: -0.287012574274
    - x: -0.287012574274
      y: -0.692909649383
    - x: 0.287012574274
      y: -0.692909649383
    - x: 0.692909649383
      y: -0.287012574274
- meta:
    map: library_floor1
    node: Corridor3
    pointset: library_example
  node:
    edges:
    - action: move_base
      action_type: move_base_msgs/MoveBaseGoal
      config: []
      edge_id: Corridor3_Corridor2
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: Corridor2
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: move_base
      action_type: move_base_msgs/MoveBaseGoal
      config:
      - name: max_vel_x
        namespace: move_base/DWAPlannerROS
        value: 0.2
      edge_id: Corridor3_Entrance-Door
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: Entrance-Door
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: move_base
      action_type: move_base_msgs/MoveBaseGoal
      config:
      - name: max_vel_x
        namespace: move_base/DWAPlannerROS
        value: 0.4
      edge_id: Corridor3_WayPoint5
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint5
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: Corridor3
    parent_frame: map
    pose:
      orientation:
        w: 1.0
        x: 0.0
        y: 0.0
        z: 0.0
      position:
        x: 10.0
        y: 0.0
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: 'True'
    restrictions_runtime: 'True'
    verts:
    - x: 0.692909649383
      y: 0.287012574274
    - x: 0.287012574274
      y: 0.692909649383
    - x: -0.287012574274
      y: 0.692909649383
    - x: -0.692909649383
      y: 0.287012574274
    - x: -0.692909649383
      y: -0.287012574274
    - x: -0.287012574274
      y: -0.692909649383
    - x: 0.287012574274
      y: -0.692909649383
    - x: 0.692909649383
      y: -0.287012574274
- meta:
    map: library_floor1
    node: WayPoint1
    pointset: library_example
  node:
    edges:
    - action: move_base
      action_type: move_base_msgs/MoveBaseGoal
      config:
      - name: max_vel_x
        namespace: move_base/DWAPlannerROS
        value: 0.4
      edge_id: WayPoint1_Corridor1
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: Corridor1
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: move_base
      action_type: move_base_msgs/MoveBaseGoal
      config:
      - name: max_vel_x
        namespace: move_base/DWAPlannerROS
        value: 0.4
      edge_id: WayPoint1_WayPoint2
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint2
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: WayPoint1
    parent_frame: map
    pose:
      orientation:
        w: 1.0
        x: 0.0
        y: 0.0
        z: 0.0
      position:
        x: 2.0
        y: 2.5
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: 'True'
    restrictions_runtime: 'True'
    verts:
    - x: 0.692909649383
      y: 0.287012574274
    - x: 0.287012574274
      y: 0.692909649383
    - x: -0.287012574274
      y: 0.692909649383
    - x: -0.692909649383
      y: 0.287012574274
    - x: -0.692909649383
      y: -0.287012574274
    - x: -0.287012574274
      y: -0.692909649383
    - x: 0.287012574274
      y: -0.692909649383
    - x: 0.692909649383
      y: -0.287012574274
- meta:
    map: library_floor1
    node: WayPoint2
    pointset: library_example
  node:
    edges:
    - action: move_base
      action_type: move_base_msgs/MoveBaseGoal
      config:
      - name: max_vel_x
        namespace: move_base/DWAPlannerROS
        value: 0.4
      edge_id: WayPoint2_WayPoint1
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint1
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: move_base
      action_type: move_base_msgs/MoveBaseGoal
      config:
      - name: max_vel_x
        namespace: move_base/DWAPlannerROS
        value: 0.3
      edge_id: WayPoint2_WayPoint4
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint4
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: WayPoint2
    parent_frame: map
    pose:
      orientation:
        w: 1.0
        x: 0.0
        y: 0.0
        z: 0.0
      position:
        x: 2.0
        y: 5.0
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: 'True'
    restrictions_runtime: 'True'
    verts:
    - x: 0.692909649383
      y: 0.287012574274
    - x: 0.287012574274
      y: 0.692909649383
    - x: -0.287012574274
      y: 0.692909649383
    - x: -0.692909649383
      y: 0.287012574274
    - x: -0.692909649383
      y: -0.287012574274
    - x: -0.287012574274
      y: -0.692909649383
    - x: 0.287012574274
      y: -0.692909649383
    - x: 0.692909649383
      y: -0.287012574274
- meta:
    map: library_floor1
    node: WayPoint3
    pointset: library_example
  node:
    edges:
    - action: move_base
      action_type: move_base_msgs/MoveBaseGoal
      config:
      - name: max_vel_x
        namespace: move_base/DWAPlannerROS
        value: 0.4
      edge_id: WayPoint3_Corridor2
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: Corridor2
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: move_base
      action_type: move_base_msgs/MoveBaseGoal
      config:
      - name: max_vel_x
        namespace: move_base/DWAPlannerROS
        value: 0.4
      edge_id: WayPoint3_WayPoint4
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint4
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: WayPoint3
    parent_frame: map
    pose:
      orientation:
        w: 1.0
        x: 0.0
        y: 0.0
        z: 0.0
      position:
        x: 6.0
        y: 2.5
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: 'True'
    restrictions_runtime: 'True'
    verts:
    - x: 0.692909649383
      y: 0.287012574274
    - x: 0.287012574274
      y: 0.692909649383
    - x: -0.287012574274
      y: 0.692909649383
    - x: -0.692909649383
      y: 0.287012574274
    - x: -0.692909649383
      y: -0.287012574274
    - x: -0.287012574274
      y: -0.692909649383
    - x: 0.287012574274
      y: -0.692909649383
    - x: 0.692909649383
      y: -0.287012574274
- meta:
    map: library_floor1
    node: WayPoint4
    pointset: library_example
  node:
    edges:
    - action: move_base
      action_type: move_base_msgs/MoveBaseGoal
      config:
      - name: max_vel_x
        namespace: move_base/DWAPlannerROS
        value: 0.4
      edge_id: WayPoint4_WayPoint3
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint3
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: WayPoint4
    parent_frame: map
    pose:
      orientation:
        w: 1.0
        x: 0.0
        y: 0.0
        z: 0.0
      position:
        x: 6.0
        y: 5.0
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: 'True'
    restrictions_runtime: 'True'
    verts:
    - x: 0.692909649383
      y: 0.287012574274
    - x: 0.287012574274
      y: 0.692909649383
    - x: -0.287012574274
      y: 0.692909649383
    - x: -0.692909649383
      y: 0.287012574274
    - x: -0.692909649383
      y: -0.287012574274
    - x: -0.287012574274
      y: -0.692909649383
    - x: 0.287012574274
      y: -0.692909649383
    - x: 0.692909649383
      y: -0.287012574274
- meta:
    map: library_floor1
    node: WayPoint5
    pointset: library_example
  node:
    edges:
    - action: move_base
      action_type: move_base_msgs/MoveBaseGoal
      config:
      - name: max_vel_x
        namespace: move_base/DWAPlannerROS
        value: 0.4
      edge_id: WayPoint5_Corridor3
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: Corridor3
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: move_base
      action_type: move_base_msgs/MoveBaseGoal
      config:
      - name: max_vel_x
        namespace: move_base/DWAPlannerROS
        value: 0.4
      edge_id: WayPoint5_WayPoint6
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint6
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: WayPoint5
    parent_frame: map
    pose:
      orientation:
        w: 1.0
        x: 0.0
        y: 0.0
        z: 0.0
      position:
        x: 10.0
        y: 2.5
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: 'True'
    restrictions_runtime: 'True'
    verts:
    - x: 0.692909649383
      y: 0.287012574274
    - x: 0.287012574274
      y: 0.692909649383
    - x: -0.287012574274
      y: 0.692909649383
    - x: -0.692909649383
      y: 0.287012574274
    - x: -0.692909649383
      y: -0.287012574274
    - x: -0.287012574274
      y: -0.692909649383
    - x: 0.287012574274
      y: -0.692909649383
    - x: 0.692909649383
      y: -0.287012574274
- meta:
    map: library_floor1
    node: WayPoint6
    pointset: library_example
  node:
    edges:
    - action: move_base
      action_type: move_base_msgs/MoveBaseGoal
      config:
      - name: max_vel_x
        namespace: move_base/DWAPlannerROS
        value: 0.3
      edge_id: WayPoint6_WayPoint5
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint5
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: WayPoint6
    parent_frame: map
    pose:
      orientation:
        w: 1.0
        x: 0.0
        y: 0.0
        z: 0.0
      position:
        x: 10.0
        y: 5.0
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: 'True'
    restrictions_runtime: 'True'
    verts:
    - x: 0.692909649383
      y: 0.287012574274
    - x: 0.287012574274
      y: 0.692909649383
    - x: -0.287012574274
      y: 0.692909649383
    - x: -0.692909649383
      y: 0.287012574274
    - x: -0.692909649383
      y: -0.287012574274
    - x: -0.287012574274
      y: -0.692909649383
    - x: 0.287012574274
      y: -0.692909649383
    - x: 0.692909649383
      y: -0.287012574274
- meta:
    map: library_floor1
    node: Entrance-Door
    pointset: library_example
  node:
    edges:
    - action: move_base
      action_type: move_base_msgs/MoveBaseGoal
      config:
      - name: max_vel_x
        namespace: move_base/DWAPlannerROS
        value: 0.2
      edge_id: Entrance-Door_Corridor3
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: Corridor3
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: Entrance-Door
    parent_frame: map
    pose:
      orientation:
        w: 1.0
        x: 0.0
        y: 0.0
        z: 0.0
      position:
        x: 12.5
        y: 0.0
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: 'True'
    restrictions_runtime: 'True'
    verts:
    - x: 0.692909649383
      y: 0.287012574274
    - x: 0.287012574274
      y: 0.692909649383
    - x: -0.287012574274
      y: 0.692909649383
    - x: -0.692909649383
      y: 0.287012574274
    - x: -0.692909649383
      y: -0.287012574274
    - x: -0.287012574274
      y: -0.692909649383
    - x: 0.287012574274
      y: -0.692909649383
    - x: 0.692909649383
      y: -0.287012574274
pointset: library_example
transformation:
  child: topo_map
  parent: map
  rotation:
    w: 1.0
    x: 0.0
    y: 0.0
    z: 0.0
  translation:
    x: 0.0
    y: 0.0
    z: 0.0

- meta:
    map: library_floor1
    node: ChargingPoint
    pointset: library_example
  node:
    edges:
    - action: undocking
      edge_id: ChargingPoint_Corridor1
      inflation_radius: 0.0
      map_2d: library_floor1
      node: Corridor1
      recovery_behaviours_config: ''
      top_vel: 0.55
    localise_by_topic: ''
    map: library_floor1
    name: ChargingPoint
    pointset: library_example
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
    xy_goal_tolerance: 0.3
    yaw_goal_tolerance: 0.1
- meta:
    map: library_floor1
    node: Corridor1
    pointset: library_example
  node:
    edges:
    - action: docking
      edge_id: Corridor1_ChargingPoint
      inflation_radius: 0.0
      map_2d: library_floor1
      node: ChargingPoint
      recovery_behaviours_config: ''
      top_vel: 0.55
    - action: move_base
      edge_id: Corridor1_Corridor2
      inflation_radius: 0.0
      map_2d: library_floor1
      node: Corridor2
      recovery_behaviours_config: ''
      top_vel: 0.55
    - action: move_base
      edge_id: Corridor1_WayPoint1
      inflation_radius: 0.0
      map_2d: library_floor1
      node: WayPoint1
      recovery_behaviours_config: ''
      top_vel: 0.4
    localise_by_topic: ''
    map: library_floor1
    name: Corridor1
    pointset: library_example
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
    xy_goal_tolerance: 0.3
    yaw_goal_tolerance: 0.1
- meta:
    map: library_floor1
    node: Corridor2
    pointset: library_example
  node:
    edges:
    - action: move_base
      edge_id: Corridor2_Corridor1
      inflation_radius: 0.0
      map_2d: library_floor1
      node: Corridor1
      recovery_behaviours_config: ''
      top_vel: 0.55
    - action: move_base
      edge_id: Corridor2_Corridor3
      inflation_radius: 0.0
      map_2d: library_floor1
      node: Corridor3
      recovery_behaviours_config: ''
      top_vel: 0.55
    - action: move_base
      edge_id: Corridor2_WayPoint3
      inflation_radius: 0.0
      map_2d: library_floor1
      node: WayPoint3
      recovery_behaviours_config: ''
      top_vel: 0.4
    localise_by_topic: ''
    map: library_floor1
    name: Corridor2
    pointset: library_example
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
    xy_goal_tolerance: 0.3
    yaw_goal_tolerance: 0.1
- meta:
    map: library_floor1
    node: Corridor3
    pointset: library_example
  node:
    edges:
    - action: move_base
      edge_id: Corridor3_Corridor2
      inflation_radius: 0.0
      map_2d: library_floor1
      node: Corridor2
      recovery_behaviours_config: ''
      top_vel: 0.55
    - action: move_base
      edge_id: Corridor3_Entrance-Door
      inflation_radius: 0.0
      map_2d: library_floor1
      node: Entrance-Door
      recovery_behaviours_config: ''
      top_vel: 0.2
    - action: move_base
      edge_id: Corridor3_WayPoint5
      inflation_radius: 0.0
      map_2d: library_floor1
      node: WayPoint5
      recovery_behaviours_config: ''
      top_vel: 0.4
    localise_by_topic: ''
    map: library_floor1
    name: Corridor3
    pointset: library_example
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
    xy_goal_tolerance: 0.3
    yaw_goal_tolerance: 0.1
- meta:
    map: library_floor1
    node: WayPoint1
    pointset: library_example
  node:
    edges:
    - action: move_base
      edge_id: WayPoint1_Corridor1
      inflation_radius: 0.0
      map_2d: library_floor1
      node: Corridor1
      recovery_behaviours_config: ''
      top_vel: 0.4
    - action: move_base
      edge_id: WayPoint1_WayPoint2
      inflation_radius: 0.0
      map_2d: library_floor1
      node: WayPoint2
      recovery_behaviours_config: ''
      top_vel: 0.4
    localise_by_topic: ''
    map: library_floor1
    name: WayPoint1
    pointset: library_example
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
    xy_goal_tolerance: 0.3
    yaw_goal_tolerance: 0.1
- meta:
    map: library_floor1
    node: WayPoint2
    pointset: library_example
  node:
    edges:
    - action: move_base
      edge_id: WayPoint2_WayPoint1
      inflation_radius: 0.0
      map_2d: library_floor1
      node: WayPoint1
      recovery_behaviours_config: ''
      top_vel: 0.4
    - action: move_base
      edge_id: WayPoint2_WayPoint4
      inflation_radius: 0.0
      map_2d: library_floor1
      node: WayPoint4
      recovery_behaviours_config: ''
      top_vel: 0.3
    localise_by_topic: ''
    map: library_floor1
    name: WayPoint2
    pointset: library_example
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
    xy_goal_tolerance: 0.3
    yaw_goal_tolerance: 0.1
- meta:
    map: library_floor1
    node: WayPoint3
    pointset: library_example
  node:
    edges:
    - action: move_base
      edge_id: WayPoint3_Corridor2
      inflation_radius: 0.0
      map_2d: library_floor1
      node: Corridor2
      recovery_behaviours_config: ''
      top_vel: 0.4
    - action: move_base
      edge_id: WayPoint3_WayPoint4
      inflation_radius: 0.0
      map_2d: library_floor1
      node: WayPoint4
      recovery_behaviours_config: ''
      top_vel: 0.4
    localise_by_topic: ''
    map: library_floor1
    name: WayPoint3
    pointset: library_example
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
    xy_goal_tolerance: 0.3
    yaw_goal_tolerance: 0.1
- meta:
    map: library_floor1
    node: WayPoint4
    pointset: library_example
  node:
    edges:
    - action: move_base
      edge_id: WayPoint4_WayPoint3
      inflation_radius: 0.0
      map_2d: library_floor1
      node: WayPoint3
      recovery_behaviours_config: ''
      top_vel: 0.4
    localise_by_topic: ''
    map: library_floor1
    name: WayPoint4
    pointset: library_example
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
    xy_goal_tolerance: 0.3
    yaw_goal_tolerance: 0.1
- meta:
    map: library_floor1
    node: WayPoint5
    pointset: library_example
  node:
    edges:
    - action: move_base
      edge_id: WayPoint5_Corridor3
      inflation_radius: 0.0
      map_2d: library_floor1
      node: Corridor3
      recovery_behaviours_config: ''
      top_vel: 0.4
    - action: move_base
      edge_id: WayPoint5_WayPoint6
      inflation_radius: 0.0
      map_2d: library_floor1
      node: WayPoint6
      recovery_behaviours_config: ''
      top_vel: 0.4
    localise_by_topic: ''
    map: library_floor1
    name: WayPoint5
    pointset: library_example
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
    xy_goal_tolerance: 0.3
    yaw_goal_tolerance: 0.1
- meta:
    map: library_floor1
    node: WayPoint6
    pointset: library_example
  node:
    edges:
    - action: move_base
      edge_id: WayPoint6_WayPoint5
      inflation_radius: 0.0
      map_2d: library_floor1
      node: WayPoint5
      recovery_behaviours_config: ''
      top_vel: 0.3
    localise_by_topic: ''
    map: library_floor1
    name: WayPoint6
    pointset: library_example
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
    xy_goal_tolerance: 0.3
    yaw_goal_tolerance: 0.1
- meta:
    map: library_floor1
    node: Entrance-Door
    pointset: library_example
  node:
    edges:
    - action: move_base
      edge_id: Entrance-Door_Corridor3
      inflation_radius: 0.0
      map_2d: library_floor1
      node: Corridor3
      recovery_behaviours_config: ''
      top_vel: 0.2
    localise_by_topic: ''
    map: library_floor1
    name: Entrance-Door
    pointset: library_example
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
    xy_goal_tolerance: 0.3
    yaw_goal_tolerance: 0.1

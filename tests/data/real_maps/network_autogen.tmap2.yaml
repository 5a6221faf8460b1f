# network_autogen.tmap2.yaml, unchanged below these comment lines, from
#   https://github.com/LCAS/topological_navigation
#   commit 78db0a5b10e23121024224673fb32ccd28e6942c
#   file topological_navigation/test/conf/network_autogen.tmap2.yaml
# MIT licence, Copyright (c) 2014 STRANDS (topological_navigation/LICENSE at that commit,
# LICENSE-topological_navigation beside this file).
# The tests check the SHA-256 of the original: this file without these lines.
meta:
  last_updated: 2022-06-23_13-10-11
metric_map: riseholme
name: strawberry_polytunnel
nodes:
- meta:
    map: riseholme
    node: WayPoint140
    pointset: riseholme_restrict
  node:
    edges:
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint140_WayPoint74
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint74
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint140_WayPoint141
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint141
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint140_WayPoint142
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint142
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: WayPoint140
    parent_frame: map
    pose:
      orientation:
        w: 0.7897749049165983
        x: 0.0
        y: 0.0
        z: -0.6133967717260812
      position:
        x: 20.7508434296
        y: -4.37950954437
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: 'True'
    restrictions_runtime: obstacleFree_1
    verts:
    - x: -0.389276951551
      y: 0.63791257143
    - x: -0.725811064243
      y: 0.177953019738
    - x: -0.63791257143
      y: -0.389276951551
    - x: -0.177953019738
      y: -0.725811064243
    - x: 0.389276951551
      y: -0.63791257143
    - x: 0.725811064243
      y: -0.177953019738
    - x: 0.63791257143
      y: 0.389276951551
    - x: 0.177953019738
      y: 0.725811064243
- meta:
    map: riseholme
    node: WayPoint141
    pointset: riseholme_restrict
  node:
    edges:
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint141_WayPoint73
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint73
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint141_WayPoint140
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint140
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint141_WayPoint144
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint144
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: WayPoint141
    parent_frame: map
    pose:
      orientation:
        w: 0.8029703158157347
        x: 0.0
        y: 0.0
        z: -0.5960190197626072
      position:
        x: 23.3039474487
        y: -3.95409524918
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: 'True'
    restrictions_runtime: obstacleFree_1
    verts:
    - x: -0.389276951551
      y: 0.63791257143
    - x: -0.725811064243
      y: 0.177953019738
    - x: -0.63791257143
      y: -0.389276951551
    - x: -0.177953019738
      y: -0.725811064243
    - x: 0.389276951551
      y: -0.63791257143
    - x: 0.725811064243
      y: -0.177953019738
    - x: 0.63791257143
      y: 0.389276951551
    - x: 0.177953019738
      y: 0.725811064243
- meta:
    map: riseholme
    node: WayPoint142
    pointset: riseholme_restrict
  node:
    edges:
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint142_WayPoint140
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint140
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint142_WayPoint66
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint66
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint142_WayPoint56
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint56
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: WayPoint142
    parent_frame: map
    pose:
      orientation:
        w: 0.7798152577689397
        x: 0.0
        y: 0.0
        z: -0.6260097153804901
      position:
        x: 17.9042915344
        y: -4.71533472061
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: 'True'
    restrictions_runtime: obstacleFree_1
    verts:
    - x: -0.389276951551
      y: 0.63791257143
    - x: -0.725811064243
      y: 0.177953019738
    - x: -0.63791257143
      y: -0.389276951551
    - x: -0.177953019738
      y: -0.725811064243
    - x: 0.389276951551
      y: -0.63791257143
    - x: 0.725811064243
      y: -0.177953019738
    - x: 0.63791257143
      y: 0.389276951551
    - x: 0.177953019738
      y: 0.725811064243
- meta:
    map: riseholme
    node: WayPoint143
    pointset: riseholme_restrict
  node:
    edges:
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint143_WayPoint68
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint68
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: obstacleFree_1
#    - action: NavigateToPose
#      action_type: geometry_msgs/PoseStamped
#      config: []
#      edge_id: WayPoint143_WayPoint144
#      fail_policy: fail
#      fluid_navigation: true
#      goal:
#        target_pose:
#          header:
#            frame_id: $node.parent_frame
#          pose: $node.pose
#      node: WayPoint144
#      recovery_behaviours_config: ''
#      restrictions_planning: 'True'
#      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: WayPoint143
    parent_frame: map
    pose:
      orientation:
        w: 1.0
        x: 0.0
        y: 0.0
        z: 0.0
      position:
        x: 28.45
        y: -1.7
        z: 1.65918641401e-05
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: 'True'
    restrictions_runtime: obstacleFree_1
    verts:
    - x: -0.389276951551
      y: 0.63791257143
    - x: -0.528169989586
      y: 0.208579674363
    - x: -0.44027146697
      y: -0.358650296926
    - x: -0.177953019738
      y: -0.725811064243
    - x: 0.389276951551
      y: -0.63791257143
    - x: 0.528169989586
      y: -0.208579674363
    - x: 0.44027146697
      y: 0.358650296926
    - x: 0.177953019738
      y: 0.725811064243
- meta:
    map: riseholme
    node: WayPoint56
    pointset: riseholme_restrict
  node:
    edges:
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint56_WayPoint142
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint142
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint56_WayPoint63
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint63
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint56_WayPoint66
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint66
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint56_r8.5-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r8.5-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint56_r7.5-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r7.5-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint56_r9-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r9-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint56_r8-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r8-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint56_r7-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r7-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: WayPoint56
    parent_frame: map
    pose:
      orientation:
        w: 0.7339387165828536
        x: 0.0
        y: 0.0
        z: -0.6792156949752515
      position:
        x: 15.3362770081
        y: -7.2246799469
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: 'True'
    restrictions_runtime: obstacleFree_1
    verts:
    - x: -0.389276951551
      y: 0.63791257143
    - x: -0.725811064243
      y: 0.177953019738
    - x: -0.63791257143
      y: -0.389276951551
    - x: -0.504145145416
      y: -1.52811074257
    - x: 1.00579595566
      y: -1.26752996445
    - x: 0.725811064243
      y: -0.177953019738
    - x: 0.63791257143
      y: 0.389276951551
    - x: 0.177953019738
      y: 0.725811064243
- meta:
    map: riseholme
    node: WayPoint63
    pointset: riseholme_restrict
  node:
    edges:
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint63_WayPoint56
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint56
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint63_r9.5-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r9.5-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint63_r10-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r10-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint63_r9-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r9-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: WayPoint63
    parent_frame: map
    pose:
      orientation:
        w: 0.7553558324223075
        x: 0.0
        y: 0.0
        z: -0.6553148605255362
      position:
        x: 12.4204454422
        y: -7.72864294052
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: 'True'
    restrictions_runtime: obstacleFree_1
    verts:
    - x: -0.389276951551
      y: 0.63791257143
    - x: -0.725811064243
      y: 0.177953019738
    - x: -0.63791257143
      y: -0.389276951551
    - x: -0.426953971386
      y: -1.58275640011
    - x: 0.954951286316
      y: -1.36671674252
    - x: 0.725811064243
      y: -0.177953019738
    - x: 0.63791257143
      y: 0.389276951551
    - x: 0.177953019738
      y: 0.725811064243
- meta:
    map: riseholme
    node: WayPoint66
    pointset: riseholme_restrict
  node:
    edges:
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint66_WayPoint142
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint142
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint66_WayPoint56
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint56
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint66_WayPoint74
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint74
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint66_r6.5-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r6.5-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint66_r6-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r6-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint66_r7-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r7-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: WayPoint66
    parent_frame: map
    pose:
      orientation:
        w: 0.7141335628529389
        x: 0.0
        y: 0.0
        z: -0.7000094673695261
      position:
        x: 18.2440853119
        y: -6.72151565552
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: 'True'
    restrictions_runtime: obstacleFree_1
    verts:
    - x: -0.389276951551
      y: 0.63791257143
    - x: -0.725811064243
      y: 0.177953019738
    - x: -0.63791257143
      y: -0.389276951551
    - x: -0.65414917469
      y: -1.57640635967
    - x: 0.991357862949
      y: -1.31524348259
    - x: 0.725811064243
      y: -0.177953019738
    - x: 0.63791257143
      y: 0.389276951551
    - x: 0.177953019738
      y: 0.725811064243
- meta:
    map: riseholme
    node: WayPoint67
    pointset: riseholme_restrict
  node:
    edges:
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint67_WayPoint73
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint73
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint67_r1.5-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r1.5-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint67_r1-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r1-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint67_r2-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r2-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint67_WayPoint144
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint144
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: WayPoint67
    parent_frame: map
    pose:
      orientation:
        w: 0.7031461383733332
        x: 0.0
        y: 0.0
        z: -0.7110453628923188
      position:
        x: 26.2929611206
        y: -5.31065368652
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: 'True'
    restrictions_runtime: obstacleFree_1
    verts:
    - x: -0.389276951551
      y: 0.63791257143
    - x: -0.725811064243
      y: 0.177953019738
    - x: -0.63791257143
      y: -0.389276951551
    - x: -0.639109969139
      y: -1.66431057453
    - x: 0.955555677414
      y: -1.47564923763
    - x: 0.725811064243
      y: -0.177953019738
    - x: 0.63791257143
      y: 0.389276951551
    - x: 0.177953019738
      y: 0.725811064243
- meta:
    map: riseholme
    node: WayPoint68
    pointset: riseholme_restrict
  node:
    edges:
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint68_WayPoint69
      fail_policy: fail
      fluid_navigation: false
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint69
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
#    - action: NavigateToPose
#      action_type: geometry_msgs/PoseStamped
#      config: []
#      edge_id: WayPoint68_WayPoint143
#      fail_policy: fail
#      fluid_navigation: true
#      goal:
#        target_pose:
#          header:
#            frame_id: $node.parent_frame
#          pose: $node.pose
#      node: WayPoint143
#      recovery_behaviours_config: ''
#      restrictions_planning: 'True'
#      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint68_WayPoint144
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint144
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: WayPoint68
    parent_frame: map
    pose:
      orientation:
        w: -0.0611201941617971
        x: -0.0
        y: 0.0
        z: 0.9981304132555145
      position:
        x: 26.75
        y: 2.799999999999997
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: 'True'
    restrictions_runtime: obstacleFree_1
    verts:
    - x: -0.268447875977
      y: 0.700840473175
    - x: -1.01734352112
      y: 0.270284175873
    - x: -1.08588027954
      y: -0.547501802444
    - x: -0.496746063232
      y: -1.16582393646
    - x: 0.359563827515
      y: -1.04076695442
    - x: 0.839046478271
      y: -0.112289190292
    - x: 0.823705673218
      y: 0.478964328766
    - x: 0.357343673706
      y: 0.908497810364
- meta:
    map: riseholme
    node: WayPoint69
    pointset: riseholme_restrict
  node:
    edges:
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint69_WayPoint68
      fail_policy: fail
      fluid_navigation: false
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint68
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint69_WayPoint70
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint70
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint69_WayPoint71
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint71
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint69_WayPoint72
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint72
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint69_s0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: s0
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: WayPoint69
    parent_frame: map
    pose:
      orientation:
        w: 0.9967937200314319
        x: 0.0
        y: 0.0
        z: 0.08001424689328425
      position:
        x: 21.0161151886
        y: 1.9613897800400002
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: 'True'
    restrictions_runtime: obstacleFree_1
    verts:
    - x: -0.389276951551
      y: 0.63791257143
    - x: -0.725811064243
      y: 0.177953019738
    - x: -0.63791257143
      y: -0.389276951551
    - x: -0.177953019738
      y: -0.725811064243
    - x: 0.389276951551
      y: -0.63791257143
    - x: 0.725811064243
      y: -0.177953019738
    - x: 0.63791257143
      y: 0.389276951551
    - x: 0.177953019738
      y: 0.725811064243
- meta:
    map: riseholme
    node: WayPoint70
    pointset: riseholme_restrict
  node:
    edges:
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint70_WayPoint69
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint69
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint70_dock-2
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: dock-2
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: WayPoint70
    parent_frame: map
    pose:
      orientation:
        w: 0.9971259382326672
        x: 0.0
        y: 0.0
        z: 0.07576188556011103
      position:
        x: 19.257296070401097
        y: 0.3913308268742269
        z: 0.0
    properties:
      xy_goal_tolerance: 0.8
      yaw_goal_tolerance: 7.0
    restrictions_planning: 'True'
    restrictions_runtime: obstacleFree_1
    verts:
    - x: -0.389276951551
      y: 0.63791257143
    - x: -0.725811064243
      y: 0.177953019738
    - x: -0.63791257143
      y: -0.389276951551
    - x: -0.177953019738
      y: -0.725811064243
    - x: 0.389276951551
      y: -0.63791257143
    - x: 0.725811064243
      y: -0.177953019738
    - x: 0.63791257143
      y: 0.389276951551
    - x: 0.177953019738
      y: 0.725811064243
- meta:
    map: riseholme
    node: WayPoint71
    pointset: riseholme_restrict
  node:
    edges:
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint71_WayPoint69
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint69
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint71_dock-1
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: dock-1
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: WayPoint71
    parent_frame: map
    pose:
      orientation:
        w: 0.997458317983662
        x: 0.0
        y: 0.0
        z: 0.07125239564536533
      position:
        x: 18.9572960704011
        y: 1.9913308268742353
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: 'True'
    restrictions_runtime: obstacleFree_1
    verts:
    - x: -0.389276951551
      y: 0.63791257143
    - x: -0.725811064243
      y: 0.177953019738
    - x: -0.63791257143
      y: -0.389276951551
    - x: -0.177953019738
      y: -0.725811064243
    - x: 0.389276951551
      y: -0.63791257143
    - x: 0.725811064243
      y: -0.177953019738
    - x: 0.63791257143
      y: 0.389276951551
    - x: 0.177953019738
      y: 0.725811064243
- meta:
    map: riseholme
    node: WayPoint72
    pointset: riseholme_restrict
  node:
    edges:
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint72_WayPoint69
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint69
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint72_dock-0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: dock-0
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: WayPoint72
    parent_frame: map
    pose:
      orientation:
        w: 0.9981387030430853
        x: 0.0
        y: 0.0
        z: 0.0609846660027559
      position:
        x: 18.7072960704011
        y: 3.4913308268742353
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: 'True'
    restrictions_runtime: obstacleFree_1
    verts:
    - x: -0.389276951551
      y: 0.63791257143
    - x: -0.725811064243
      y: 0.177953019738
    - x: -0.63791257143
      y: -0.389276951551
    - x: -0.177953019738
      y: -0.725811064243
    - x: 0.389276951551
      y: -0.63791257143
    - x: 0.725811064243
      y: -0.177953019738
    - x: 0.63791257143
      y: 0.389276951551
    - x: 0.177953019738
      y: 0.725811064243
- meta:
    map: riseholme
    node: WayPoint73
    pointset: riseholme_restrict
  node:
    edges:
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint73_WayPoint67
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint67
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint73_WayPoint74
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint74
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint73_WayPoint141
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint141
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint73_r3.5-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r3.5-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint73_r2.5-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r2.5-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint73_r4-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r4-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint73_r3-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r3-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint73_r2-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r2-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: WayPoint73
    parent_frame: map
    pose:
      orientation:
        w: 0.689354695246495
        x: 0.0
        y: 0.0
        z: -0.7244239809266477
      position:
        x: 23.6688137054
        y: -5.80918359756
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: 'True'
    restrictions_runtime: obstacleFree_1
    verts:
    - x: -0.389276951551
      y: 0.63791257143
    - x: -0.725811064243
      y: 0.177953019738
    - x: -0.63791257143
      y: -0.389276951551
    - x: -0.567866265774
      y: -1.61818635464
    - x: 0.967507243156
      y: -1.30801534653
    - x: 0.725811064243
      y: -0.177953019738
    - x: 0.63791257143
      y: 0.389276951551
    - x: 0.177953019738
      y: 0.725811064243
- meta:
    map: riseholme
    node: WayPoint74
    pointset: riseholme_restrict
  node:
    edges:
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint74_WayPoint66
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint66
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint74_WayPoint73
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint73
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint74_WayPoint140
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint140
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint74_r4.5-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r4.5-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint74_r5-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint74_r4-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r4-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: WayPoint74
    parent_frame: map
    pose:
      orientation:
        w: 0.8173953878542746
        x: 0.0
        y: 0.0
        z: -0.5760770607432308
      position:
        x: 21.1509933472
        y: -6.20381689072
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: 'True'
    restrictions_runtime: obstacleFree_1
    verts:
    - x: -0.389276951551
      y: 0.63791257143
    - x: -0.725811064243
      y: 0.177953019738
    - x: -0.63791257143
      y: -0.389276951551
    - x: -0.567870855331
      y: -1.61818492413
    - x: 1.00797331333
      y: -1.34632718563
    - x: 0.725811064243
      y: -0.177953019738
    - x: 0.63791257143
      y: 0.389276951551
    - x: 0.177953019738
      y: 0.725811064243
- meta:
    map: riseholme
    node: dock-0
    pointset: riseholme_restrict
  node:
    edges:
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: dock-0_WayPoint72
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint72
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: dock-0
    parent_frame: map
    pose:
      orientation:
        w: 1.0
        x: 0.0
        y: 0.0
        z: 0.0
      position:
        x: 16.557296070401094
        y: 3.141330826874227
        z: 1.65918641401e-05
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: 'True'
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.689999997616
      y: 0.287000000477
    - x: 0.287000000477
      y: 0.689999997616
    - x: -0.287000000477
      y: 0.689999997616
    - x: -0.689999997616
      y: 0.287000000477
    - x: -0.689999997616
      y: -0.287000000477
    - x: -0.287000000477
      y: -0.689999997616
    - x: 0.287000000477
      y: -0.689999997616
    - x: 0.689999997616
      y: -0.287000000477
- meta:
    map: riseholme
    node: dock-1
    pointset: riseholme_restrict
  node:
    edges:
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: dock-1_WayPoint71
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint71
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: dock-1
    parent_frame: map
    pose:
      orientation:
        w: 1.0
        x: 0.0
        y: 0.0
        z: 0.0
      position:
        x: 16.757296070401097
        y: 1.691330826874224
        z: 1.65918641401e-05
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: 'True'
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.689999997616
      y: 0.287000000477
    - x: 0.287000000477
      y: 0.689999997616
    - x: -0.287000000477
      y: 0.689999997616
    - x: -0.689999997616
      y: 0.287000000477
    - x: -0.689999997616
      y: -0.287000000477
    - x: -0.287000000477
      y: -0.689999997616
    - x: 0.287000000477
      y: -0.689999997616
    - x: 0.689999997616
      y: -0.287000000477
- meta:
    map: riseholme
    node: dock-2
    pointset: riseholme_restrict
  node:
    edges:
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: dock-2_WayPoint70
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint70
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: dock-2
    parent_frame: map
    pose:
      orientation:
        w: 1.0
        x: 0.0
        y: 0.0
        z: 0.0
      position:
        x: 17.007296070401097
        y: 0.04133082687423256
        z: 1.65918641401e-05
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: 'True'
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.689999997616
      y: 0.287000000477
    - x: 0.287000000477
      y: 0.689999997616
    - x: -0.287000000477
      y: 0.689999997616
    - x: -0.689999997616
      y: 0.287000000477
    - x: -0.689999997616
      y: -0.287000000477
    - x: -0.287000000477
      y: -0.689999997616
    - x: 0.287000000477
      y: -0.689999997616
    - x: 0.689999997616
      y: -0.287000000477
- meta:
    map: riseholme
    node: r5.7-ca
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.7-ca_r5.7-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.7-cb
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.7-ca_r6.5-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r6.5-ca
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r5.7-ca
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 19.528250846806248
        y: -9.350509289576738
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r5.7-cb
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.7-cb_r5.7-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.7-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.7-cb_r5.7-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.7-c0
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r5.7-cb
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 20.049999999999997
        y: -12.9125
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r5.7-c0
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.7-c0_r5.7-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.7-cb
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.7-c0_r5.7-c1
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.7-c1
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r5.7-c0
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 20.497500000000002
        y: -15.8875
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r5.7-c1
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.7-c1_r5.7-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.7-c0
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.7-c1_r5.7-c2
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.7-c2
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r5.7-c1
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 20.9425
        y: -18.855
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r5.7-c2
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.7-c2_r5.7-c1
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.7-c1
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.7-c2_r5.7-c3
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.7-c3
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r5.7-c2
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 21.3725
        y: -21.8325
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r5.7-c3
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.7-c3_r5.7-c2
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.7-c2
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.7-c3_r5.7-c4
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.7-c4
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r5.7-c3
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 21.7975
        y: -24.822499999999998
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r5.7-c4
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.7-c4_r5.7-c3
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.7-c3
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.7-c4_r5.7-c5
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.7-c5
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r5.7-c4
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 22.23
        y: -27.785
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r5.7-c5
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.7-c5_r5.7-c4
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.7-c4
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.7-c5_r5.7-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.7-cy
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r5.7-c5
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 22.657500000000002
        y: -30.7025
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r5.7-cy
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.7-cy_r5.7-c5
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.7-c5
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.7-cy_r5.7-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.7-cz
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r5.7-cy
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 23.1
        y: -33.615
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r5.7-cz
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.7-cz_r5.7-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.7-cy
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r5.7-cz
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 23.62174915319375
        y: -37.17699071042326
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r6.5-ca
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r6.5-ca_r6.5-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r6.5-cb
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r6.5-ca_WayPoint66
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint66
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r6.5-ca_r7.5-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r7.5-ca
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r6.5-ca_r5.7-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.7-ca
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r6.5-ca
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 18.252493548747736
        y: -9.694890412504861
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r6.5-cb
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r6.5-cb_r6.5-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r6.5-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r6.5-cb_r6.5-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r6.5-c0
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r6.5-cb
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 18.77
        y: -13.2575
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r6.5-c0
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r6.5-c0_r6.5-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r6.5-cb
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r6.5-c0_r6.5-c1
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r6.5-c1
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r6.5-c0
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 19.217499999999998
        y: -16.225
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r6.5-c1
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r6.5-c1_r6.5-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r6.5-c0
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r6.5-c1_r6.5-c2
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r6.5-c2
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r6.5-c1
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 19.645
        y: -19.1875
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r6.5-c2
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r6.5-c2_r6.5-c1
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r6.5-c1
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r6.5-c2_r6.5-c3
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r6.5-c3
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r6.5-c2
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 20.075000000000003
        y: -22.1725
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r6.5-c3
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r6.5-c3_r6.5-c2
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r6.5-c2
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r6.5-c3_r6.5-c4
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r6.5-c4
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r6.5-c3
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 20.5175
        y: -25.1475
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r6.5-c4
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r6.5-c4_r6.5-c3
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r6.5-c3
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r6.5-c4_r6.5-c5
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r6.5-c5
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r6.5-c4
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 20.942500000000003
        y: -28.1125
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r6.5-c5
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r6.5-c5_r6.5-c4
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r6.5-c4
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r6.5-c5_r6.5-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r6.5-cy
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r6.5-c5
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 21.35
        y: -30.9625
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r6.5-cy
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r6.5-cy_r6.5-c5
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r6.5-c5
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r6.5-cy_r6.5-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r6.5-cz
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r6.5-cy
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 21.7375
        y: -33.6625
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r6.5-cz
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r6.5-cz_r6.5-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r6.5-cy
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r6.5-cz
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 22.255006451252264
        y: -37.22510958749514
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r7.5-ca
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r7.5-ca_r7.5-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r7.5-cb
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r7.5-ca_WayPoint56
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint56
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r7.5-ca_r8.5-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r8.5-ca
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r7.5-ca_r6.5-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r6.5-ca
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r7.5-ca
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 16.920934013541007
        y: -9.87584942170954
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r7.5-cb
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r7.5-cb_r7.5-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r7.5-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r7.5-cb_r7.5-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r7.5-c0
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r7.5-cb
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 17.445
        y: -13.4375
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r7.5-c0
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r7.5-c0_r7.5-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r7.5-cb
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r7.5-c0_r7.5-c1
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r7.5-c1
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r7.5-c0
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 17.8975
        y: -16.4
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r7.5-c1
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r7.5-c1_r7.5-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r7.5-c0
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r7.5-c1_r7.5-c2
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r7.5-c2
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r7.5-c1
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 18.330000000000002
        y: -19.377499999999998
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r7.5-c2
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r7.5-c2_r7.5-c1
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r7.5-c1
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r7.5-c2_r7.5-c3
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r7.5-c3
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r7.5-c2
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 18.7675
        y: -22.375000000000004
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r7.5-c3
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r7.5-c3_r7.5-c2
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r7.5-c2
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r7.5-c3_r7.5-c4
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r7.5-c4
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r7.5-c3
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 19.2125
        y: -25.34
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r7.5-c4
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r7.5-c4_r7.5-c3
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r7.5-c3
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r7.5-c4_r7.5-c5
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r7.5-c5
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r7.5-c4
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 19.6375
        y: -28.305
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r7.5-c5
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r7.5-c5_r7.5-c4
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r7.5-c4
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r7.5-c5_r7.5-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r7.5-cy
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r7.5-c5
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 20.049999999999997
        y: -31.15
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r7.5-cy
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r7.5-cy_r7.5-c5
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r7.5-c5
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r7.5-cy_r7.5-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r7.5-cz
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r7.5-cy
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 20.462500000000002
        y: -33.849999999999994
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r7.5-cz
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r7.5-cz_r7.5-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r7.5-cy
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r7.5-cz
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 20.986565986458995
        y: -37.411650578290455
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r8.5-ca
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r8.5-ca_r8.5-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r8.5-cb
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r8.5-ca_WayPoint56
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint56
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r8.5-ca_r9.5-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r9.5-ca
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r8.5-ca_r7.5-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r7.5-ca
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r8.5-ca
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 15.580958737071159
        y: -10.061214516016259
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r8.5-cb
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r8.5-cb_r8.5-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r8.5-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r8.5-cb_r8.5-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r8.5-c0
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r8.5-cb
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 16.107499999999998
        y: -13.622499999999999
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r8.5-c0
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r8.5-c0_r8.5-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r8.5-cb
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r8.5-c0_r8.5-c1
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r8.5-c1
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r8.5-c0
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 16.5575
        y: -16.5825
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r8.5-c1
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r8.5-c1_r8.5-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r8.5-c0
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r8.5-c1_r8.5-c2
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r8.5-c2
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r8.5-c1
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 16.995
        y: -19.5625
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r8.5-c2
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r8.5-c2_r8.5-c1
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r8.5-c1
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r8.5-c2_r8.5-c3
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r8.5-c3
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r8.5-c2
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 17.4425
        y: -22.552500000000002
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r8.5-c3
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r8.5-c3_r8.5-c2
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r8.5-c2
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r8.5-c3_r8.5-c4
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r8.5-c4
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r8.5-c3
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 17.8875
        y: -25.53
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r8.5-c4
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r8.5-c4_r8.5-c3
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r8.5-c3
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r8.5-c4_r8.5-c5
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r8.5-c5
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r8.5-c4
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 18.317500000000003
        y: -28.505000000000003
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r8.5-c5
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r8.5-c5_r8.5-c4
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r8.5-c4
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r8.5-c5_r8.5-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r8.5-cy
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r8.5-c5
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 18.73
        y: -31.362499999999997
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r8.5-cy
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r8.5-cy_r8.5-c5
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r8.5-c5
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r8.5-cy_r8.5-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r8.5-cz
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r8.5-cy
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 19.137500000000003
        y: -34.0625
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r8.5-cz
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r8.5-cz_r8.5-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r8.5-cy
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r8.5-cz
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 19.66404126292884
        y: -37.62378548398374
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r9.5-ca
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r9.5-ca_r9.5-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r9.5-cb
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r9.5-ca_WayPoint63
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint63
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r9.5-ca_r10.3-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r10.3-ca
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r9.5-ca_r8.5-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r8.5-ca
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r9.5-ca
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 14.258157714437713
        y: -10.248390087675054
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r9.5-cb
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r9.5-cb_r9.5-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r9.5-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r9.5-cb_r9.5-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r9.5-c0
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r9.5-cb
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 14.782499999999999
        y: -13.81
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r9.5-c0
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r9.5-c0_r9.5-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r9.5-cb
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r9.5-c0_r9.5-c1
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r9.5-c1
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r9.5-c0
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 15.23
        y: -16.770000000000003
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r9.5-c1
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r9.5-c1_r9.5-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r9.5-c0
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r9.5-c1_r9.5-c2
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r9.5-c2
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r9.5-c1
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 15.677499999999998
        y: -19.7725
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r9.5-c2
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r9.5-c2_r9.5-c1
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r9.5-c1
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r9.5-c2_r9.5-c3
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r9.5-c3
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r9.5-c2
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 16.125
        y: -22.762499999999996
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r9.5-c3
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r9.5-c3_r9.5-c2
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r9.5-c2
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r9.5-c3_r9.5-c4
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r9.5-c4
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r9.5-c3
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 16.5625
        y: -25.724999999999998
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r9.5-c4
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r9.5-c4_r9.5-c3
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r9.5-c3
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r9.5-c4_r9.5-c5
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r9.5-c5
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r9.5-c4
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 16.990000000000002
        y: -28.7025
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r9.5-c5
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r9.5-c5_r9.5-c4
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r9.5-c4
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r9.5-c5_r9.5-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r9.5-cy
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r9.5-c5
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 17.4025
        y: -31.575000000000003
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r9.5-cy
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r9.5-cy_r9.5-c5
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r9.5-c5
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r9.5-cy_r9.5-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r9.5-cz
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r9.5-cy
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 17.799999999999997
        y: -34.272499999999994
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r9.5-cz
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r9.5-cz_r9.5-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r9.5-cy
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r9.5-cz
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 18.32434228556228
        y: -37.83410991232494
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r10.3-ca
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r10.3-ca_r10.3-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r10.3-cb
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r10.3-ca_r9.5-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r9.5-ca
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r10.3-ca
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 12.921362395974217
        y: -10.255786415270013
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r10.3-cb
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r10.3-cb_r10.3-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r10.3-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r10.3-cb_r10.3-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r10.3-c0
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r10.3-cb
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 13.445000000000002
        y: -13.817499999999999
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r10.3-c0
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r10.3-c0_r10.3-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r10.3-cb
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r10.3-c0_r10.3-c1
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r10.3-c1
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r10.3-c0
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 13.895
        y: -16.7875
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r10.3-c1
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r10.3-c1_r10.3-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r10.3-c0
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r10.3-c1_r10.3-c2
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r10.3-c2
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r10.3-c1
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 14.35
        y: -19.822499999999998
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r10.3-c2
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r10.3-c2_r10.3-c1
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r10.3-c1
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r10.3-c2_r10.3-c3
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r10.3-c3
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r10.3-c2
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 14.7975
        y: -22.83
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r10.3-c3
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r10.3-c3_r10.3-c2
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r10.3-c2
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r10.3-c3_r10.3-c4
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r10.3-c4
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r10.3-c3
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 15.2225
        y: -25.78
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r10.3-c4
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r10.3-c4_r10.3-c3
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r10.3-c3
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r10.3-c4_r10.3-c5
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r10.3-c5
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r10.3-c4
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 15.6475
        y: -28.7525
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r10.3-c5
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r10.3-c5_r10.3-c4
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r10.3-c4
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r10.3-c5_r10.3-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r10.3-cy
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r10.3-c5
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 16.08
        y: -31.6875
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r10.3-cy
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r10.3-cy_r10.3-c5
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r10.3-c5
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r10.3-cy_r10.3-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r10.3-cz
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r10.3-cy
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 16.502499999999998
        y: -34.5375
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r10.3-cz
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r10.3-cz_r10.3-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r10.3-cy
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r10.3-cz
    parent_frame: map
    pose:
      orientation:
        w: 0.7566142743603234
        x: 0.0
        y: 0.0
        z: -0.6538614836754045
      position:
        x: 17.026137604025784
        y: -38.09921358472999
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3839717361251064
      y: -0.6411198818013286
    - x: 0.5264215248037732
      y: -0.212953957097135
    - x: 0.4432315207951729
      y: 0.3549856737865013
    - x: 0.1839678947585299
      y: 0.724309885809929
    - x: -0.3839717361251064
      y: 0.6411198818013286
    - x: -0.5264215248037732
      y: 0.212953957097135
    - x: -0.4432315207951729
      y: -0.3549856737865013
    - x: -0.1839678947585299
      y: -0.724309885809929
- meta:
    map: riseholme
    node: r0.7-ca
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r0.7-ca_r0.7-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r0.7-cb
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r0.7-ca_r1.5-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r1.5-ca
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r0.7-ca
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 27.478100868522482
        y: -8.216267445778325
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r0.7-cb
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r0.7-cb_r0.7-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r0.7-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r0.7-cb_r0.7-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r0.7-c0
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r0.7-cb
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 28.005000000000003
        y: -11.7775
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r0.7-c0
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r0.7-c0_r0.7-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r0.7-cb
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r0.7-c0_r0.7-c1
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r0.7-c1
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r0.7-c0
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 28.4425
        y: -14.760000000000002
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r0.7-c1
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r0.7-c1_r0.7-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r0.7-c0
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r0.7-c1_r0.7-c2
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r0.7-c2
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r0.7-c1
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 28.865000000000002
        y: -17.72
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r0.7-c2
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r0.7-c2_r0.7-c1
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r0.7-c1
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r0.7-c2_r0.7-c3
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r0.7-c3
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r0.7-c2
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 29.295
        y: -20.6775
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r0.7-c3
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r0.7-c3_r0.7-c2
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r0.7-c2
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r0.7-c3_r0.7-c4
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r0.7-c4
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r0.7-c3
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 29.747500000000002
        y: -23.655
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r0.7-c4
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r0.7-c4_r0.7-c3
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r0.7-c3
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r0.7-c4_r0.7-c5
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r0.7-c5
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r0.7-c4
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 30.1975
        y: -26.6625
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r0.7-c5
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r0.7-c5_r0.7-c4
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r0.7-c4
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r0.7-c5_r0.7-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r0.7-cy
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r0.7-c5
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 30.635
        y: -29.575
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r0.7-cy
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r0.7-cy_r0.7-c5
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r0.7-c5
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r0.7-cy_r0.7-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r0.7-cz
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r0.7-cy
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 31.0475
        y: -32.385
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r0.7-cz
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r0.7-cz_r0.7-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r0.7-cy
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r0.7-cz
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 31.57439913147752
        y: -35.94623255422167
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r1.5-ca
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r1.5-ca_r1.5-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r1.5-cb
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r1.5-ca_WayPoint67
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint67
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r1.5-ca_r0.7-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r0.7-ca
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r1.5-ca_r2.5-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r2.5-ca
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r1.5-ca
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 26.169302720038942
        y: -8.551459754026677
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r1.5-cb
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r1.5-cb_r1.5-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r1.5-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r1.5-cb_r1.5-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r1.5-c0
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r1.5-cb
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 26.697499999999998
        y: -12.1125
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r1.5-c0
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r1.5-c0_r1.5-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r1.5-cb
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r1.5-c0_r1.5-c1
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r1.5-c1
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r1.5-c0
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 27.150000000000002
        y: -15.075
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r1.5-c1
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r1.5-c1_r1.5-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r1.5-c0
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r1.5-c1_r1.5-c2
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r1.5-c2
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r1.5-c1
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 27.585
        y: -18.022499999999997
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r1.5-c2
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r1.5-c2_r1.5-c1
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r1.5-c1
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r1.5-c2_r1.5-c3
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r1.5-c3
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r1.5-c2
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 28.020000000000003
        y: -20.985
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r1.5-c3
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r1.5-c3_r1.5-c2
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r1.5-c2
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r1.5-c3_r1.5-c4
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r1.5-c4
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r1.5-c3
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 28.47
        y: -23.962500000000002
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r1.5-c4
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r1.5-c4_r1.5-c3
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r1.5-c3
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r1.5-c4_r1.5-c5
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r1.5-c5
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r1.5-c4
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 28.9225
        y: -26.9625
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r1.5-c5
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r1.5-c5_r1.5-c4
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r1.5-c4
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r1.5-c5_r1.5-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r1.5-cy
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r1.5-c5
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 29.335
        y: -29.7975
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r1.5-cy
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r1.5-cy_r1.5-c5
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r1.5-c5
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r1.5-cy_r1.5-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r1.5-cz
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r1.5-cy
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 29.7075
        y: -32.46
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r1.5-cz
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r1.5-cz_r1.5-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r1.5-cy
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r1.5-cz
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 30.235697279961055
        y: -36.021040245973325
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r2.5-ca
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r2.5-ca_r2.5-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r2.5-cb
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r2.5-ca_WayPoint73
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint73
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r2.5-ca_r3.5-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r3.5-ca
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r2.5-ca_r1.5-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r1.5-ca
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r2.5-ca
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 24.843474656987834
        y: -8.739082676268534
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r2.5-cb
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r2.5-cb_r2.5-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r2.5-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r2.5-cb_r2.5-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r2.5-c0
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r2.5-cb
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 25.3725
        y: -12.299999999999999
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r2.5-c0
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r2.5-c0_r2.5-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r2.5-cb
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r2.5-c0_r2.5-c1
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r2.5-c1
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r2.5-c0
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 25.825000000000003
        y: -15.2725
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r2.5-c1
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r2.5-c1_r2.5-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r2.5-c0
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r2.5-c1_r2.5-c2
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r2.5-c2
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r2.5-c1
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 26.26
        y: -18.22
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r2.5-c2
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r2.5-c2_r2.5-c1
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r2.5-c1
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r2.5-c2_r2.5-c3
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r2.5-c3
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r2.5-c2
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 26.6975
        y: -21.197499999999998
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r2.5-c3
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r2.5-c3_r2.5-c2
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r2.5-c2
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r2.5-c3_r2.5-c4
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r2.5-c4
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r2.5-c3
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 27.1475
        y: -24.1625
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r2.5-c4
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r2.5-c4_r2.5-c3
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r2.5-c3
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r2.5-c4_r2.5-c5
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r2.5-c5
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r2.5-c4
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 27.597499999999997
        y: -27.1375
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r2.5-c5
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r2.5-c5_r2.5-c4
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r2.5-c4
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r2.5-c5_r2.5-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r2.5-cy
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r2.5-c5
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 28.01
        y: -29.972500000000004
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r2.5-cy
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r2.5-cy_r2.5-c5
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r2.5-c5
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r2.5-cy_r2.5-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r2.5-cz
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r2.5-cy
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 28.384999999999998
        y: -32.635000000000005
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r2.5-cz
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r2.5-cz_r2.5-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r2.5-cy
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r2.5-cz
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 28.914025343012163
        y: -36.19591732373147
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r3.5-ca
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r3.5-ca_r3.5-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r3.5-cb
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r3.5-ca_WayPoint73
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint73
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r3.5-ca_r4.5-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r4.5-ca
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r3.5-ca_r2.5-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r2.5-ca
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r3.5-ca
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 23.548916109785623
        y: -8.926146922803511
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r3.5-cb
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r3.5-cb_r3.5-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r3.5-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r3.5-cb_r3.5-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r3.5-c0
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r3.5-cb
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 24.075000000000003
        y: -12.4875
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r3.5-c0
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r3.5-c0_r3.5-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r3.5-cb
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r3.5-c0_r3.5-c1
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r3.5-c1
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r3.5-c0
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 24.5125
        y: -15.4725
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r3.5-c1
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r3.5-c1_r3.5-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r3.5-c0
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r3.5-c1_r3.5-c2
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r3.5-c2
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r3.5-c1
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 24.935
        y: -18.4225
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r3.5-c2
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r3.5-c2_r3.5-c1
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r3.5-c1
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r3.5-c2_r3.5-c3
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r3.5-c3
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r3.5-c2
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 25.3725
        y: -21.3875
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r3.5-c3
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r3.5-c3_r3.5-c2
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r3.5-c2
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r3.5-c3_r3.5-c4
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r3.5-c4
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r3.5-c3
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 25.8225
        y: -24.3375
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r3.5-c4
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r3.5-c4_r3.5-c3
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r3.5-c3
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r3.5-c4_r3.5-c5
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r3.5-c5
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r3.5-c4
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 26.2725
        y: -27.3125
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r3.5-c5
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r3.5-c5_r3.5-c4
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r3.5-c4
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r3.5-c5_r3.5-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r3.5-cy
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r3.5-c5
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 26.687500000000004
        y: -30.1625
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r3.5-cy
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r3.5-cy_r3.5-c5
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r3.5-c5
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r3.5-cy_r3.5-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r3.5-cz
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r3.5-cy
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 27.0625
        y: -32.824999999999996
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r3.5-cz
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r3.5-cz_r3.5-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r3.5-cy
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r3.5-cz
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 27.58858389021438
        y: -36.38635307719649
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r4.5-ca
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r4.5-ca_r4.5-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r4.5-cb
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r4.5-ca_WayPoint74
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint74
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r4.5-ca_r5.3-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.3-ca
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r4.5-ca_r3.5-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r3.5-ca
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r4.5-ca
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 22.24675567404429
        y: -9.118228618319929
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r4.5-cb
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r4.5-cb_r4.5-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r4.5-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r4.5-cb_r4.5-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r4.5-c0
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r4.5-cb
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 22.769999999999996
        y: -12.68
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r4.5-c0
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r4.5-c0_r4.5-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r4.5-cb
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r4.5-c0_r4.5-c1
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r4.5-c1
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r4.5-c0
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 23.205000000000002
        y: -15.669999999999998
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r4.5-c1
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r4.5-c1_r4.5-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r4.5-c0
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r4.5-c1_r4.5-c2
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r4.5-c2
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r4.5-c1
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 23.625
        y: -18.6175
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r4.5-c2
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r4.5-c2_r4.5-c1
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r4.5-c1
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r4.5-c2_r4.5-c3
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r4.5-c3
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r4.5-c2
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 24.07
        y: -21.57
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r4.5-c3
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r4.5-c3_r4.5-c2
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r4.5-c2
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r4.5-c3_r4.5-c4
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r4.5-c4
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r4.5-c3
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 24.515
        y: -24.5325
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r4.5-c4
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r4.5-c4_r4.5-c3
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r4.5-c3
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r4.5-c4_r4.5-c5
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r4.5-c5
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r4.5-c4
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 24.95
        y: -27.5075
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r4.5-c5
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r4.5-c5_r4.5-c4
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r4.5-c4
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r4.5-c5_r4.5-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r4.5-cy
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r4.5-c5
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 25.36
        y: -30.349999999999998
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r4.5-cy
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r4.5-cy_r4.5-c5
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r4.5-c5
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r4.5-cy_r4.5-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r4.5-cz
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r4.5-cy
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 25.749999999999996
        y: -33.025
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r4.5-cz
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r4.5-cz_r4.5-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r4.5-cy
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r4.5-cz
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 26.2732443259557
        y: -36.586771381680066
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r5.3-ca
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.3-ca_r5.3-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.3-cb
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.3-ca_r4.5-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r4.5-ca
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r5.3-ca
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 20.873122296269567
        y: -9.160895302138318
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r5.3-cb
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.3-cb_r5.3-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.3-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.3-cb_r5.3-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.3-c0
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r5.3-cb
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 21.3975
        y: -12.7225
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r5.3-c0
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.3-c0_r5.3-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.3-cb
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.3-c0_r5.3-c1
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.3-c1
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r5.3-c0
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 21.845000000000002
        y: -15.7075
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r5.3-c1
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.3-c1_r5.3-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.3-c0
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.3-c1_r5.3-c2
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.3-c2
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r5.3-c1
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 22.2875
        y: -18.6725
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r5.3-c2
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.3-c2_r5.3-c1
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.3-c1
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.3-c2_r5.3-c3
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.3-c3
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r5.3-c2
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 22.72
        y: -21.64
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r5.3-c3
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.3-c3_r5.3-c2
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.3-c2
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.3-c3_r5.3-c4
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.3-c4
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r5.3-c3
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 23.1475
        y: -24.6175
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r5.3-c4
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.3-c4_r5.3-c3
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.3-c3
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.3-c4_r5.3-c5
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.3-c5
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r5.3-c4
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 23.5775
        y: -27.580000000000002
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r5.3-c5
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.3-c5_r5.3-c4
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.3-c4
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.3-c5_r5.3-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.3-cy
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r5.3-c5
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 24.005000000000003
        y: -30.490000000000002
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r5.3-cy
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.3-cy_r5.3-c5
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.3-c5
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.3-cy_r5.3-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.3-cz
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r5.3-cy
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 24.462500000000002
        y: -33.39
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r5.3-cz
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5.3-cz_r5.3-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5.3-cy
      recovery_behaviours_config: ''
      restrictions_planning: robot_short
      restrictions_runtime: obstacleFree_1
    localise_by_topic: ''
    name: r5.3-cz
    parent_frame: map
    pose:
      orientation:
        w: 0.7570868080527051
        x: 0.0
        y: 0.0
        z: -0.6533142927202545
      position:
        x: 24.986877703730435
        y: -36.95160469786168
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 6.28
    restrictions_planning: robot_short
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.3848983733954697
      y: -0.6405640008159993
    - x: 0.526728899032632
      y: -0.21219254591980724
    - x: 0.44271775959631
      y: 0.3556262011692642
    - x: 0.18292037369360176
      y: 0.7245751402523212
    - x: -0.3848983733954697
      y: 0.6405640008159993
    - x: -0.526728899032632
      y: 0.21219254591980724
    - x: -0.44271775959631
      y: -0.3556262011692642
    - x: -0.18292037369360176
      y: -0.7245751402523212
- meta:
    map: riseholme
    node: r1-ca
    pointset: riseholme_restrict
  node:
    edges:
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r1-ca_WayPoint67
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint67
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r1-ca_r1-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r1-cb
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r1-ca_r2-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r2-ca
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r1-ca
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 26.871219635
        y: -8.57828330994
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r1-c0
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r1-c0_r1-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r1-cb
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r1-c0_r1-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r1-cy
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r1-c0
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 28.9023780823
        y: -22.3284606934
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r1-cz
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r1-cz_r2-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r2-cz
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r1-cz_r1-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r1-cy
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r1-cz
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 30.894743677585105
        y: -35.94505645705402
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r2-ca
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r2-ca_r3-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r3-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r2-ca_WayPoint73
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint73
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r2-ca_WayPoint67
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint67
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r2-ca_r2-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r2-cb
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r2-ca_r1-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r1-ca
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r2-ca
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 25.519826889
        y: -8.80274772644
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r2-c0
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r2-c0_r2-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r2-cb
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r2-c0_r2-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r2-cy
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r2-c0
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 27.5617446899
        y: -22.5340423584
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r2-cz
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r2-cz_r1-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r1-cz
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r2-cz_r3-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r3-cz
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r2-cz_r2-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r2-cy
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r2-cz
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 29.598967310385106
        y: -36.14810134845402
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r3-ca
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r3-ca_r4-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r4-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r3-ca_r2-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r2-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r3-ca_WayPoint73
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint73
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r3-ca_r3-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r3-cb
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r3-ca
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 24.2120990753
        y: -9.00120162964
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r3-c0
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r3-c0_r3-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r3-cy
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r3-c0_r3-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r3-cb
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r3-c0
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 26.240644455
        y: -22.7276000977
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: robot_tall
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r3-cz
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r3-cz_r2-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r2-cz
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r3-cz_r4-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r4-cz
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r3-cz_r3-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r3-cy
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r3-cz
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 28.250984903785106
        y: -36.33979751545402
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r4-ca
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r4-ca_r5-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r4-ca_r3-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r3-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r4-ca_WayPoint74
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint74
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r4-ca_WayPoint73
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint73
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r4-ca_r4-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r4-cb
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r4-ca
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 22.9220657349
        y: -9.20281600952
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r4-c0
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r4-c0_r4-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r4-cy
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r4-c0_r4-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r4-cb
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r4-c0
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 24.954082489
        y: -22.946100235
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r4-cz
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r4-cz_r3-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r3-cz
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r4-cz_r5-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5-cz
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r4-cz_r4-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r4-cy
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r4-cz
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 26.945385691085104
        y: -36.55604125935402
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r5-ca
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5-ca_r4-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r4-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5-ca_WayPoint74
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint74
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5-ca_r5-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5-cb
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r5-ca
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 21.6146430969
        y: -9.41316413879
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r5-c0
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5-c0_r5-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5-cy
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5-c0_r5-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5-cb
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r5-c0
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 23.6351661682
        y: -23.1455612183
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r5-cz
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5-cz_r4-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r4-cz
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5-cz_r5-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5-cy
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r5-cz
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 25.635498758785104
        y: -36.75929977375402
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r6-ca
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r6-ca_r7-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r7-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r6-ca_WayPoint66
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint66
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r6-ca_r6-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r6-cb
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r6-ca
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 18.9433765411
        y: -9.84392356873
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r6-c0
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r6-c0_r6-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r6-cy
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r6-c0_r6-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r6-cb
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r6-c0
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 20.937664032
        y: -23.5692234039
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r6-cz
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r6-cz_r7-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r7-cz
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r6-cz_r6-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r6-cy
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r6-cz
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 22.915657755385105
        y: -37.193175811354024
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r7-ca
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r7-ca_r8-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r8-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r7-ca_r6-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r6-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r7-ca_WayPoint56
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint56
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r7-ca_WayPoint66
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint66
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r7-ca_r7-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r7-cb
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r7-ca
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 17.6317653656
        y: -10.0511760712
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r7-c0
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r7-c0_r7-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r7-cy
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r7-c0_r7-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r7-cb
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r7-c0
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 19.6318664551
        y: -23.7595119476
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r7-cz
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r7-cz_r8-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r8-cz
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r7-cz_r6-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r6-cz
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r7-cz_r7-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r7-cy
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r7-cz
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 21.636023279585103
        y: -37.37216140705402
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r8-ca
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r8-ca_r9-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r9-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r8-ca_r7-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r7-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r8-ca_WayPoint56
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint56
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r8-ca_r8-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r8-cb
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r8-ca
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 16.2781791687
        y: -10.2434005737
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r8-c0
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r8-c0_r8-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r8-cy
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r8-c0_r8-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r8-cb
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r8-c0
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 18.3280582428
        y: -23.942522049
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r8-cz
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r8-cz_r9-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r9-cz
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r8-cz_r7-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r7-cz
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r8-cz_r8-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r8-cy
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r8-cz
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 20.374644037685105
        y: -37.56874801585402
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r9-ca
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r9-ca_r10-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r10-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r9-ca_r8-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r8-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r9-ca_WayPoint63
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint63
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r9-ca_WayPoint56
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint56
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r9-ca_r9-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r9-cb
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r9-ca
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 14.9655475616
        y: -10.4636011124
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r9-c0
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r9-c0_r9-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r9-cy
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r9-c0_r9-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r9-cb
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r9-c0
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 16.9808979034
        y: -24.1296234131
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r9-cz
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r9-cz_r10-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r10-cz
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r9-cz_r8-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r8-cz
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r9-cz_r9-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r9-cy
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r9-cz
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 18.982176538885106
        y: -37.76452590895402
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r10-ca
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r10-ca_r9-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r9-ca
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r10-ca_WayPoint63
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint63
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r10-ca_r10-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r10-cb
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r10-ca
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 13.6513690948
        y: -10.6481618881
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r10-c0
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r10-c0_r10-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r10-cy
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r10-c0_r10-cb
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r10-cb
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r10-c0
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 15.6664028168
        y: -24.3333568573
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r10-cz
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_change
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r10-cz_r9-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r9-cz
      recovery_behaviours_config: ''
      restrictions_planning: robot_tall
      restrictions_runtime: obstacleFree_1
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r10-cz_r10-cy
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r10-cy
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r10-cz
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 17.671026941785104
        y: -37.94117309525402
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r1-cb
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r1-cb_r1-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r1-c0
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r1-cb_r1-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r1-ca
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r1-cb
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 27.8867988586
        y: -15.4533720017
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r1-cy
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r1-cy_r1-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r1-c0
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r1-cy_r1-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r1-cz
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r1-cy
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 29.8985608799
        y: -29.1367585752
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r2-cb
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r2-cb_r2-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r2-ca
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r2-cb_r2-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r2-c0
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r2-cb
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 26.5407857894
        y: -15.6683950424
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r2-cy
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r2-cy_r2-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r2-c0
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r2-cy_r2-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r2-cz
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r2-cy
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 28.5803560001
        y: -29.3410718534
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r3-cy
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r3-cy_r3-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r3-c0
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r3-cy_r3-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r3-cz
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r3-cy
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 27.2458146794
        y: -29.5336988066
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r4-cy
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r4-cy_r4-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r4-cz
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r4-cy_r4-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r4-c0
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r4-cy
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 25.94973409
        y: -29.7510707472
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r5-cy
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5-cy_r5-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5-cz
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5-cy_r5-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5-c0
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r5-cy
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 24.6353324635
        y: -29.952430496
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r3-cb
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r3-cb_r3-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r3-c0
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r3-cb_r3-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r3-ca
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r3-cb
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 25.2263717651
        y: -15.8644008637
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: robot_tall
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r4-cb
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r4-cb_r4-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r4-c0
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r4-cb_r4-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r4-ca
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r4-cb
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 23.938074112
        y: -16.0744581223
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r5-cb
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5-cb_r5-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5-c0
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r5-cb_r5-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r5-ca
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r5-cb
    parent_frame: map
    pose:
      orientation:
        w: 1.0
        x: 0.0
        y: 0.0
        z: 0.0
      position:
        x: 22.60000000000001
        y: -16.2793626785
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r6-cy
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r6-cy_r6-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r6-c0
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r6-cy_r6-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r6-cz
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r6-cy
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 21.9266608937
        y: -30.3811996076
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r7-cy
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r7-cy_r7-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r7-cz
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r7-cy_r7-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r7-c0
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r7-cy
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 20.6339448673
        y: -30.5658366773
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r8-cy
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r8-cy_r8-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r8-cz
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r8-cy_r8-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r8-c0
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r8-cy
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 19.3513511402
        y: -30.7556350324
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r9-cy
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r9-cy_r9-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r9-cz
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r9-cy_r9-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r9-c0
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r9-cy
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 17.9815372211
        y: -30.947074661
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r10-cy
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r10-cy_r10-cz
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r10-cz
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r10-cy_r10-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r10-c0
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r10-cy
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 16.6687148793
        y: -31.1372649763
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r6-cb
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r6-cb_r6-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r6-c0
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r6-cb_r6-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r6-ca
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r6-cb
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 19.9405202866
        y: -16.7065734863
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r7-cb
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r7-cb_r7-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r7-c0
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r7-cb_r7-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r7-ca
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r7-cb
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 18.6318159103
        y: -16.9053440094
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r8-cb
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r8-cb_r8-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r8-ca
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r8-cb_r8-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r8-c0
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r8-cb
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 17.3031187058
        y: -17.0929613114
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r9-cb
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r9-cb_r9-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r9-c0
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r9-cb_r9-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r9-ca
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r9-cb
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 15.9732227325
        y: -17.2966122627
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: r10-cb
    pointset: riseholme_restrict
  node:
    edges:
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r10-cb_r10-c0
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r10-c0
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: row_traversal
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: r10-cb_r10-ca
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: r10-ca
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: r10-cb
    parent_frame: map
    pose:
      orientation:
        w: 0.756889507045039
        x: 0.0
        y: 0.0
        z: -0.6535428632653851
      position:
        x: 14.6588859558
        y: -17.4907593727
        z: 0.0
    properties:
      xy_goal_tolerance: 0.3
      yaw_goal_tolerance: 0.1
    restrictions_planning: robot_tall
    restrictions_runtime: obstacleFree_1
    verts:
    - x: 0.384511440992
      y: -0.640796363354
    - x: 0.526600658894
      y: -0.212510615587
    - x: 0.442932456732
      y: 0.35535877943
    - x: 0.183357924223
      y: 0.724464535713
    - x: -0.384511440992
      y: 0.640796363354
    - x: -0.526600658894
      y: 0.212510615587
    - x: -0.442932456732
      y: -0.35535877943
    - x: -0.183357924223
      y: -0.724464535713
- meta:
    map: riseholme
    node: WayPoint144
    pointset: riseholme_restrict
  node:
    edges:
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint144_WayPoint141
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint141
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint144_WayPoint143
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint143
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: WayPoint144_WayPoint67
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint67
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: WayPoint144
    parent_frame: map
    pose:
      orientation:
        w: 1.0
        x: 0.0
        y: 0.0
        z: 0.0
      position:
        x: 26.0
        y: -2.8000000000000114
        z: 0.0
    properties:
      xy_goal_tolerance: 0.35
      yaw_goal_tolerance: 6.29
    restrictions_planning: 'True'
    restrictions_runtime: 'True'
    verts:
    - x: 0.689999997616
      y: 0.287000000477
    - x: 0.287000000477
      y: 0.689999997616
    - x: -0.287000000477
      y: 0.689999997616
    - x: -0.689999997616
      y: 0.287000000477
    - x: -0.689999997616
      y: -0.287000000477
    - x: -0.287000000477
      y: -0.689999997616
    - x: 0.287000000477
      y: -0.689999997616
    - x: 0.689999997616
      y: -0.287000000477
- meta:
    map: riseholme
    node: s0
    pointset: riseholme_restrict
  node:
    edges:
    - action: NavigateToPose
      action_type: geometry_msgs/PoseStamped
      config: []
      edge_id: s0_WayPoint72
      fail_policy: fail
      fluid_navigation: true
      goal:
        target_pose:
          header:
            frame_id: $node.parent_frame
          pose: $node.pose
      node: WayPoint72
      recovery_behaviours_config: ''
      restrictions_planning: 'True'
      restrictions_runtime: 'True'
    localise_by_topic: ''
    name: s0
    parent_frame: map
    pose:
      orientation:
        w: 1.0
        x: 0.0
        y: 0.0
        z: 0.0
      position:
        x: 20.650000000000006
        y: 3.799999999999997
        z: 0.0
    properties:
      xy_goal_tolerance: 0.35
      yaw_goal_tolerance: 6.29
    restrictions_planning: 'True'
    restrictions_runtime: 'True'
    verts:
    - x: 0.689999997616
      y: 0.287000000477
    - x: 0.287000000477
      y: 0.689999997616
    - x: -0.287000000477
      y: 0.689999997616
    - x: -0.689999997616
      y: 0.287000000477
    - x: -0.689999997616
      y: -0.287000000477
    - x: -0.287000000477
      y: -0.689999997616
    - x: 0.287000000477
      y: -0.689999997616
    - x: 0.689999997616
      y: -0.287000000477
pointset: riseholme_restrict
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

# The paper-scene graph on a kinematic crowd of 200 (test/test_e2e_crowd.py, issue 23):
# every mocap message is beyond the tracker's max_detections, and a person stands next
# to the robot's start. Used by test/test_e2e_crowd.py.
extends: ../../szn_bringup/scenes/paper_scene.yaml
description: e2e test, 200 detections a message, a person next to the start
goal: {position: [4.5, 1.2], frame_id: world, tolerance: 0.4}
scenario: e2e_crowd_walkers.yaml
duration: 25.0
set:
  crowd_sim: {kind: kinematic, robot_start: [0.0, 0.0], robot_visible: false}

# The paper-scene graph with one person standing next to the robot's start (issue 23 item
# 2): a track of one observed sample must be planned around from the first touchdown.
# The first 4 s of graph time (10 touchdowns) are what test/test_e2e_crowd.py checks.
extends: ../../szn_bringup/scenes/paper_scene.yaml
description: e2e test, a person standing next to the start
goal: {position: [4.5, 1.2], frame_id: world, tolerance: 0.4}
scenario: e2e_start_person_walkers.yaml
duration: 4.0
set:
  crowd_sim: {kind: kinematic, robot_start: [0.0, 0.0], robot_visible: false}

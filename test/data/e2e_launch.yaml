# The paper-scene graph on the short e2e scene with an ORCA crowd (no numba compile at
# start-up, so the test starts in seconds). Used by test/test_e2e.py.
extends: ../../szn_bringup/scenes/paper_scene.yaml
description: e2e test, 3 m to the goal past three pedestrians, ORCA crowd
goal: {position: [3.0, 0.0], frame_id: world, tolerance: 0.4}
scenario: e2e_walkers.yaml
duration: 25.0
set:
  crowd_sim: {kind: orca, robot_start: [0.0, 0.0], seed: 1}

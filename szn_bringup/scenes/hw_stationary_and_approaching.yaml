# The paper's hardware-like scene (Sec. X storyboard): a 6 x 3 m motion-capture room, start
# (0, 0), goal (5.72, 1.18), three stationary pedestrians beside the path and two walking
# toward the robot. Same graph as paper_scene.yaml (MuJoCo robot, lockstep, headless).
#   szn launch szn_bringup/scenes/hw_stationary_and_approaching.yaml --record out/hw.mcap
extends: paper_scene.yaml
description: hardware-like 6 x 3 m scene, goal (5.72, 1.18), 3 stationary + 2 approaching
goal: {position: [5.72, 1.18], frame_id: world, tolerance: 0.4}   # [m]
scenario: hw_stationary_and_approaching
duration: 40.0                   # [s of simulation time]
set:
  crowd_sim: {robot_visible: true}

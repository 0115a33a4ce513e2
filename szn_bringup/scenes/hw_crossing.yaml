# The paper's hardware-like scene (Sec. X storyboard): a 6 x 3 m motion-capture room, start
# (0, 0), goal (5.72, 1.18), pedestrians crossing from several directions
# Same graph as paper_scene.yaml (MuJoCo robot, lockstep, headless).
#   szn launch szn_bringup/scenes/hw_crossing.yaml --record out/hw.mcap
extends: paper_scene.yaml
description: hardware-like 6 x 3 m scene, goal (5.72, 1.18), pedestrians crossing from several directions
goal: {position: [5.72, 1.18], frame_id: world, tolerance: 0.4}   # [m]
scenario: hw_crossing
duration: 40.0                   # [s of simulation time]
set:
  crowd_sim: {robot_visible: true}

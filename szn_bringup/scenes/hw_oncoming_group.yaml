# The hardware-like 6 x 3 m room, scene hw_oncoming_group
# (szn_sim/config/scenarios/hw_oncoming_group.yaml): an oncoming group of three at 1.0
# m/s, straight at the robot, non-reactive. The pedestrians are the kinematic crowd: they
# walk their scripted lines and react to nobody (robot_visible false). Same graph as
# paper_scene.yaml (MuJoCo robot, lockstep, headless); the bridge starts the robot at (0,
# 0), the centre of the scene's sampled start.
#   szn launch szn_bringup/scenes/hw_oncoming_group.yaml --summary out/hw_oncoming_group.json
extends: paper_scene.yaml
description: 6 x 3 m room, goal (5.72, 1.18), an oncoming group of three at 1.0 m/s, straight at the robot, non-reactive
goal: {position: [5.72, 1.18], frame_id: world, tolerance: 0.4}   # [m]
scenario: hw_oncoming_group
duration: 40.0                   # [s of simulation time]
set:
  crowd_sim: {kind: kinematic, robot_visible: false}

# The hardware-like 6 x 3 m room, scene hw_group_at_gap
# (szn_sim/config/scenarios/hw_group_at_gap.yaml): two standing groups with a 2.7 m gap on
# the way, one walking at the robot through it, non-reactive. The pedestrians are the
# kinematic crowd: they walk their scripted lines or stand, and react to nobody
# (robot_visible false). Same graph as paper_scene.yaml (MuJoCo robot, lockstep,
# headless); the bridge starts the robot at (0, 0), the centre of the scene's sampled
# start.
#   szn launch szn_bringup/scenes/hw_group_at_gap.yaml --summary out/hw_group_at_gap.json
extends: paper_scene.yaml
description: 6 x 3 m room, goal (5.72, 1.18), two standing groups with a 2.7 m gap on the way, one walking at the robot through it, non-reactive
goal: {position: [5.72, 1.18], frame_id: world, tolerance: 0.4}   # [m]
scenario: hw_group_at_gap
duration: 40.0                   # [s of simulation time]
set:
  crowd_sim: {kind: kinematic, robot_visible: false}

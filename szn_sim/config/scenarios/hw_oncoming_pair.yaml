# Hardware-like 6 x 3 m room, scripted and non-reactive (crowd: kinematic): two people side
# by side, 0.7 m apart, walk straight at the robot's start line at 1.2 m/s and do not
# react to it (nor to each other). They come in through the far wall, leave behind the
# start and stop there. The robot starts at (0, y), y ~ U[-0.25, 0.25] per trial (the
# full-graph launch starts it at (0, 0)); goal (5.72, 1.18).
description: an oncoming pair side by side at 1.2 m/s, straight at the robot, non-reactive
size: [6.0, 3.0]
origin: [0.0, -1.5]
robot_start: null
robot_start_y_range: [-0.25, 0.25]
robot_goal: [5.72, 1.18]
on_arrival: stop
crowd: kinematic
pedestrians:
  - {start: [6.3, 0.35], waypoints: [[-3.0, 0.35]], speed: 1.2}
  - {start: [6.3, -0.35], waypoints: [[-3.0, -0.35]], speed: 1.2}
groups: [[0, 1]]

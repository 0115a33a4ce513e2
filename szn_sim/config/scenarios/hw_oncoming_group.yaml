# Hardware-like 6 x 3 m room, scripted and non-reactive (crowd: kinematic): a group of
# three in a wedge (a leader, two 0.5 m behind it and 0.55 m to either side, 1.1 m wide)
# walks straight at the robot at 1.0 m/s and does not react. Start (0, y),
# y ~ U[-0.25, 0.25] per trial (launch: (0, 0)); goal (5.72, 1.18).
description: an oncoming group of three at 1.0 m/s, straight at the robot, non-reactive
size: [6.0, 3.0]
origin: [0.0, -1.5]
robot_start: null
robot_start_y_range: [-0.25, 0.25]
robot_goal: [5.72, 1.18]
on_arrival: stop
crowd: kinematic
pedestrians:
  - {start: [6.3, 0.2], waypoints: [[-3.0, 0.2]], speed: 1.0}
  - {start: [6.8, 0.75], waypoints: [[-2.5, 0.75]], speed: 1.0}
  - {start: [6.8, -0.35], waypoints: [[-2.5, -0.35]], speed: 1.0}
groups: [[0, 1, 2]]

# Hardware-like 6 x 3 m room, scripted and non-reactive (crowd: kinematic): a pair side by
# side, 0.7 m apart, at 1.0 m/s along y = 0.4 and 1.1, on the goal side: the robot's
# straight path to the goal runs into the lower one, the gap is below them. They do not
# react. Start (0, y), y ~ U[-0.25, 0.25] per trial (launch: (0, 0)); goal (5.72, 1.18).
description: an oncoming pair at 1.0 m/s on the robot's path toward the goal, non-reactive
size: [6.0, 3.0]
origin: [0.0, -1.5]
robot_start: null
robot_start_y_range: [-0.25, 0.25]
robot_goal: [5.72, 1.18]
on_arrival: stop
crowd: kinematic
pedestrians:
  - {start: [6.3, 0.4], waypoints: [[-3.0, 0.4]], speed: 1.0}
  - {start: [6.3, 1.1], waypoints: [[-3.0, 1.1]], speed: 1.0}
groups: [[0, 1]]

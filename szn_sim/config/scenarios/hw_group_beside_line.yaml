# Hardware-like 6 x 3 m room, scripted and non-reactive (crowd: kinematic): three people
# stand together about 1.3 m to the side of the straight line from the start to the goal
# (their centre 1.3 m right of it at 3.2 m along), and two walk at the robot along that
# line, 0.35 m either side of it, at 1.0 and 1.1 m/s, and stop behind the start. After the
# pair has passed, the standing group is beside the robot's way on (issue 22.5: the robot
# used to wander toward the group and stand still 4 m short of the goal). Start (0, y),
# y ~ U[-0.25, 0.25] per trial (launch: (0, 0)); goal (5.72, 1.18).
description: three standing 1.3 m beside the line to the goal, two walking at the robot along it, non-reactive
size: [6.0, 3.0]
origin: [0.0, -1.5]
robot_start: null
robot_start_y_range: [-0.25, 0.25]
robot_goal: [5.72, 1.18]
on_arrival: stop
crowd: kinematic
pedestrians:
  - {start: [3.0, -0.5], speed: 0.0}
  - {start: [3.45, -0.6], speed: 0.0}
  - {start: [3.2, -0.9], speed: 0.0}
  - {start: [6.1, 1.6], waypoints: [[-2.0, -0.07]], speed: 1.0}
  - {start: [6.25, 0.9], waypoints: [[-1.85, -0.77]], speed: 1.1}
groups: [[0, 1, 2], [3, 4]]

# Hardware-like scene (paper Fig. "hardware scenarios" (c)): two groups walk toward the
# robot, each in a slightly different lateral direction. Robot start (0, 0), goal
# (5.72, 1.18), 6 x 3 m room.
description: two groups walking toward the robot at slightly different headings
size: [6.0, 3.0]
origin: [0.0, -1.5]
robot_start: [0.0, 0.0]
robot_goal: [5.72, 1.18]
on_arrival: reverse
pedestrians:
  - {start: [5.6, 0.9], waypoints: [[0.2, 0.3]], speed: 1.0}
  - {start: [5.9, 1.3], waypoints: [[0.5, 0.7]], speed: 1.0}
  - {start: [5.8, -0.9], waypoints: [[0.3, -0.1]], speed: 1.1}
  - {start: [6.0, -0.5], waypoints: [[0.6, 0.2]], speed: 1.1}
groups: [[0, 1], [2, 3]]

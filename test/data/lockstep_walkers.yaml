# Crowd scenario of the lockstep replay test: the e2e room (8 x 4 m, robot start (0, 0),
# goal (3, 0)) with five pedestrians, two of them walking at the robot's path so that the
# visible crowd reacts to the robot and the planner to the crowd. Units: m, m/s.
description: lockstep replay test scene, five pedestrians around a 3 m straight path
size: [8.0, 4.0]
origin: [-1.0, -2.0]
robot_start: [0.0, 0.0]
robot_goal: [3.0, 0.0]
on_arrival: reverse
pedestrians:
  - {start: [5.0, 1.0], waypoints: [[-0.5, 0.6]], speed: 0.8}
  - {start: [4.5, -1.2], waypoints: [[-0.5, -0.5]], speed: 0.9}
  - {start: [5.5, -1.8], waypoints: [[5.5, 1.8]], speed: 1.0}
  - {start: [1.8, -1.0], speed: 0.0}
  - {start: [2.4, 1.3], speed: 0.0}

# Crowd scenario of the end-to-end tests: an 8 x 4 m room, robot start (0, 0), goal (3, 0);
# one pedestrian walks toward the robot 1.2 m to its left, one crosses far ahead and one
# stands 1 m beside the goal line. Units: m, m/s.
description: e2e test scene, three pedestrians around a 3 m straight path
size: [8.0, 4.0]
origin: [-1.0, -2.0]
robot_start: [0.0, 0.0]
robot_goal: [3.0, 0.0]
on_arrival: reverse
pedestrians:
  - {start: [5.0, 1.2], waypoints: [[-0.5, 1.2]], speed: 0.8}
  - {start: [5.5, -1.8], waypoints: [[5.5, 1.8]], speed: 1.0}
  - {start: [1.8, -1.0], speed: 0.0}

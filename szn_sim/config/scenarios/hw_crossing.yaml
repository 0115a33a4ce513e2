# Hardware-like scene (paper Fig. "hardware scenarios" (a)): pedestrians walk toward the
# centre of the 6 x 3 m room from several directions and continue out of it; they come
# back the same way. Robot start (0, 0), goal (5.72, 1.18).
description: pedestrians crossing the room from several directions
size: [6.0, 3.0]
origin: [0.0, -1.5]
robot_start: [0.0, 0.0]
robot_goal: [5.72, 1.18]
on_arrival: reverse
pedestrians:
  - {start: [2.6, 1.7], waypoints: [[2.9, 0.3], [3.2, -1.8]], speed: 1.0}
  - {start: [3.6, -1.7], waypoints: [[3.1, 0.2], [2.6, 1.8]], speed: 1.1}
  - {start: [6.2, 0.6], waypoints: [[3.0, 0.3], [-0.3, -0.9]], speed: 1.0}
  - {start: [5.9, -1.6], waypoints: [[3.0, 0.2], [0.5, 1.7]], speed: 1.2}

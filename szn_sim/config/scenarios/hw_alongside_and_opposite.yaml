# Hardware-like scene (paper Fig. "hardware scenarios" (b)): one group walks alongside the
# robot in a row while another group walks the opposite way, toward the robot. Robot start
# (0, 0), goal (5.72, 1.18), 6 x 3 m room. The group indices get social-force group forces.
description: a group walking alongside the robot, another walking toward it
size: [6.0, 3.0]
origin: [0.0, -1.5]
robot_start: [0.0, 0.0]
robot_goal: [5.72, 1.18]
on_arrival: reverse
pedestrians:
  - {start: [0.2, 0.8], waypoints: [[5.8, 1.3]], speed: 0.6}
  - {start: [-0.4, 0.8], waypoints: [[5.2, 1.3]], speed: 0.6}
  - {start: [5.8, -0.5], waypoints: [[0.2, -0.4]], speed: 1.0}
  - {start: [6.0, -1.0], waypoints: [[0.4, -0.9]], speed: 1.0}
groups: [[0, 1], [2, 3]]

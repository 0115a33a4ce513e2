# Hardware-like scene of the paper's storyboard figure (Sec. X): a 6 x 3 m motion-capture
# room, robot start (0, 0) heading 0, goal (5.72, 1.18). Three pedestrians stand still in
# a group beside the robot's straight path; two walk toward the robot and back.
description: three stationary pedestrians and two walking toward the robot
size: [6.0, 3.0]
origin: [0.0, -1.5]
robot_start: [0.0, 0.0]
robot_goal: [5.72, 1.18]
on_arrival: reverse          # walkers turn around at the end of their route
pedestrians:
  - {start: [3.0, 1.15], speed: 0.0}
  - {start: [3.45, 1.05], speed: 0.0}
  - {start: [3.2, 1.45], speed: 0.0}
  - {start: [5.7, -0.15], waypoints: [[0.4, -0.05]], speed: 1.0}
  - {start: [5.9, -0.85], waypoints: [[0.6, -0.6]], speed: 1.1}

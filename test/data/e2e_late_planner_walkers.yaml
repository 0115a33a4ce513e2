# Crowd scenario of test/data/e2e_late_planner.yaml (issue 23 item 5): one person walks
# at 1.0 m/s from 8.4 m ahead along the robot's line to the goal (0.2 m to its left), and
# does not react to it. Start (0, 0), goal (7, 0). Units: m, m/s.
description: one person walking straight at the robot
size: [16.0, 6.0]
origin: [-5.0, -3.0]
robot_start: [0.0, 0.0]
robot_goal: [7.0, 0.0]
on_arrival: stop
crowd: kinematic
pedestrians:
  - {start: [8.4, 0.2], waypoints: [[-4.0, 0.2]], speed: 1.0}

# Crowd scenario of test/data/e2e_start_person.yaml (issue 23 item 2): one person stands
# 0.75 m in front of the robot's start, on its straight line to the goal. Start (0, 0),
# goal (4.5, 1.2). Units: m, m/s.
description: one person standing next to the robot's start
size: [10.0, 6.0]
origin: [-3.0, -3.0]
robot_start: [0.0, 0.0]
robot_goal: [4.5, 1.2]
on_arrival: stop
crowd: kinematic
pedestrians:
  - {start: [0.75, 0.1], speed: 0.0}

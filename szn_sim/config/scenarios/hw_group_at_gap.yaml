# Hardware-like 6 x 3 m room, scripted and non-reactive (crowd: kinematic): two standing
# groups half way, at the room's walls, make a doorway-like gap 2.7 m wide between their
# nearest members, which the straight line to the goal passes through 0.9 m from the
# upper one; one person walks through the gap at the robot at 1.0 m/s and stops behind
# the start. (A 2.3 m gap is closed for the planner: the predicted sets of a standing
# person at the horizon's last step reach 1.27 m from them, grown by the 0.5 m safety
# distance; the robot stands before it.) Start (0, y), y ~ U[-0.25, 0.25] per trial
# (launch: (0, 0)); goal (5.72, 1.18).
description: two standing groups with a 2.7 m gap on the way, one walking at the robot through it, non-reactive
size: [6.0, 3.0]
origin: [0.0, -1.5]
robot_start: null
robot_start_y_range: [-0.25, 0.25]
robot_goal: [5.72, 1.18]
on_arrival: stop
crowd: kinematic
pedestrians:
  - {start: [3.0, 1.55], speed: 0.0}
  - {start: [3.4, 1.5], speed: 0.0}
  - {start: [3.05, -1.2], speed: 0.0}
  - {start: [3.45, -1.25], speed: 0.0}
  - {start: [3.25, -1.55], speed: 0.0}
  - {start: [6.3, 0.6], waypoints: [[-2.0, 0.2]], speed: 1.0}
groups: [[0, 1], [2, 3, 4]]

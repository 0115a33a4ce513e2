# Hardware-like 6 x 3 m room, scripted and non-reactive (crowd: kinematic): three people
# stand together next to the goal, their nearest 1.33 m from it, on the start's side of
# it, so the last metres of the straight line pass within 0.6 m of them; one person
# walks at the robot at 1.0 m/s on the way there and stops behind the start. (With the
# nearest 0.85 m from the goal the robot stopped 0.66 m from it through the full graph:
# the standing people's last horizon sets, 1.27 m from them, cover the goal.) Start (0, y),
# y ~ U[-0.25, 0.25] per trial (launch: (0, 0)); goal (5.72, 1.18).
description: three standing next to the goal, one walking at the robot, non-reactive
size: [6.0, 3.0]
origin: [0.0, -1.5]
robot_start: null
robot_start_y_range: [-0.25, 0.25]
robot_goal: [5.72, 1.18]
on_arrival: stop
crowd: kinematic
pedestrians:
  - {start: [4.6, 0.35], speed: 0.0}
  - {start: [5.1, 0.0], speed: 0.0}
  - {start: [4.75, -0.1], speed: 0.0}
  - {start: [6.3, 1.0], waypoints: [[-2.0, -0.5]], speed: 1.0}
groups: [[0, 1, 2]]

# Hardware-like 6 x 3 m room, scripted and non-reactive (crowd: kinematic): the paper's
# standing group of three beside the robot's path (as in hw_stationary_and_approaching)
# and an oncoming pair side by side at 1.1 m/s along y = -0.15 and -0.85, passing the
# group through the corridor the robot needs: at the group (x ~ 3.2) only 0.2 m of it
# stays 0.5 m from everyone while the pair goes by. Nobody reacts. Start (0, y),
# y ~ U[-0.25, 0.25] per trial (launch: (0, 0)); goal (5.72, 1.18).
description: a standing group beside the path and an oncoming pair at 1.1 m/s, non-reactive
size: [6.0, 3.0]
origin: [0.0, -1.5]
robot_start: null
robot_start_y_range: [-0.25, 0.25]
robot_goal: [5.72, 1.18]
on_arrival: stop
crowd: kinematic
pedestrians:
  - {start: [3.0, 1.15], speed: 0.0}
  - {start: [3.45, 1.05], speed: 0.0}
  - {start: [3.2, 1.45], speed: 0.0}
  - {start: [6.3, -0.15], waypoints: [[-3.0, -0.15]], speed: 1.1}
  - {start: [6.3, -0.85], waypoints: [[-3.0, -0.85]], speed: 1.1}
groups: [[0, 1, 2], [3, 4]]

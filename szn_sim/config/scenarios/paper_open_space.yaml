# The paper's simulation scene (Sec. IX-A, "Testing Environment Setup"): a 14 x 14 m open
# space, robot start (0, U[0, 13]) heading 0, goal (6, 12). Pedestrians (n_pedestrians of
# the crowd, 5 to 30 in the benchmark) spawn at random, at least 1 m from the robot start,
# and walk to random goals at 1.0-1.4 m/s; on arrival each gets a new random goal, so the
# density stays constant. Units: m, m/s.
description: paper 14 x 14 m open space with a random crowd
size: [14.0, 14.0]
origin: [0.0, 0.0]
robot_goal: [6.0, 12.0]
robot_start: null            # sampled per trial: x = 0, y ~ U[robot_start_y_range]
robot_start_y_range: [0.0, 13.0]
speed_range: [1.0, 1.4]
spawn_clearance: 1.0
min_separation: 0.8
goal_margin: 0.5
min_goal_distance: 3.0
goal_tolerance: 0.6
on_arrival: random

# The paper's simulation scene (Sec. IX-A): a 14 x 14 m open space, goal (6, 12), a
# social-force crowd (visible: pedestrians react to the robot), the MuJoCo Digit-like robot
# in lockstep (deterministic, runs as fast as the computer allows), headless.
#   szn launch launch/paper_scene.yaml --record out/demo/paper_scene.mcap
# The bridge spawns the robot at the world origin heading +x, so the robot starts at
# (0, 0): the paper's start (0, y0) with y0 = 0 (y0 ~ U[0, 13] there).
description: paper 14 x 14 m scene, goal (6, 12), social-force crowd, MuJoCo robot, lockstep
use_sim_time: true               # every node on the bridge's /clock (the bridge itself not)
goal: {position: [6.0, 12.0], frame_id: world, tolerance: 0.5}   # [m]
scenario: paper_open_space       # szn_sim/config/scenarios/paper_open_space.yaml
crowd_node: crowd_sim            # gets `scenario` as a parameter
viewer: {node: digit_bridge, parameter: viewer}   # --viewer / --headless switch this
duration: 90.0                   # default --duration [s of simulation time]
record:                          # what --record FILE.mcap records (szn bag record)
  - /goal_pose
  - /mocap/pedestrians
  - /robot/lip_state
  - /robot/footsteps
  - /robot/lowlevel_status         # walking / fallen, what happened to each command
  - {topic: /robot/odom, max_rate: 20}   # where the robot was (500 Hz thinned to 20 Hz)
  - /perception/pedestrian_tracks
  - /prediction/pedestrians
  - /planner/step_command
  - /planner/footstep_plan
  - /planner/social_zonotopes
  - /planner/status
nodes:
  - package: szn_sim
    executable: digit_bridge
    parameter_files: [package://szn_sim/config/digit_bridge.yaml]
    parameters: {mode: lockstep, viewer: false, publish_clock: true, use_sim_time: false}
    # the simulation starts once the crowd and the onboard nodes are up (the crowd's
    # numba compile takes ~20 s the first time), so the robot never walks blind
    wait_for: [/mocap/pedestrians, /perception/pedestrian_tracks, /prediction/pedestrians,
               /planner/step_command]
  - package: szn_lowlevel
    executable: lowlevel_controller
    parameter_files: [package://szn_lowlevel/config/lowlevel_controller.yaml]
    # lockstep: the world waits for the planner's command at a fixed instant of each step
    parameters: {wait_for_step_command: true}
  - package: szn_sim
    executable: crowd_sim
    parameter_files: [package://szn_sim/config/crowd_sim.yaml]
    parameters: {kind: social_force, n_pedestrians: 30, robot_visible: true, seed: 0,
                 robot_start: [0.0, 0.0], step_on_odometry: true}
  - package: szn_perception
    executable: pedestrian_tracker
    parameter_files: [package://szn_perception/config/pedestrian_tracker.yaml]
    # lockstep: a snapshot waits for the first detection stamped at or after its touchdown
    # however slowly the crowd runs (the world waits meanwhile), and no mocap is lost
    parameters: {snapshot_wait: 5.0, mocap_queue_depth: 50}
    respawn: true
  - package: szn_planner
    executable: szn_prediction
    parameter_files: [package://szn_planner/config/szn_prediction.yaml]
    # lockstep: a snapshot's prediction waits for its touchdown's LipState and the plan of
    # the touchdown before (late only while discovery matches the nodes at the start)
    parameters: {input_wait: 5.0}
    respawn: true
  - package: szn_planner
    executable: szn_mpc
    parameter_files: [package://szn_planner/config/szn_mpc.yaml]
    # lockstep: the iteration limit ends a solve, not the wall clock (a slow machine must
    # not change the result; the world waits for the command)
    parameters: {goal_tolerance: 0.3, time_budget: 2.0}
    respawn: true
    respawn_delay: 1.0

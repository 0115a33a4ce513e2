# The paper's simulation scene (Sec. IX-A): a 14 x 14 m open space, goal (6, 12), a
# social-force crowd (visible: pedestrians react to the robot), the MuJoCo Digit-like robot
# in lockstep (deterministic, runs as fast as the computer allows), headless.
#   szn launch szn_bringup/scenes/paper_scene.yaml --record out/demo/paper_scene.mcap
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
  - {topic: /robot/joint_states, max_rate: 30}   # with odom the full MuJoCo qpos (szn render)
  - /perception/pedestrian_tracks
  - /prediction/pedestrians
  - /planner/step_command
  - /planner/footstep_plan
  - /planner/social_zonotopes
  - /planner/status
# The nodes are the packages' ROS 2 launch files (what `ros2 launch` starts too); this
# scene adds its crowd, the planner's tolerance and the bridge's start condition.
include:
  - package://szn_sim/launch/world.launch.yaml              # digit_bridge, crowd_sim
  - package://szn_lowlevel/launch/lowlevel_controller.launch.yaml
  - package://szn_bringup/launch/onboard.launch.yaml        # tracker, prediction, planner
# Lockstep: the world waits for the planner, so every run of a scene walks the same:
# the low level waits for the command answering each touchdown at a fixed instant of the
# step, the crowd steps on the lockstep odometry's stamps, a tracker snapshot waits for
# the first detection stamped at or after its touchdown (no mocap lost), a prediction for
# its touchdown's LipState and the plan before it, and the planner's solves end at the
# iteration limit, not the wall clock (a slow machine must not change the result)
set:
  lowlevel_controller: {wait_for_step_command: true}
  crowd_sim: {kind: social_force, n_pedestrians: 30, robot_visible: true, seed: 0,
              step_on_odometry: true}
  pedestrian_tracker: {snapshot_wait: 5.0, mocap_queue_depth: 50}
  szn_prediction: {input_wait: 5.0}
  szn_mpc: {goal_tolerance: 0.3, time_budget: 2.0}
node_options:
  digit_bridge:
    # the simulation starts once the crowd and the onboard nodes are up (the crowd's
    # numba compile takes ~20 s the first time), so the robot never walks blind
    wait_for: [/mocap/pedestrians, /perception/pedestrian_tracks, /prediction/pedestrians,
               /planner/step_command]

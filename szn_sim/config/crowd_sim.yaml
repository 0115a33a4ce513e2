# Parameters of the crowd_sim node (szn_sim); `ros2 run szn_sim crowd_sim --ros-args
# --params-file config/crowd_sim.yaml` (or `szn run szn_sim crowd_sim ...`).
/**/crowd_sim:  # any namespace (-r __ns:=/robot1); a bare node-name key would be skipped there
  ros__parameters:
    kind: "social_force"          # social_force | orca | replay (UNIV test, non-reactive)
    scenario: "paper_open_space"  # a path, or a name in szn_sim/config/scenarios
    n_pedestrians: 30             # pedestrians of a random scene (scripted scenarios bring theirs)
    robot_visible: true           # pedestrians react to the robot (replay: never)
    seed: 0                       # crowd and noise
    robot_start: [.nan, .nan]     # [x, y] [m]; NaN: where digit_bridge spawns the robot (szn_sim/spawn.py)
    rate: 20.0                    # PoseArray rate [Hz] of the node clock (sim time if use_sim_time)
    crowd_dt: 0.05                # crowd step [s] of the node clock
    position_noise: 0.01          # std of the Gaussian position noise [m]
    detection_dropout: 0.0        # probability a pedestrian is missing from a message
    frame_dropout: 0.0            # probability a whole message is not sent
    shuffle: true                 # random order in each message (anonymous detections)
    frame_id: "world"             # frame of the published poses
    max_catch_up: 1.0             # a clock jump longer than this [s] is skipped, not simulated
    step_on_odometry: false       # lockstep: advance on robot/odom stamps, not a timer (reproducible)
    mocap_match_wait: 2.0         # lockstep: first frame waits for the tracker's subscription, at most [s]
    mocap_wait_for_node: "pedestrian_tracker"   # lockstep: whose subscription; "": anyone's
    data_dir: ""                  # ETH/UCY folder for replay; empty: $SZN_DATA_DIR or data/eth_ucy

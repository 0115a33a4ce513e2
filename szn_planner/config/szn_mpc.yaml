# Parameters of the szn_mpc node (szn_planner); `ros2 run szn_planner szn_mpc --ros-args
# --params-file config/szn_mpc.yaml`. Values from the paper's parameter table where it
# gives them; W3, W4, gamma and the time budget are ours.
/**/szn_mpc:  # any namespace (-r __ns:=/robot1); a bare node-name key would be skipped there
  ros__parameters:
    mode: "decoupled"           # decoupled | coupled | dcbf
    robot: "envelope"           # step bounds: envelope (the robot's walk-tested ones,
                                # szn_description/config/robot_envelope.yaml) | paper | FILE
    min_velocity: -0.1          # backward no faster than this, whatever the robot allows [m/s]
    horizon: 4                  # N walking steps
    w_goal: 3.0                 # W1: terminal (x, y, v) toward (goal, v_terminal)
    w_goal_heading: 1.0         # W2: terminal heading toward the goal bearing
    w_social: 1.0               # W3: planned step midpoints to the ESN centers [1/m^2]
    w_social_heading: 0.5       # W4: heading to the ESN social heading [1/rad^2]
    social_cost: true           # track the ESN social path
    v_terminal: 0.0             # [m/s]
    personal_space_a: 0.3       # personal space along the heading [m]
    personal_space_b: 0.2       # personal space across the heading [m]
    dcbf_gamma: 0.3             # DCBF decay, h_{q+1} >= (1 - gamma) h_q
    dcbf_radius: 0.5            # DCBF radius r [m]
    time_budget: 0.2            # after this the fallback is sent [s]; sim time with use_sim_time
    time_budget_wall_limit: 5.0  # use_sim_time: at most this much wall time per solve [s]
    on_infeasible: "evade"      # failed solve, shifted plan unsafe: evade | stop | least_violation
    safety_distance: 0.5        # collision set covers a disc of this radius, d [m]
    hard_steps: 1               # collision rows of the first steps that are hard (4: all)
    collision_steps: 7          # SZN modes: collision rows on the first steps only (>= horizon: all)
    soft_reach: true            # ESN reach rows are exact-penalty soft rows (false: hard)
    present_margin: 0.3         # people within d + this now are not approached in step 1 [m]
    present_approach_speed: 0.05  # ... faster than this [m/s]
    braking: true               # hard braking branch clear of the non-reactive sets (sent with every command either way)
    braking_intrusion: "nearest"  # branch point counts moving toward the set's nearest point | any point within safety_distance
    check_midpoints: true       # collision rows also half way through each step
    restart_violation: 0.6      # second SQP start also when inside a later set by more [m]
    max_iterations: 8           # SQP iterations per solve
    qp_solver: "daqp"           # daqp, or a CasADi conic plugin (qpoases, osqp, ...)
    model_error_gp: ""          # G_mu from a model-error GP: "" none, "shipped", or a path
    esn_weights: ""             # empty: the shipped esn_univ.npz
    ppn_weights: ""             # empty: the shipped ppn_univ.npz (coupled mode)
    goal_tolerance: 0.3         # stop stepping within this of the goal [m]
    step_width: 0.4             # lateral foot spacing for the low level [m]
    prediction_timeout: 0.15    # wait this long after a touchdown for its prediction [s]
    require_prediction: true    # no fresh prediction -> stop step (false: plan without)
    delay_compensation: true    # command for step q+1 from the LIP prediction of x_{q+1}
    frame_id: "world"
    prediction_node: szn_prediction     # only this node's predictions are used (paired by publisher GID)
    lowlevel_node: lowlevel_controller  # only this node's touchdowns and status are used
    tracker_node: pedestrian_tracker    # only this node's tracks are used
    max_stamp_lead: 10.0        # a touchdown stamped further ahead of the clock: refused [s]
    max_predicted_pedestrians: 30  # plan among the nearest this many predicted [-]
    max_goal_coordinate: 10000.0  # goals with a coordinate beyond this are refused [m]
    workspace_radius: 50.0      # goals farther from the origin: accepted with a warning [m]
    perception_max_age: 0.5     # newest detection older (or tracks vanished): slow [s]
    perception_stop_age: 2.0    # ... older than this: stop steps [s]
    stale_max_velocity: 0.2     # speed cap while perception is stale [m/s]
    vanish_min_tracks: 3        # this many within vanish_radius -> none in a step: vanished
    vanish_radius: 3.0          # "near" for vanish_min_tracks [m]
    dropped_detection_radius: 5.0   # the tracker left detections out this near: slow [m]

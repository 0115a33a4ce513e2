# Parameters of the szn_prediction node (szn_planner); `ros2 run szn_planner szn_prediction
# --ros-args --params-file config/szn_prediction.yaml`.
/**/szn_prediction:  # any namespace (-r __ns:=/robot1); a bare node-name key would be skipped there
  ros__parameters:
    weights: ""               # PPN weight file (.npz); empty: the shipped ppn_univ.npz
    sensory_radius: 4.0       # pedestrians farther than this from the robot are ignored [m]
    max_pedestrians: 30       # predict at most this many, nearest first
    z_mode: "zero"            # "zero": mean prediction; "sampled": z ~ N(0, I)
    seed: 0                   # seed of the latent samples in sampled mode
    min_valid_history: 4      # fewer observed samples in their last 8: too young for PPN
    young_track_radius: 1.5   # young tracks this near: conservative sets; farther: skipped [m]
    young_track_speed: 1.4    # the conservative sets grow at this walking speed [m/s]
    young_track_margin: 0.1   # plus this position error [m]
    calibration_coverage: 0.9 # online calibration of the first sets; 0: PPN's sets as they are
    calibration_steps: 2      # how many of the 7 sets it inflates
    calibration_window: 300   # observations per step behind the quantile
    frame_id: "world"         # frame of the published zonotopes
    publish_markers: true     # also publish visualization/pedestrian_zonotopes
    input_wait: 0.0           # lockstep: wait (steady) for a snapshot's LipState and previous plan [s]

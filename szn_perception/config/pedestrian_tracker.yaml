# Parameters of the pedestrian_tracker node (szn_perception); `ros2 run szn_perception
# pedestrian_tracker --ros-args --params-file config/pedestrian_tracker.yaml`.
# Floating-point values keep their decimal point (ROS parameters are typed).
/**/pedestrian_tracker:  # any namespace (-r __ns:=/robot1); a bare node-name key would be skipped there
  ros__parameters:
    frame_id: "world"             # frame of the detections and the tracks
    step_duration: 0.4            # history sample period, the walking step [s]
    history_length: 8             # samples per history, oldest first, last at the snapshot
    sensory_radius: 4.0           # only pedestrians this close to the robot are published [m]
    measurement_noise: 0.02       # std of a detection's x and y [m]
    acceleration_noise: 1.0       # std of the white acceleration (CV model) [m/s^2/sqrt(Hz)]
    initial_velocity_std: 1.5     # prior std of a new track's velocity [m/s]
    gate_chi2: 13.8               # Mahalanobis gate, chi^2 with 2 dof (99.9 %)
    max_gate_distance: 2.0        # hard cap of the gate [m]
    confirm_hits: 3               # associated detections before a track is published
    tentative_missing_time: 0.25  # an unconfirmed track dies after this long unseen [s]
    max_missing_time: 1.0         # a confirmed track dies after this long unseen [s]
    max_interp_gap: 0.2           # history samples in longer detection gaps: not observed [s]
    max_detections: 100           # more rows: only this many nearest the robot tracked [-]
    max_tracks: 200               # live tracks at most, tentative included [-]
    birth_min_distance: 0.2       # no new track this close to a live one [m]
    max_abs_coordinate: 10000.0   # detections farther from the origin are dropped [m]
    silence_timeout: 0.5          # no detection this long at a snapshot: silence [s]
    time_reset_threshold: 2.0     # stamps going back more than this reset the tracker [s]
    reset_confirmations: 3        # ... once this many in a row agree; fewer: outliers [-]
    future_tolerance: 0.5         # stamps later than the node clock + this are dropped [s]
    record_margin: 1.0            # how late a snapshot may come after newer detections [s]
    fallback_period: 0.4          # snapshot timer while no LipState arrives; 0 disables [s]
    fallback_timeout: 1.0         # the timer takes over after this long without LipState [s]
    snapshot_wait: 0.02           # wait (steady) for a detection stamped >= the touchdown [s]
    mocap_queue_depth: 5          # mocap messages queued while the node is busy [-]
    warn_period: 5.0              # throttle of each kind of warning [s]
    diagnostics_period: 1.0       # period of /diagnostics; 0 disables [s]

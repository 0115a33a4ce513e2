# digit_bridge: the MuJoCo Digit-like robot (physics at the model's 0.5 ms timestep).
/**/digit_bridge:  # any namespace (-r __ns:=/robot1); a bare node-name key would be skipped there
  ros__parameters:
    mode: lockstep              # 'lockstep' (deterministic) or 'realtime'
    real_time_factor: 1.0       # realtime: simulated seconds per wall second (< 1: a slower world that still does not wait) [-]
    realtime_wait_for_controller: true  # realtime: the world starts at the first joint command (a robot on its gantry)
    publish_rate: 500.0         # state publication / control rate [Hz]
    command_timeout: 0.05       # older joint commands -> joint damping only [s]
    stale_damping: 5.0          # joint damping for stale commands [N m s/rad]
    lockstep_resend_period: 0.5 # re-publish the waiting state after this wall time [s]
    model_path: ''              # empty: szn_description's digit_like.xml
    viewer: false               # MuJoCo viewer (needs a display)
    record_video: ''            # film the run headless to this MP4 (tracking camera); empty: no
    publish_clock: true         # simulation time on /clock
    push_time: -1.0             # fault injection: push the pelvis once at this sim time [s]; negative: never
    push_impulse: [0.0, 0.0, 0.0]  # fault injection: the push's impulse, world axes [N s]
    push_duration: 0.1          # fault injection: the push is spread over this time [s]

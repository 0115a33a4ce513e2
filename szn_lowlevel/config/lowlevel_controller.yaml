# lowlevel_controller: ALIP foot placement + passivity full-body control.
/**/lowlevel_controller:  # any namespace (-r __ns:=/robot1); a bare node-name key would be skipped there
  ros__parameters:
    control_rate: 500.0         # highest control rate [Hz]; ticks on every new state
    command_timeout: 1.0        # StepCommand older than this at a touchdown -> step in place [s]
    physics_timestep: 0.0005    # simulator tick, fills JointCommand.tick (lockstep) [s]
    com_height: 0.95            # ALIP H, the model's CoM height [m]
    step_duration: 0.4          # T [s]
    step_width: 0.4             # lateral foot spacing W [m]
    swing_clearance: 0.10       # swing apex [m]
    velocity_feedforward: 0.3   # share of the predicted touchdown velocity added to the command (the momentum the foot exchange loses) [-]; the shipped envelope was measured with 0.3
    model_path: ''              # empty: the packaged Digit-like model
    robot: envelope             # robot envelope every StepCommand is clamped into: 'envelope'
                                # (szn_description/config/robot_envelope.yaml, measured), 'paper' or a file
    # fall detection (szn_lowlevel.fall_detector; defaults measured against normal walking)
    fall_min_base_height: 0.6   # pelvis lower than this above the ground -> fallen [m]
    fall_max_tilt: 0.4          # pelvis z axis further than this from vertical -> fallen [rad]
    fall_contact_height: 0.05   # a sole within this of the ground is in contact [m]
    fall_no_contact_duration: 0.2  # no foot in contact this long -> fallen [s]
    fall_confirm_time: 0.01     # height / tilt beyond the bound this long -> fallen [s]
    ground_height: 0.0          # world z of the ground [m]
    fallen_damping: 5.0         # once fallen: joint damping only, no torque [N m s/rad]
    state_timeout: 2.0          # no robot state this long (wall) -> status NO_STATE [s]
    planner_node: szn_mpc       # only this node's StepCommands are executed (paired by publisher GID)
    state_node: digit_bridge    # only this node's joint states and odometry are the robot state
    status_period: 0.5          # robot/lowlevel_status and /diagnostics at least this often [s]
    # lockstep simulations only (the lockstep launch files set it): the command answering a
    # touchdown is applied step_command_delay after it (robot time) and the simulation
    # waits there for it, so runs are reproducible (szn_lowlevel.command_gate)
    wait_for_step_command: false
    step_command_delay: 0.1     # the onboard latency's p99, rounded up; >= the mocap period, < prediction_timeout [s]
    step_command_wait_limit: 10.0 # wall time after which the wait goes on without it [s]

# lowlevel_controller: ALIP foot placement + passivity full-body control.
lowlevel_controller:
  ros__parameters:
    control_rate: 500.0         # highest control rate [Hz]; ticks on every new state
    command_timeout: 1.0        # StepCommand older than this at a touchdown -> step in place [s]
    physics_timestep: 0.0005    # simulator tick, fills JointCommand.tick (lockstep) [s]
    com_height: 0.95            # ALIP H, the model's CoM height [m]
    step_duration: 0.4          # T [s]
    step_width: 0.4             # lateral foot spacing W [m]
    swing_clearance: 0.10       # swing apex [m]
    model_path: ''              # empty: the packaged Digit-like model
    robot: envelope             # robot envelope every StepCommand is clamped into: 'envelope'
                                # (szn_planner/config/robot_envelope.yaml, measured), 'paper' or a file

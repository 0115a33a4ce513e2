# step_limiter: rate limit of the StepCommands between szn_mpc and lowlevel_controller.
step_limiter:
  ros__parameters:
    max_velocity_change: 0.2    # |v - v_prev| per command [m/s] (the walk test's ramp)
    max_heading_change: 0.2     # |dtheta| per step [rad] (the walk test's largest turn)
    reset_after: 2.0            # no command this long: ramp from v = 0 again [s]

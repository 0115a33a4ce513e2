# The e2e scene with a planner that comes back 5 s (wall) after it dies and a low level
# that steps in place 0.5 s after its last command (test/test_e2e.py kills the planner).
# The lockstep world first waits 0.5 s (wall) for the dead planner's command, then walks
# on without it; the respawn delay was 4 s before that wait, which costs simulated time
# of the planner's absence the test needs (> 1.5 s).
extends: e2e_launch.yaml
description: e2e test, the planner respawns 5 s after a crash
duration: 30.0
set:
  lowlevel_controller: {command_timeout: 0.5, step_command_wait_limit: 0.5}
node_options:
  szn_mpc: {respawn: true, respawn_delay: 5.0}

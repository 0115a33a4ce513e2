# The e2e scene with a planner that comes back 8 s (wall) after it dies and a low level
# that steps in place 0.5 s after its last command (test/test_e2e_scenes.py kills the
# planner). The lockstep world first waits 0.5 s (wall) for the dead planner's command,
# then walks on without it, as fast as the machine allows: the test needs the planner
# gone for more than 1.5 s of simulated time, which 5 s of wall time missed (1.45 s) with
# both cores busy.
extends: e2e_launch.yaml
description: e2e test, the planner respawns 8 s after a crash
duration: 30.0
set:
  lowlevel_controller: {command_timeout: 0.5, step_command_wait_limit: 0.5}
node_options:
  szn_mpc: {respawn: true, respawn_delay: 8.0}

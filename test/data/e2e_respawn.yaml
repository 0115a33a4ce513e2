# The e2e scene with a planner that comes back 4 s (wall) after it dies and a low level
# that steps in place 0.5 s after its last command (test/test_e2e.py kills the planner).
extends: e2e_launch.yaml
description: e2e test, the planner respawns 4 s after a crash
duration: 30.0
set:
  lowlevel_controller: {command_timeout: 0.5}
node_options:
  szn_mpc: {respawn: true, respawn_delay: 4.0}

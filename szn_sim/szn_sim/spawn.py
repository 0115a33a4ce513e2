"""Where digit_bridge spawns the simulated robot: the one source of the robot's start in
the simulated world.

``DigitSim.reset`` stands the robot here, and the crowd of ``crowd_sim`` is built around
this start (its pedestrians spawn clear of it) unless its ``robot_start`` parameter names
another, so ``ros2 launch szn_sim world.launch.yaml`` puts both in one place.
"""
from __future__ import annotations

SPAWN_XY = (0.0, 0.0)   # world position of the pelvis at reset [m]
SPAWN_YAW = 0.0         # heading at reset [rad]: facing +x

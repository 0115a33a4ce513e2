# One planned foot placement.

uint8 SIDE_LEFT = 0  # a left foot [-]
uint8 SIDE_RIGHT = 1  # a right foot [-]

uint64 step_index  # index of the step at whose start this foot touches down [-]
geometry_msgs/Point position  # contact point in the plan's frame; z is the ground height [m]
float64 yaw  # foot yaw, counter-clockwise from the frame's +x axis [rad]
uint8 side  # SIDE_LEFT or SIDE_RIGHT [-]
builtin_interfaces/Duration time_from_start  # in a FootstepPlan: planned touchdown time after the plan's stamp; on robot/footsteps (a footstep taken) 0: its touchdown is the LipState of the same step_index [s]

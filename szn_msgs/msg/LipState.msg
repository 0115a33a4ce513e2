# The step-to-step LIP state x_q = (x, y, v, theta) at a foot-contact switch (paper Sec. IV-A),
# published by the low level at every touchdown.

uint8 STANCE_LEFT = 0  # the left foot is the stance foot [-]
uint8 STANCE_RIGHT = 1  # the right foot is the stance foot [-]

# what the low level latched for step q (szn_lowlevel.step_schedule): the planner's
# StepCommand for step q, a step of the newest command's braking branch (no command for
# step q in time), a step in place at rest, or unknown (a low level that does not say)
uint8 LATCHED_UNKNOWN = 0  # not reported: the latched_* fields are not set [-]
uint8 LATCHED_COMMAND = 1  # the StepCommand for step q [-]
uint8 LATCHED_BRAKING = 2  # a step of the newest StepCommand's braking branch [-]
uint8 LATCHED_REST = 3  # a step in place at rest (no command, or the branch walked) [-]

std_msgs/Header header  # stamp: the touchdown instant; frame_id: world
float64 x  # CoM x at the touchdown [m]
float64 y  # CoM y at the touchdown [m]
float64 sagittal_velocity  # CoM velocity along the heading at the touchdown, v_q [m/s]
float64 lateral_velocity  # CoM velocity to the left of the heading at the touchdown, beyond the periodic sway of the gait, vl_q [m/s]
float64 heading  # heading theta_q, counter-clockwise from world +x [rad]
uint64 step_index  # index q of the step that starts at this touchdown [-]
uint8 stance_foot  # stance foot of step q (STANCE_LEFT or STANCE_RIGHT) [-]
uint8 latched_source  # one of the LATCHED_* constants [-]
float64 latched_sagittal_velocity  # the latched command of step q, after the envelope's clamp: CoM velocity along the heading at the touchdown ending step q [m/s]
float64 latched_lateral_velocity  # the latched command of step q, after the clamp: CoM velocity to the left of the heading at the touchdown ending step q, beyond the periodic sway [m/s]
float64 latched_heading_change  # the latched command of step q, after the clamp: heading change over step q [rad]

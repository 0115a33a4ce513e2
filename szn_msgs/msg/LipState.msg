# The step-to-step LIP state x_q = (x, y, v, theta) at a foot-contact switch (paper Sec. IV-A),
# published by the low level at every touchdown.

uint8 STANCE_LEFT = 0  # the left foot is the stance foot [-]
uint8 STANCE_RIGHT = 1  # the right foot is the stance foot [-]

std_msgs/Header header  # stamp: the touchdown instant; frame_id: world
float64 x  # CoM x at the touchdown [m]
float64 y  # CoM y at the touchdown [m]
float64 sagittal_velocity  # CoM velocity along the heading at the touchdown, v_q [m/s]
float64 lateral_velocity  # CoM velocity to the left of the heading at the touchdown, beyond the periodic sway of the gait, vl_q [m/s]
float64 heading  # heading theta_q, counter-clockwise from world +x [rad]
uint64 step_index  # index q of the step that starts at this touchdown [-]
uint8 stance_foot  # stance foot of step q (STANCE_LEFT or STANCE_RIGHT) [-]

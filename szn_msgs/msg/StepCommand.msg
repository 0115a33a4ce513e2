# One walking-step command from the planner to the low level, latched at a touchdown.
#
# Timing: the command for step q is latched at the touchdown that starts step q and is
# executed during step q (duration step_duration). "sagittal_velocity" is the desired CoM
# velocity along the heading at the NEXT foot-contact switch, i.e. at the touchdown that ends
# step q; this is v_{q+1} of the planner's LIP model (paper eq. for v_loc) and the value
# the ALIP controller turns into a desired angular momentum L_y = m H v.
# "lateral_velocity" is defined in the same way across the heading: the desired CoM velocity
# to the left of step q's heading at the touchdown that ends step q, beyond the periodic
# lateral sway of the gait (which alternates sign at touchdowns and moves the CoM nowhere on
# average). In the LIP both axes obey the same step-to-step map, so the CoM displacement over
# step q in step q's heading frame is k (v_q + v_{q+1}) along and k (vl_q + vl_{q+1}) across,
# with k = tanh(omega T / 2) / omega (szn_planner.lip); 0 walks without side steps.
#
# The braking branch of the solve (szn_planner.mpc.braking): the steps after step q that
# stop the robot as hard as its envelope allows, clear of every pedestrian's non-reactive
# set until at rest. Element i is step q + 1 + i, defined as the fields above are for step
# q; the three arrays have the same length, 0 when the robot is at rest after step q. A
# low level that has no fresh command at a touchdown can walk them in order.

uint8 STANCE_LEFT = 0  # the left foot is the stance foot [-]
uint8 STANCE_RIGHT = 1  # the right foot is the stance foot [-]

std_msgs/Header header  # stamp: when the command was computed; frame_id: world
uint64 step_index  # index q of the step this command is for [-]
float64 sagittal_velocity  # desired CoM velocity along the heading at the touchdown ending step q [m/s]
float64 lateral_velocity  # desired CoM velocity to the left of the heading at the touchdown ending step q, beyond the periodic sway [m/s]
float64 heading_change  # heading change over step q, theta_{q+1} - theta_q [rad]
float64 step_duration  # duration of step q [s]
float64 step_width  # desired lateral distance between the two feet [m]
uint8 stance_foot  # stance foot of step q (STANCE_LEFT or STANCE_RIGHT) [-]
builtin_interfaces/Time lip_state_stamp  # header stamp of the LipState the command was planned from [s]
builtin_interfaces/Time detection_stamp  # newest pedestrian detection stamp behind the prediction used [s]
float64[] braking_sagittal_velocity  # braking step q + 1 + i: desired CoM velocity along its heading at the touchdown ending it [m/s]
float64[] braking_lateral_velocity  # braking step q + 1 + i: desired CoM velocity to the left at the touchdown ending it, beyond the sway [m/s]
float64[] braking_heading_change  # braking step q + 1 + i: heading change over it [rad]

# A joint-level command from the low-level controller to the robot (simulated or real).
# The driver applies, per joint i, tau_i = effort_i + kp_i (position_i - q_i) + kd_i (velocity_i - dq_i),
# and holds the last command between messages like a motor driver.

std_msgs/Header header  # stamp: the state the command was computed from; frame_id unused
uint64 tick  # simulation tick the command is for (lockstep mode); 0 when unused [-]
string[] name  # joint names, same order as every array below [-]
float64[] effort  # feed-forward joint torque [N m]
float64[] position  # PD position target [rad]
float64[] velocity  # PD velocity target [rad/s]
float64[] kp  # PD stiffness [N m/rad]
float64[] kd  # PD damping [N m s/rad]

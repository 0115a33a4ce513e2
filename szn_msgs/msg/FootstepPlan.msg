# The planner's horizon: foot placements and the LIP CoM waypoints at each contact switch.

std_msgs/Header header  # stamp: the touchdown the plan starts from; frame_id: world
uint64 first_step_index  # index q of the first planned step [-]
float64 step_duration  # duration of each planned step [s]
Footstep[] footsteps  # planned foot placements, in time order [-]
geometry_msgs/Point[] com_waypoints  # CoM at contact switches q .. q+N (N+1 points; the first is the current state) [m]
float64[] com_headings  # heading at each CoM waypoint [rad]
float64[] com_sagittal_velocities  # CoM velocity along the heading at each CoM waypoint [m/s]

# Predicted reachable sets of every considered pedestrian (the SZN's PPN), one step at a time.

std_msgs/Header header  # stamp: start of the first predicted step (the touchdown); frame_id: world
builtin_interfaces/Time tracks_stamp  # header stamp of the PedestrianTrackArray used [s]
builtin_interfaces/Time latest_detection_stamp  # that track array's newest detection stamp [s]
uint32 dropped_detections  # that track array's dropped_detections: detections the tracker left untracked [-]
float64 nearest_dropped_distance  # that track array's nearest_dropped_distance: +inf when none, 0 when unknown [m]
uint64 conditioned_step_index  # ego step index whose planned next step conditioned the prediction [-]
float64[2] ego_next_step  # ego next-step CoM displacement [dx, dy] the PPN was conditioned on, world axes [m]
bool ego_next_step_valid  # false when no planned step existed yet and a zero step was assumed [-]
ZonotopeSequence[] predictions  # one per pedestrian; agent_id is the track id [-]

# The tracker's snapshot of the pedestrians within the sensory radius of the robot,
# published once per walking step.

std_msgs/Header header  # stamp: snapshot time (the touchdown it was taken for); frame_id: world
float64 step_duration  # sample period of every track's history [s]
float64 sensory_radius  # only pedestrians closer than this to the robot are listed [m]
builtin_interfaces/Time latest_detection_stamp  # stamp of the newest detection message used [s]
uint32 dropped_detections  # detections left untracked (beyond max_detections, farthest from the robot first) in the messages of the step before the stamp; 0: every detection was tracked [-]
float64 nearest_dropped_distance  # distance from the robot to the nearest of those; +inf when none was dropped, 0 when the robot position was unknown (any may be near) [m]
PedestrianTrack[] tracks  # the pedestrians, in no particular order [-]

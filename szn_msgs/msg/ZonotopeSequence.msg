# One agent's reachable sets over a horizon, one zonotope per walking step.
# zonotopes[q] covers the agent's motion during step q of the horizon, i.e. it contains the
# waypoints at the start and at the end of that step (paper Def. "Social Zonotope").

int64 EGO_AGENT_ID = -1  # agent_id of the robot's own (social) reachable sets [-]

std_msgs/Header header  # stamp: start of step 0 of the horizon; frame_id: frame of every zonotope
int64 agent_id  # pedestrian track id (PedestrianTrack.id), or EGO_AGENT_ID for the robot [-]
float64 step_duration  # duration of one step of the horizon [s]
Zonotope[] zonotopes  # reachable set of each step, oldest (nearest in time) first [-]

# One tracked pedestrian: current estimate and its past, resampled at the walking-step period.
# Positions are in the frame of the enclosing PedestrianTrackArray's header (normally "world").

uint32 id  # stable track id, never reused while the tracker runs [-]
geometry_msgs/Point position  # filtered position at the array's stamp; z is 0 [m]
geometry_msgs/Vector3 velocity  # filtered velocity at the array's stamp; z is 0 [m/s]
geometry_msgs/Point[] history  # past positions, one per step period, oldest first; last = position [m]
bool[] history_valid  # history_valid[i] is false where history[i] was not observed (filled, not measured) [-]
builtin_interfaces/Time last_seen  # stamp of the last detection associated with this track [s]

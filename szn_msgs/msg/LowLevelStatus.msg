# What the low-level walking controller is doing, published at every touchdown, whenever
# its state changes, and at least once a second: whether it walks, what it did with the
# newest StepCommand (held to the robot envelope or refused) and whether the robot fell.
# The same facts go to /diagnostics (diagnostic_msgs/DiagnosticArray) for standard tools.

uint8 STATE_WALKING = 0  # walking (or stepping in place) under ALIP control [-]
uint8 STATE_FALLEN = 1  # a fall was detected: joints are damped, no step is taken, commands are ignored [-]
uint8 STATE_NO_STATE = 2  # no valid robot state has arrived yet (or it stopped): no joint command is sent [-]

uint8 COMMAND_NONE = 0  # no StepCommand for the step (none received, for a later step, or the braking branch walked): stepping in place at rest [-]
uint8 COMMAND_ACCEPTED = 1  # the newest StepCommand lies inside the robot envelope and is executed as sent [-]
uint8 COMMAND_CLAMPED = 2  # the newest StepCommand was held to the robot envelope (see message) and executed [-]
uint8 COMMAND_REFUSED = 3  # the newest StepCommand was refused (not finite, or the robot has fallen) [-]
uint8 COMMAND_BRAKING = 4  # no StepCommand for the step in time: a step of the newest one's braking branch is walked (see message) [-]

std_msgs/Header header  # stamp: the robot-state time this status describes; frame_id: world
uint8 state  # one of the STATE_* constants [-]
uint8 command  # one of the COMMAND_* constants: what happened to the newest StepCommand [-]
string message  # human-readable detail (which limits were clamped, why a fall was declared), empty when nothing to say [-]
uint64 step_index  # index of the step being walked [-]
float64 base_height  # pelvis height above the ground [m]
float64 tilt  # angle between the pelvis z axis and the world vertical [rad]
uint32 clamped_commands  # StepCommands held to the envelope since start [-]
uint32 refused_commands  # StepCommands refused since start [-]
uint32 braking_steps  # steps walked from a braking branch since start (no StepCommand in time) [-]

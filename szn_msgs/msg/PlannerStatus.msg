# What the step planner did for one step: how the solve went and which command it sent.
# Modelled on nav2_msgs' error codes: constants first, then the code and a readable message.

uint8 STATUS_OK = 0  # the solver converged to a plan that passed the independent safety check [-]
uint8 STATUS_INFEASIBLE = 1  # the solver reported the problem infeasible [-]
uint8 STATUS_TIMEOUT = 2  # the solve exceeded the time budget [-]
uint8 STATUS_SOLVER_ERROR = 3  # the solver failed otherwise (iteration limit, numerical error) [-]
uint8 STATUS_UNSAFE_SOLUTION = 4  # the solver's plan failed the independent collision/bounds check [-]
uint8 STATUS_INVALID_INPUT = 5  # an input was missing, stale or not finite [-]
uint8 STATUS_NO_GOAL = 6  # no goal has been received [-]
uint8 STATUS_GOAL_REACHED = 7  # the robot is within the goal tolerance and steps in place [-]
uint8 STATUS_PERCEPTION_STALE = 8  # the newest pedestrian detection is older than the freshness limit, or the tracks vanished all at once: the command slows or stops [-]
uint8 STATUS_ROBOT_FALLEN = 9  # the low level reports a fall (szn_msgs/LowLevelStatus): no step commands are sent [-]

uint8 FALLBACK_NONE = 0  # the command is the solver's optimal first step [-]
uint8 FALLBACK_SHIFTED_PLAN = 1  # the command is the next step of the previous, still collision-free plan [-]
uint8 FALLBACK_STOP = 2  # the command is a stop-in-place step [-]
uint8 FALLBACK_LEAST_VIOLATION = 3  # on_infeasible=least_violation: the first step of the least-violation plan, itself collision-free [-]
uint8 FALLBACK_EVADE = 4  # on_infeasible=evade: the step inside the bounds that keeps the most clearance from the predicted pedestrian sets [-]

std_msgs/Header header  # stamp: when the solve finished; frame_id: world
uint64 step_index  # index of the step the solve was for [-]
string mode  # planner mode: "decoupled", "coupled" or "dcbf" [-]
uint8 status  # one of the STATUS_* constants [-]
uint8 fallback  # one of the FALLBACK_* constants: what was sent instead of an optimal step [-]
string message  # human-readable detail of the status, empty when OK [-]
float64 solve_time  # wall time of the solve [s]
uint32 iterations  # solver iterations [-]
float64 cost  # total objective value of the returned plan [-]
string[] cost_term_names  # names of the objective terms, e.g. "terminal", "social" [-]
float64[] cost_term_values  # value of each named objective term, same order [-]
float64 min_pedestrian_clearance  # smallest distance from the planned CoM path to a predicted pedestrian center; +inf with none [m]
uint32 pedestrians_considered  # pedestrians whose predictions entered the problem [-]

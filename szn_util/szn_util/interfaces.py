"""The graph's interface contract: every topic's name, message type and QoS, once.

Nodes create their publishers and subscriptions from these entries (:func:`publisher`,
:func:`subscription`), and the launcher, the recorder and the tests read the same table,
so a topic cannot be renamed or re-QoS'd in one place only. Names are relative (resolved
in the node's namespace, so ``-r __ns:=/robot1`` moves the whole graph) except the
ROS-wide ``/clock`` and ``/diagnostics``.

QoS follows what the ROS 2 tools expect of each kind of data:

- measurements (mocap detections, odometry, IMU, wrenches, contacts): the sensor-data
  profile (best effort, depth 5), which any publisher matches; the bridge publishes the
  robot state reliable in lockstep (every state must arrive; odometry also transient
  local for a crowd stepped on it), which best-effort subscribers still hear;
- commands (StepCommand, JointCommand): reliable, depth 1 (only the newest counts);
- everything else (touchdowns, plans, predictions, statuses, markers): reliable, depth 10,
  volatile, the default of ``ros2 topic echo`` and RViz;
- the goal: ``goal_pose`` is subscribed reliable and volatile, as Nav2 subscribes it: a
  volatile subscription matches both volatile publishers (``ros2 topic pub``, RViz's 2D
  Goal Pose tool) and transient-local ones, where a transient-local subscription would
  refuse the volatile ones with an incompatible-QoS warning. The launcher publishes it
  latched (a recorder or ``ros2 topic echo`` started later still gets it) and once more
  to each subscription that matches later (a respawned planner), since a volatile
  subscription receives no history.

Actions are entries too (:class:`Action`): ``navigate_to_goal`` takes goals with
feedback and cancel, with rclpy's default QoS for each of its services and topics.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable

from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseArray, PoseStamped, Vector3Stamped, WrenchStamped
from nav_msgs.msg import Odometry
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy, \
    qos_profile_sensor_data
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import Imu, JointState
from std_msgs.msg import UInt8MultiArray
from visualization_msgs.msg import MarkerArray

from szn_msgs.action import NavigateToGoal
from szn_msgs.msg import Footstep, FootstepPlan, JointCommand, LipState, LowLevelStatus, \
    PedestrianPredictionArray, PedestrianTrackArray, PlannerStatus, StepCommand, \
    ZonotopeSequence

SENSOR = qos_profile_sensor_data
RELIABLE = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)
COMMAND = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE)
LATCHED = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                     durability=DurabilityPolicy.TRANSIENT_LOCAL)
# lockstep: every robot state must reach the low level (the simulation waits for it)
LOCKSTEP_STATE = QoSProfile(depth=5, reliability=ReliabilityPolicy.RELIABLE)
# Lockstep odometry is also kept for late subscribers that ask for it (transient local,
# 2 s of 500 Hz states): a crowd stepped on it (crowd_sim's step_on_odometry) must see
# every state from t = 0 to be reproducible, and it may match the bridge only after the
# low level has started the simulation. Volatile subscribers match it as before.
LOCKSTEP_ODOM = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE,
                           durability=DurabilityPolicy.TRANSIENT_LOCAL)
# a subscriber that hears reliable and best-effort publishers alike
ANY_RELIABILITY = QoSProfile(depth=10, reliability=ReliabilityPolicy.BEST_EFFORT)


@dataclass(frozen=True)
class Topic:
    """One topic of the graph: ``qos`` is what its publishers offer and its subscribers
    request unless a node says otherwise (and why) at the call."""

    name: str
    type: Any
    qos: QoSProfile
    description: str


MOCAP_PEDESTRIANS = Topic('mocap/pedestrians', PoseArray, SENSOR,
                          'anonymous pedestrian detections, world frame [m]')
ROBOT_JOINT_STATES = Topic('robot/joint_states', JointState, SENSOR,
                           'joint positions [rad], velocities [rad/s], applied torques [N m]')
ROBOT_ODOM = Topic('robot/odom', Odometry, SENSOR,
                   'base_link in world; twist in base_link [m, m/s, rad/s]')
ROBOT_IMU = Topic('robot/imu', Imu, SENSOR, 'pelvis IMU')
ROBOT_LEFT_FOOT_WRENCH = Topic('robot/left_foot/wrench', WrenchStamped, SENSOR,
                               'ground force on the left foot, world [N, N m]')
ROBOT_RIGHT_FOOT_WRENCH = Topic('robot/right_foot/wrench', WrenchStamped, SENSOR,
                                'ground force on the right foot, world [N, N m]')
ROBOT_FOOT_CONTACT = Topic('robot/foot_contact', UInt8MultiArray, SENSOR,
                           '[left, right], 1 = in contact')
CLOCK = Topic('/clock', Clock, QoSProfile(depth=10), 'simulation time (the bridge)')
SIM_PUSH = Topic('sim/push', Vector3Stamped, QoSProfile(depth=10),
                 'fault injection: an impulse on the pelvis, world axes [N s]')
JOINT_COMMAND = Topic('robot/joint_command', JointCommand, COMMAND,
                      'torques and PD targets, stamped with the state they answer')
LIP_STATE = Topic('robot/lip_state', LipState, RELIABLE,
                  'the achieved LIP state at each touchdown')
FOOTSTEPS = Topic('robot/footsteps', Footstep, RELIABLE, 'the footstep each touchdown took')
LOWLEVEL_STATUS = Topic('robot/lowlevel_status', LowLevelStatus, RELIABLE,
                        'walking / fallen / no state, and what happened to each command')
DIAGNOSTICS = Topic('/diagnostics', DiagnosticArray, RELIABLE, 'node health')
PEDESTRIAN_TRACKS = Topic('perception/pedestrian_tracks', PedestrianTrackArray, RELIABLE,
                          'one snapshot of the tracks per touchdown')
PEDESTRIAN_PREDICTIONS = Topic('prediction/pedestrians', PedestrianPredictionArray,
                               RELIABLE, "PPN's reachable sets of each tracked pedestrian")
PEDESTRIAN_ZONOTOPE_MARKERS = Topic('visualization/pedestrian_zonotopes', MarkerArray,
                                    RELIABLE, 'the predicted sets as RViz line strips')
GOAL_POSE = Topic('goal_pose', PoseStamped, RELIABLE, 'the navigation goal, world frame')
STEP_COMMAND = Topic('planner/step_command', StepCommand, COMMAND,
                     'the next step: velocities at its end [m/s], heading change [rad]')
FOOTSTEP_PLAN = Topic('planner/footstep_plan', FootstepPlan, RELIABLE,
                      'the planned CoM path and footsteps over the horizon')
SOCIAL_ZONOTOPES = Topic('planner/social_zonotopes', ZonotopeSequence, RELIABLE,
                         "ESN's social reachable sets of the robot")
PLANNER_STATUS = Topic('planner/status', PlannerStatus, RELIABLE,
                       'how each solve went and what was sent')
PLANNER_MARKERS = Topic('visualization/planner', MarkerArray, RELIABLE,
                        'the plan, footsteps and social sets for RViz')

ALL = tuple(v for v in dict(globals()).values() if isinstance(v, Topic))


@dataclass(frozen=True)
class Action:
    """One action of the graph (rclpy's default QoS for its services and topics)."""

    name: str
    type: Any
    description: str


NAVIGATE_TO_GOAL = Action('navigate_to_goal', NavigateToGoal,
                          'walk to a goal: feedback at each touchdown, cancel, preemption')
ACTIONS = (NAVIGATE_TO_GOAL,)


def publisher(node: Node, topic: Topic, qos: QoSProfile | None = None, **kwargs):
    """``node``'s publisher of ``topic`` (its table QoS unless ``qos``; ``kwargs`` to
    ``create_publisher``: event callbacks, say)."""
    return node.create_publisher(topic.type, topic.name, qos or topic.qos, **kwargs)


def subscription(node: Node, topic: Topic, callback: Callable, qos: QoSProfile | None = None,
                 **kwargs):
    """``node``'s subscription of ``topic`` (its table QoS unless ``qos``)."""
    return node.create_subscription(topic.type, topic.name, callback, qos or topic.qos,
                                    **kwargs)


def constant_names(msg_type: Any, prefix: str) -> dict[int, str]:
    """{value: lower-case name} of a message's constants with ``prefix``, e.g.
    ``constant_names(PlannerStatus, 'STATUS_')[7] == 'goal_reached'``."""
    return {getattr(msg_type, n): n[len(prefix):].lower() for n in dir(msg_type)
            if n.startswith(prefix) and n.isupper()}

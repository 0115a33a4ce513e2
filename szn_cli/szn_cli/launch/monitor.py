"""The launcher's own node: publishes the goal and watches the run.

Publishes ``goal_pose`` (geometry_msgs/PoseStamped, reliable, transient local: a planner
that starts or restarts later still gets it) and listens to ``planner/status``
(GOAL_REACHED, noted; ROBOT_FALLEN), ``robot/odom`` (the robot within the goal tolerance:
arrival), ``robot/lowlevel_status`` (a fall), ``robot/lip_state`` (steps),
``planner/step_command`` and ``mocap/pedestrians`` (distance to the nearest pedestrian)
to fill a :class:`RunStats`. Odometry, detections and touchdowns reach the
safety metrics with their header stamps (one clock: the simulation's in lockstep), so
the robot's position at a detection's instant is interpolated, not "the latest one".
"""
from __future__ import annotations

import numpy as np
from geometry_msgs.msg import PoseArray, PoseStamped
from nav_msgs.msg import Odometry
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy, qos_profile_sensor_data

from szn_msgs.msg import LipState, LowLevelStatus, PlannerStatus, StepCommand

from .spec import Goal
from .stats import RunStats

RELIABLE = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)
COMMAND = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE)
GOAL_QOS = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.TRANSIENT_LOCAL)


class LaunchMonitor(Node):
    """Goal publisher and run watcher of `szn launch`."""

    def __init__(self, goal: Goal | None, use_sim_time: bool, **kwargs) -> None:
        super().__init__('szn_launch_monitor', parameter_overrides=[
            Parameter('use_sim_time', value=use_sim_time)], **kwargs)
        self.stats = RunStats()
        self.t0: float | None = None        # graph time of the first clock reading [s]
        self._goal = goal
        self._goal_repeated = False
        if goal is not None:
            self.stats.goal, self.stats.tolerance = (goal.x, goal.y), goal.tolerance
            self.goal_pub = self.create_publisher(PoseStamped, 'goal_pose', GOAL_QOS)
            self._publish_goal()
        self.create_subscription(PlannerStatus, 'planner/status', self._on_status, RELIABLE)
        self.create_subscription(LipState, 'robot/lip_state', self._on_lip, RELIABLE)
        self.create_subscription(StepCommand, 'planner/step_command', self._on_command,
                                 COMMAND)
        self.create_subscription(Odometry, 'robot/odom', self._on_odom,
                                 qos_profile_sensor_data)
        # best effort hears a reliable publisher too; the status repeats every second
        self.create_subscription(LowLevelStatus, 'robot/lowlevel_status', self._on_lowlevel,
                                 QoSProfile(depth=10,
                                            reliability=ReliabilityPolicy.BEST_EFFORT))
        self.create_subscription(PoseArray, 'mocap/pedestrians', self._on_mocap,
                                 qos_profile_sensor_data)

    def _publish_goal(self) -> None:
        msg = PoseStamped()
        msg.header.frame_id = self._goal.frame_id
        msg.header.stamp = self.get_clock().now().to_msg()
        msg.pose.position.x, msg.pose.position.y = self._goal.x, self._goal.y
        msg.pose.orientation.w = 1.0
        self.goal_pub.publish(msg)

    def elapsed(self) -> float:
        """Graph time since the clock started [s] (0 before the first /clock)."""
        now = self.get_clock().now().nanoseconds * 1e-9
        if now == 0.0:
            return 0.0
        if self.t0 is None:
            self.t0 = now
        if not self._goal_repeated and now - self.t0 >= 1.0 and self._goal is not None:
            # once more on the running clock: a sim-time recorder drops the first one
            self._goal_repeated = True
            self._publish_goal()
        return now - self.t0

    def _t(self) -> float:
        return self.elapsed()

    def _on_status(self, msg: PlannerStatus) -> None:
        self.stats.on_status(msg.status, msg.solve_time, self._t(), int(msg.fallback),
                             msg.message)

    def _on_lip(self, msg: LipState) -> None:
        self.stats.on_touchdown(int(msg.step_index), msg.x, msg.y, self._t(),
                                _stamp(msg.header.stamp))

    def _on_lowlevel(self, msg: LowLevelStatus) -> None:
        self.stats.on_lowlevel_status(int(msg.state), self._t(), msg.message)

    def _on_command(self, msg: StepCommand) -> None:
        self.stats.commands += 1

    def _on_odom(self, msg: Odometry) -> None:
        p = msg.pose.pose.position
        self.stats.on_robot(p.x, p.y, self._t(), _stamp(msg.header.stamp))

    def _on_mocap(self, msg: PoseArray) -> None:
        xy = np.array([(p.position.x, p.position.y) for p in msg.poses], float)
        self.stats.on_pedestrians(xy.reshape(-1, 2), _stamp(msg.header.stamp))


def _stamp(stamp) -> float:
    """A builtin_interfaces/Time in seconds."""
    return stamp.sec + 1e-9 * stamp.nanosec

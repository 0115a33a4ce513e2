"""The launcher's own node: publishes the goal and watches the run.

Publishes ``goal_pose`` (geometry_msgs/PoseStamped, reliable, transient local, and again
to every subscription that matches later: the planner subscribes volatile, so a planner
that starts or restarts later gets it from that copy) and listens to ``planner/status``
(GOAL_REACHED, noted; ROBOT_FALLEN), ``robot/odom`` (the robot within the goal tolerance:
arrival), ``robot/lowlevel_status`` (a fall), ``robot/lip_state`` (steps),
``planner/step_command`` and ``mocap/pedestrians`` (distance to the nearest pedestrian)
to fill a :class:`RunStats`. Odometry, detections and touchdowns reach the
safety metrics with their header stamps (one clock: the simulation's in lockstep), so
the robot's position at a detection's instant is interpolated, not "the latest one".

Arrival and falls are judged only from the sources the launcher trusts (``trusted``: the
node expected to publish each of odometry, the low level's status, the planner's status
and the touchdowns, paired by publisher GID, :mod:`szn_util.sourced`): another node's
odometry at the goal or FALLEN status is dropped, logged once and listed by
:meth:`LaunchMonitor.sources_note` for the summary.
"""
from __future__ import annotations

import time

import numpy as np
from geometry_msgs.msg import PoseArray, PoseStamped
from nav_msgs.msg import Odometry
from rclpy.event_handler import PublisherEventCallbacks
from rclpy.node import Node
from rclpy.parameter import Parameter

from szn_msgs.msg import LipState, LowLevelStatus, PlannerStatus, StepCommand
from szn_util import interfaces as ifc
from szn_util.interfaces import publisher, subscription
from szn_util.sourced import sources_note, SourcedSubscription
from szn_util.stamps import to_seconds

from .graph_clock import GraphClock
from .spec import Goal
from .stats import RunStats


# The node each judged topic is trusted from, unless the launcher says otherwise.
TRUSTED = {ifc.PLANNER_STATUS.name: 'szn_mpc', ifc.LIP_STATE.name: 'lowlevel_controller',
           ifc.ROBOT_ODOM.name: 'digit_bridge', ifc.LOWLEVEL_STATUS.name: 'lowlevel_controller'}


class LaunchMonitor(Node):
    """Goal publisher and run watcher of `szn launch`."""

    def __init__(self, goal: Goal | None, use_sim_time: bool,
                 trusted: dict[str, str] | None = None, **kwargs) -> None:
        super().__init__('szn_launch_monitor', parameter_overrides=[
            Parameter('use_sim_time', value=use_sim_time)], **kwargs)
        self.stats = RunStats()
        self.clock = GraphClock()           # elapsed graph time, jumps not counted
        self._goal = goal
        self._goal_repeated = False
        if goal is not None:
            self.stats.goal, self.stats.tolerance = (goal.x, goal.y), goal.tolerance
            self._goal_msg: PoseStamped | None = None
            self.goal_pub = publisher(self, ifc.GOAL_POSE, ifc.LATCHED,
                                      event_callbacks=PublisherEventCallbacks(
                                          matched=self._on_goal_matched))
            self._publish_goal()
        trusted = {**TRUSTED, **(trusted or {})}
        self.sources = [
            SourcedSubscription(self, ifc.PLANNER_STATUS, self._on_status,
                                trusted[ifc.PLANNER_STATUS.name]),
            SourcedSubscription(self, ifc.LIP_STATE, self._on_lip, trusted[ifc.LIP_STATE.name]),
            SourcedSubscription(self, ifc.ROBOT_ODOM, self._on_odom,
                                trusted[ifc.ROBOT_ODOM.name]),
            # best effort hears a reliable publisher too; the status repeats every second
            SourcedSubscription(self, ifc.LOWLEVEL_STATUS, self._on_lowlevel,
                                trusted[ifc.LOWLEVEL_STATUS.name], ifc.ANY_RELIABILITY)]
        subscription(self, ifc.STEP_COMMAND, self._on_command)
        subscription(self, ifc.MOCAP_PEDESTRIANS, self._on_mocap)

    def _publish_goal(self) -> None:
        msg = PoseStamped()
        msg.header.frame_id = self._goal.frame_id
        msg.header.stamp = self.get_clock().now().to_msg()
        msg.pose.position.x, msg.pose.position.y = self._goal.x, self._goal.y
        msg.pose.orientation.w = 1.0
        self._goal_msg = msg
        self.goal_pub.publish(msg)

    def _on_goal_matched(self, status) -> None:
        """A new subscription of the goal (a volatile one gets no history): the goal
        once more, the same message, which a planner that already has it ignores."""
        if status.current_count_change > 0 and self._goal_msg is not None:
            self.goal_pub.publish(self._goal_msg)

    def sources_note(self) -> str:
        """The foreign publishers of the judged topics and dropped messages ('' none)."""
        return sources_note(self.sources)

    def elapsed(self) -> float:
        """Graph time since the clock started [s] (0 before the first /clock), counting
        only plausible advances of the clock (:class:`GraphClock`); a jump is logged once."""
        now = self.get_clock().now().nanoseconds * 1e-9
        if now == 0.0:
            return 0.0
        jump = self.clock.update(now, time.monotonic())
        if jump:
            self.get_logger().warn(jump)
        if not self._goal_repeated and self.clock.elapsed >= 1.0 and self._goal is not None:
            # once more on the running clock: a sim-time recorder drops the first one
            self._goal_repeated = True
            self._publish_goal()
        return self.clock.elapsed

    def _t(self) -> float:
        return self.elapsed()

    def _on_status(self, msg: PlannerStatus) -> None:
        self.stats.on_status(msg.status, msg.solve_time, self._t(), int(msg.fallback),
                             msg.message)

    def _on_lip(self, msg: LipState) -> None:
        self.stats.on_touchdown(int(msg.step_index), msg.x, msg.y, self._t(),
                                to_seconds(msg.header.stamp))

    def _on_lowlevel(self, msg: LowLevelStatus) -> None:
        self.stats.on_lowlevel_status(int(msg.state), self._t(), msg.message)

    def _on_command(self, msg: StepCommand) -> None:
        self.stats.commands += 1

    def _on_odom(self, msg: Odometry) -> None:
        p = msg.pose.pose.position
        self.stats.on_robot(p.x, p.y, self._t(), to_seconds(msg.header.stamp))

    def _on_mocap(self, msg: PoseArray) -> None:
        xy = np.array([(p.position.x, p.position.y) for p in msg.poses], float)
        self.stats.on_pedestrians(xy.reshape(-1, 2), to_seconds(msg.header.stamp))

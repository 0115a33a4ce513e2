"""The launcher's own node: sends the goal and watches the run.

When the launcher runs the planner (``goal_action``) it sends the goal through the
planner's ``navigate_to_goal`` action (szn_msgs/NavigateToGoal) and its result decides
arrival (:meth:`RunStats.on_goal_result`); the goal is sent again to a respawned planner
(:meth:`LaunchMonitor.planner_restarted`) and when a request stays unanswered for
``GOAL_RESPONSE_TIMEOUT`` (a server not yet discovering the launcher). It also publishes
``goal_pose`` (geometry_msgs/PoseStamped, reliable, transient local, and again to every
subscription that matches later: the planner subscribes volatile), the record of the
run's goal in a bag and the goal of a planner another launcher runs (the planner keeps
its action goal when the topic names the same place); without the action, ``arrival``
says what decides (:attr:`RunStats.arrival_from`: the launcher's world group judges by
the planner's rule on the touchdowns, so that both groups stop at the same touchdown).
It listens to ``planner/status`` (GOAL_REACHED, noted; ROBOT_FALLEN), ``robot/odom``
(the robot's position), ``robot/lowlevel_status`` (a fall), ``robot/lip_state`` (steps),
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
from rclpy.action import ActionClient
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.task import Future

from szn_msgs.action import NavigateToGoal
from szn_msgs.msg import LipState, LowLevelStatus, PlannerStatus, StepCommand
from szn_util import interfaces as ifc
from szn_util.interfaces import publisher, subscription
from szn_util.sourced import sources_note, SourcedSubscription
from szn_util.stamps import to_seconds
from szn_planner.goal_action import OUTCOME_NAMES

from .graph_clock import GraphClock
from .spec import Goal
from .stats import RunStats


# The node each judged topic is trusted from, unless the launcher says otherwise.
TRUSTED = {ifc.PLANNER_STATUS.name: 'szn_mpc', ifc.LIP_STATE.name: 'lowlevel_controller',
           ifc.ROBOT_ODOM.name: 'digit_bridge', ifc.LOWLEVEL_STATUS.name: 'lowlevel_controller'}
GOAL_RESPONSE_TIMEOUT = 5.0     # an unanswered goal request is sent again after this [s]


class LaunchMonitor(Node):
    """Goal publisher and run watcher of `szn launch`."""

    def __init__(self, goal: Goal | None, use_sim_time: bool,
                 trusted: dict[str, str] | None = None, goal_action: bool = False,
                 arrival: str = 'position', **kwargs) -> None:
        super().__init__('szn_launch_monitor', parameter_overrides=[
            Parameter('use_sim_time', value=use_sim_time)], **kwargs)
        self.stats = RunStats()
        self.clock = GraphClock()           # elapsed graph time, jumps not counted
        self._goal = goal
        self._goal_repeated = False
        self._client: ActionClient | None = None
        self._request: Future | None = None       # the goal request awaiting its answer
        self._requested_at = 0.0                  # time.monotonic() of that request
        self._handle = None                       # the accepted goal's ClientGoalHandle
        self.goal_feedback: NavigateToGoal.Feedback | None = None   # the latest
        if goal is not None:
            self.stats.goal, self.stats.tolerance = (goal.x, goal.y), goal.tolerance
            self._goal_pose: PoseStamped | None = None
            self.goal_pub = publisher(self, ifc.GOAL_POSE, ifc.LATCHED,
                                      event_callbacks=PublisherEventCallbacks(
                                          matched=self._on_goal_matched))
            self._publish_goal()
            self.stats.arrival_from = 'action' if goal_action else arrival
            if goal_action:
                self._client = ActionClient(self, NavigateToGoal, ifc.NAVIGATE_TO_GOAL.name)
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
        self._goal_pose = msg
        self.goal_pub.publish(msg)

    def _on_goal_matched(self, status) -> None:
        """A new subscription of the goal (a volatile one gets no history): the goal
        once more, the same message, which a planner that already has it ignores."""
        if status.current_count_change > 0 and self._goal_pose is not None:
            self.goal_pub.publish(self._goal_pose)

    def destroy_node(self) -> None:
        if self._client is not None:      # Node.destroy_node leaves action clients alone
            self._client.destroy()
        super().destroy_node()

    def _goal_msg(self) -> NavigateToGoal.Goal:
        msg = NavigateToGoal.Goal(tolerance=float(self._goal.tolerance))
        msg.pose.header.frame_id = self._goal.frame_id
        msg.pose.header.stamp = self.get_clock().now().to_msg()
        msg.pose.pose.position.x, msg.pose.pose.position.y = self._goal.x, self._goal.y
        msg.pose.pose.orientation.w = 1.0
        return msg

    def send_goal(self) -> None:
        """Send the goal through the action when the server is there and no request is
        pending, or again when one has waited ``GOAL_RESPONSE_TIMEOUT``; once its result
        came, nothing more. Called by the launcher's loop."""
        if self._client is None or self.stats.goal_outcome is not None or \
                self._handle is not None:
            return
        waited = time.monotonic() - self._requested_at
        if self._request is not None and waited < GOAL_RESPONSE_TIMEOUT:
            return
        if not self._client.server_is_ready():
            return
        request = self._client.send_goal_async(self._goal_msg(),
                                               feedback_callback=self._on_feedback)
        self._request, self._requested_at = request, time.monotonic()
        request.add_done_callback(lambda f: self._on_goal_response(f, request))

    def planner_restarted(self) -> None:
        """The planner was respawned: its goals went with the old process; send again."""
        self._request, self._handle = None, None

    def _on_goal_response(self, future: Future, request: Future) -> None:
        if request is not self._request:          # superseded by a later request
            return
        handle = future.result()
        self._request = None
        if not handle.accepted:
            self.stats.on_goal_result('refused', 'the goal request was rejected', self._t())
            return
        self._handle = handle
        handle.get_result_async().add_done_callback(
            lambda f: self._on_goal_result(f, handle))

    def _on_goal_result(self, future: Future, handle) -> None:
        if handle is not self._handle:            # a goal of a planner since restarted
            return
        result = future.result().result
        outcome = OUTCOME_NAMES.get(result.outcome, str(result.outcome))
        self.stats.on_goal_result(outcome, result.reason, self._t())
        self.get_logger().info(f'navigate_to_goal: {outcome}: {result.reason}')

    def _on_feedback(self, msg) -> None:
        self.goal_feedback = msg.feedback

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

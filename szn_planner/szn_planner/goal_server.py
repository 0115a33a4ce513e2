"""The ``navigate_to_goal`` action server of the szn_mpc node (szn_msgs/NavigateToGoal).

A thin rclpy wrapper around :mod:`szn_planner.goal_action`: every goal request is
accepted by the protocol and then either taken (it becomes the step loop's goal, with
its tolerance, and preempts the active one) or ended at once with OUTCOME_REFUSED and
the reason (a ROS 2 goal response carries no reason). The node reports each touchdown
(:meth:`GoalActionServer.on_touchdown`: feedback, and the goal's end when the CoM is
within the tolerance or after a cancel), a fall (:meth:`on_fall`) and a goal taken from
``goal_pose`` (:meth:`preempt`; one naming the action goal's place is not taken:
:meth:`names_active_goal`). A cancel clears the step loop's goal at once, so the command sent at
the next touchdown is the planner's stop step (inside the robot's bounds, never NaN);
the goal ends CANCELED there. The execute callback is a coroutine that waits for the
goal's end, so the node's single-threaded executor never blocks on it.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np
from action_msgs.msg import GoalStatus
from rclpy.action import ActionServer, CancelResponse, GoalResponse
from rclpy.action.server import ServerGoalHandle
from rclpy.node import Node
from rclpy.task import Future

from szn_msgs.action import NavigateToGoal
from szn_msgs.msg import LipState
from szn_util import interfaces as ifc

from .goal_action import Ending, goal_problem, GoalProgress, OUTCOME_CANCELLED, \
    OUTCOME_FELL, OUTCOME_NAMES, OUTCOME_REACHED, refused
from .step_loop import StepLoop


@dataclass
class _Active:
    handle: ServerGoalHandle
    progress: GoalProgress
    done: Future                 # set to the goal's Ending


class GoalActionServer:
    """``navigate_to_goal`` for ``node``, whose goals are ``loop``'s; goals in
    ``frame_id``, tolerances 0 (``loop.goal_tolerance``) or within ``tolerance_range``
    [m]; ``on_refused(reason)`` reports a refused goal (the node's PlannerStatus)."""

    def __init__(self, node: Node, loop: StepLoop, frame_id: str,
                 tolerance_range: tuple[float, float],
                 on_refused: Callable[[str], None]) -> None:
        self.node, self.loop, self.frame_id = node, loop, frame_id
        self.tolerance_range = tolerance_range
        self.on_refused = on_refused
        self.active: _Active | None = None
        self.server = ActionServer(
            node, NavigateToGoal, ifc.NAVIGATE_TO_GOAL.name, self._execute,
            goal_callback=lambda request: GoalResponse.ACCEPT,
            cancel_callback=self._on_cancel)

    def destroy(self) -> None:
        self.server.destroy()

    # -- the protocol ------------------------------------------------------------------
    async def _execute(self, handle: ServerGoalHandle) -> NavigateToGoal.Result:
        """Take or refuse the goal, then wait for its end."""
        request = handle.request
        p, q = request.pose.pose.position, request.pose.pose.orientation
        tolerance = float(request.tolerance)
        problem = goal_problem((p.x, p.y, p.z, q.x, q.y, q.z, q.w),
                               request.pose.header.frame_id, tolerance, self.frame_id,
                               self.tolerance_range)
        tolerance = tolerance or self.loop.goal_tolerance
        warning = ''
        if not problem:
            try:
                warning = self.loop.set_goal((p.x, p.y), tolerance)
            except ValueError as err:
                problem = str(err)
        if problem:
            self.on_refused(problem)          # logs it; the active goal (if any) stays
            handle.abort()
            return _result(refused(problem))
        if warning:
            self.node.get_logger().warn(warning)
        self.preempt(f'a new goal ({p.x:.2f}, {p.y:.2f})')
        active = _Active(handle, GoalProgress((p.x, p.y), tolerance), Future())
        self.active = active
        self.node.get_logger().info(f'goal ({p.x:.2f}, {p.y:.2f}) from navigate_to_goal, '
                                    f'tolerance {tolerance:g} m')
        ending: Ending = await active.done
        if ending.outcome == OUTCOME_REACHED:
            handle.succeed()
        elif ending.outcome == OUTCOME_CANCELLED and \
                handle.status == GoalStatus.STATUS_CANCELING:
            handle.canceled()
        else:                                  # fell, or preempted without a cancel
            handle.abort()
        # one logging call site per severity: rclpy refuses a call site whose severity
        # changes (ValueError), which here would replace the result by an empty one
        text = f'navigate_to_goal: {OUTCOME_NAMES[ending.outcome]}: {ending.reason}'
        if ending.outcome == OUTCOME_REACHED:
            self.node.get_logger().info(text)
        else:
            self.node.get_logger().warn(text)
        return _result(ending)

    def _on_cancel(self, handle: ServerGoalHandle) -> CancelResponse:
        """A cancel of the active goal is accepted: the loop's goal goes at once (the next
        command is a stop step) and the goal ends at the next touchdown."""
        active = self.active
        if active is None or active.handle is not handle:
            return CancelResponse.REJECT
        active.progress.cancelling = True
        self.loop.clear_goal('goal cancelled (navigate_to_goal)')
        self.node.get_logger().info('navigate_to_goal: cancel accepted: the next command is '
                                    'a stop step')
        return CancelResponse.ACCEPT

    def _finish(self, outcome: int, reason: str) -> None:
        """End the active goal (if any) with ``outcome`` and ``reason``."""
        active, self.active = self.active, None
        if active is not None:
            active.done.set_result(active.progress.end(outcome, reason))

    # -- the node's events -------------------------------------------------------------
    def names_active_goal(self, x: float, y: float) -> bool:
        """Whether a goal (x, y) [m] from ``goal_pose`` names the active action goal's
        place: the node keeps the action goal as it is (a launcher of another process
        group publishes the same goal on the topic)."""
        return self.active is not None and self.active.progress.same_place(x, y)

    def preempt(self, by: str) -> None:
        """A goal taken from elsewhere (``by`` says which) ends the active action goal."""
        self._finish(OUTCOME_CANCELLED, f'preempted by {by}')

    def on_touchdown(self, lip: LipState, pedestrians: np.ndarray | None, status: int,
                     message: str, command_step: int) -> None:
        """The touchdown ``lip`` was answered (for step ``command_step``, with the
        planner's ``status`` and ``message``); ``pedestrians``: their positions at it."""
        active = self.active
        if active is None:
            return
        progress, ending = active.progress.touchdown(lip.x, lip.y, pedestrians,
                                                     command_step)
        fb = NavigateToGoal.Feedback(distance_remaining=progress.distance,
                                     steps=progress.steps, planner_status=status,
                                     planner_message=message,
                                     min_pedestrian_clearance=progress.min_clearance)
        fb.current_pose.header.stamp, fb.current_pose.header.frame_id = lip.header.stamp, \
            self.frame_id
        fb.current_pose.pose.position.x, fb.current_pose.pose.position.y = lip.x, lip.y
        heading = lip.heading if math.isfinite(lip.heading) else 0.0
        fb.current_pose.pose.orientation.z = math.sin(heading / 2)
        fb.current_pose.pose.orientation.w = math.cos(heading / 2)
        active.handle.publish_feedback(fb)
        if ending is not None:
            self.active = None
            active.done.set_result(ending)

    def on_fall(self, message: str) -> None:
        """The low level reports a fall: the active goal ends (and is not walked on to
        when the robot walks again)."""
        if self.active is not None:
            self.loop.clear_goal('the robot fell: the action goal ended')
            self._finish(OUTCOME_FELL, f'the low level reports a fall: {message}')


def _result(ending: Ending) -> NavigateToGoal.Result:
    return NavigateToGoal.Result(outcome=ending.outcome, reason=ending.reason,
                                 distance_remaining=ending.distance, steps=ending.steps,
                                 min_pedestrian_clearance=ending.min_clearance)

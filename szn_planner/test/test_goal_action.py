"""The navigate_to_goal action (szn_msgs/NavigateToGoal): its ROS-free logic, and the
szn_mpc node driven by rclpy's ActionClient on simulated time (the test plays the low
level and the prediction, as in test_mpc_node): feedback at each touchdown, reached,
cancel (a stop step, then CANCELED), preemption by a new goal and by goal_pose, refused
goals with their reason, a fall."""
import math

import numpy as np
import pytest
from action_msgs.msg import GoalStatus
from rclpy.action import ActionClient
from test_mpc_node import _goal, _prediction, _touchdown, Graph

from szn_msgs.action import NavigateToGoal
from szn_msgs.msg import LowLevelStatus, PlannerStatus
from szn_planner import goal_action
from szn_planner.goal_action import goal_problem, GoalProgress


def test_outcome_constants_match_the_action() -> None:
    for name in dir(goal_action):
        if name.startswith('OUTCOME_') and name != 'OUTCOME_NAMES':
            assert getattr(NavigateToGoal.Result, name) == getattr(goal_action, name), name


POSE = (1.0, 2.0, 0.0, 0.0, 0.0, 0.0, 1.0)


@pytest.mark.parametrize('pose, frame, tolerance, expected', [
    (POSE, 'world', 0.4, ''),
    (POSE, '', 0.0, ''),                                    # the planner's frame and tolerance
    ((math.nan,) + POSE[1:], 'world', 0.4, 'non-finite pose (x)'),
    (POSE[:6] + (math.inf,), 'world', 0.4, 'non-finite pose (qw)'),
    (POSE, 'map', 0.4, "frame 'map', expected 'world'"),
    (POSE, 'world', -0.1, 'tolerance -0.1 m out of range'),
    (POSE, 'world', 20.0, 'tolerance 20 m out of range'),
    (POSE, 'world', math.nan, 'tolerance nan m out of range'),
])
def test_goal_requests_are_refused_with_the_reason(pose, frame, tolerance, expected) -> None:
    problem = goal_problem(pose, frame, tolerance, 'world', (0.01, 10.0))
    assert problem.startswith(expected) and bool(problem) == bool(expected), problem


def test_progress_reaches_at_the_first_touchdown_within_the_tolerance() -> None:
    p = GoalProgress((2.0, 0.0), 0.4)
    progress, ending = p.touchdown(0.0, 0.0, np.array([[1.0, 1.0], [3.0, 0.0]]), 1)
    assert ending is None and progress.distance == 2.0 and progress.steps == 1
    assert progress.min_clearance == pytest.approx(math.sqrt(2))
    progress, ending = p.touchdown(1.0, 0.0, None, 2)         # no pedestrians this time
    assert ending is None and progress.min_clearance == pytest.approx(math.sqrt(2))
    progress, ending = p.touchdown(1.7, 0.0, np.array([[2.0, 0.5]]), 3)
    assert ending.outcome == goal_action.OUTCOME_REACHED and ending.steps == 3
    assert ending.distance == pytest.approx(0.3) and '0.30 m from the goal' in ending.reason
    assert ending.min_clearance == pytest.approx(math.hypot(0.3, 0.5))


def test_a_cancelled_goal_ends_at_the_next_touchdown_even_at_the_goal() -> None:
    p = GoalProgress((1.0, 0.0), 0.4)
    p.cancelling = True
    _, ending = p.touchdown(1.0, 0.0, None, 8)
    assert ending.outcome == goal_action.OUTCOME_CANCELLED
    assert ending.reason == 'a stop step was sent for step 8'
    with pytest.raises(ValueError):
        GoalProgress((1.0, 0.0), 0.0)


def test_the_loop_stops_within_the_smaller_tolerance_and_says_why_without_goal(
        context) -> None:
    g = Graph(context)
    try:
        loop = g.node.loop
        loop.set_goal((3.0, 0.0), 1.0)
        assert loop.stop_tolerance == loop.goal_tolerance == 0.3      # never looser
        loop.set_goal((3.0, 0.0), 0.1)
        assert loop.stop_tolerance == 0.1
        loop.set_goal((3.0, 0.0))
        assert loop.stop_tolerance == 0.3
        loop.clear_goal('goal cancelled')
        assert loop.goal is None and loop.stop_tolerance == 0.3
    finally:
        g.close()


class Client:
    """An ActionClient of the node under test, its feedback and results."""

    def __init__(self, g: Graph) -> None:
        self.g = g
        self.client = ActionClient(g.io, NavigateToGoal, 'navigate_to_goal')
        self.feedback: list = []
        assert g.spin_until(self.client.server_is_ready, 10.0), 'no action server'

    def send(self, x, y, tolerance=0.4, frame='world'):
        goal = NavigateToGoal.Goal(tolerance=tolerance)
        goal.pose = _goal(x, y, frame)
        future = self.client.send_goal_async(
            goal, feedback_callback=lambda m: self.feedback.append(m.feedback))
        assert self.g.spin_until(future.done, 10.0)
        handle = future.result()
        assert handle.accepted                     # refusals end at once, with a reason
        return handle, handle.get_result_async()


def _step(g: Graph, sec: int, x: float, index: int, peds=()) -> None:
    """A touchdown at (x, 0) and its prediction; waits for its command and status."""
    n, m = len(g.cmds), len(g.status)
    g.set_clock(float(sec))
    g.lip.publish(_touchdown(sec, x=x, index=index))
    g.pred.publish(_prediction(sec, list(peds)))
    assert g.spin_until(lambda: len(g.cmds) > n and len(g.status) > m), 'no command'


def test_an_action_goal_is_reached_with_feedback_at_each_touchdown(context) -> None:
    g = Graph(context)
    try:
        c = Client(g)
        handle, result = c.send(2.0, 0.0, tolerance=0.4)
        assert g.spin_until(lambda: g.node.loop.goal is not None, 5.0)
        _step(g, 3, 0.0, 1, [(4, (0.5, 0.8))])
        assert g.spin_until(lambda: c.feedback, 5.0), 'no feedback'
        fb = c.feedback[0]
        assert fb.distance_remaining == pytest.approx(2.0) and fb.steps == 1
        assert fb.planner_status == PlannerStatus.STATUS_OK, fb.planner_message
        assert fb.min_pedestrian_clearance == pytest.approx(math.hypot(0.5, 0.8))
        assert fb.current_pose.header.stamp.sec == 3
        assert fb.current_pose.header.frame_id == 'world'
        assert not result.done()
        _step(g, 4, 1.7, 2)
        assert g.spin_until(result.done, 5.0), 'no result'
        r = result.result()
        assert r.status == GoalStatus.STATUS_SUCCEEDED
        assert r.result.outcome == NavigateToGoal.Result.OUTCOME_REACHED, r.result.reason
        assert r.result.steps == 2 and r.result.distance_remaining == pytest.approx(0.3)
        assert len(c.feedback) == 2 and c.feedback[1].steps == 2
        # the robot holds the goal: later touchdowns are answered, no more feedback
        _step(g, 5, 1.7, 3)
        g.spin_for(0.2)
        assert len(c.feedback) == 2 and g.node.loop.goal is not None
        # the next goal on the same node ends otherwise (a cancel): its result is complete
        handle, result = c.send(6.0, 0.0)
        cancel = handle.cancel_goal_async()
        assert g.spin_until(cancel.done, 5.0)
        _step(g, 6, 1.8, 4)
        assert g.spin_until(result.done, 5.0), 'no result'
        r = result.result()
        assert r.status == GoalStatus.STATUS_CANCELED
        assert r.result.outcome == NavigateToGoal.Result.OUTCOME_CANCELLED
        assert r.result.reason == 'a stop step was sent for step 5', r.result.reason
    finally:
        g.close()


def test_a_cancel_sends_a_stop_step_then_ends_the_goal(context) -> None:
    g = Graph(context)
    try:
        c = Client(g)
        handle, result = c.send(6.0, 0.0)
        _step(g, 3, 0.0, 1)
        assert g.cmds[-1].sagittal_velocity > 0.3       # walking off toward the goal
        cancel = handle.cancel_goal_async()
        assert g.spin_until(cancel.done, 5.0)
        assert cancel.result().goals_canceling
        assert g.node.loop.goal is None and not result.done()
        v = g.cmds[-1].sagittal_velocity
        _step(g, 4, 0.2, 2)
        st = g.status[-1]
        assert st.status == PlannerStatus.STATUS_NO_GOAL and 'cancelled' in st.message
        assert st.fallback == PlannerStatus.FALLBACK_STOP
        assert math.isfinite(g.cmds[-1].sagittal_velocity) and \
            g.cmds[-1].sagittal_velocity < v                    # slowing down
        assert g.spin_until(result.done, 5.0), 'no result'
        r = result.result()
        assert r.status == GoalStatus.STATUS_CANCELED
        assert r.result.outcome == NavigateToGoal.Result.OUTCOME_CANCELLED
        assert 'stop step' in r.result.reason and r.result.steps == 2
    finally:
        g.close()


def test_refused_goals_say_why_and_keep_the_active_goal(context) -> None:
    g = Graph(context)
    try:
        c = Client(g)
        handle, active = c.send(6.0, 0.0)
        for args, reason in [((1.0, 0.0, 0.4, 'map'), "frame 'map'"),
                             ((1.0, 0.0, 50.0), 'tolerance 50 m out of range'),
                             ((1e5, 0.0), 'max_goal_coordinate'),
                             ((math.nan, 0.0), 'non-finite pose')]:
            _, result = c.send(*args)
            assert g.spin_until(result.done, 5.0), args
            r = result.result()
            assert r.status == GoalStatus.STATUS_ABORTED
            assert r.result.outcome == NavigateToGoal.Result.OUTCOME_REFUSED
            assert reason in r.result.reason, (args, r.result.reason)
        assert not active.done() and tuple(g.node.loop.goal) == (6.0, 0.0)
        assert any(s.status == PlannerStatus.STATUS_INVALID_INPUT and
                   "frame 'map'" in s.message for s in g.status)
    finally:
        g.close()


def test_a_new_goal_preempts_and_goal_pose_too_unless_it_names_the_same_place(
        context) -> None:
    g = Graph(context)
    try:
        c = Client(g)
        _, first = c.send(6.0, 0.0)
        _, second = c.send(3.0, 1.0, tolerance=0.2)
        assert g.spin_until(first.done, 5.0)
        r = first.result()
        assert r.status == GoalStatus.STATUS_ABORTED
        assert r.result.outcome == NavigateToGoal.Result.OUTCOME_CANCELLED
        assert 'preempted by a new goal (3.00, 1.00)' in r.result.reason
        assert tuple(g.node.loop.goal) == (3.0, 1.0) and g.node.loop.stop_tolerance == 0.2
        # the same place on goal_pose (another process group's launcher): nothing changes
        g.goal.publish(_goal(3.0, 1.0))
        g.spin_for(0.3)
        assert not second.done() and g.node.loop.stop_tolerance == 0.2
        g.goal.publish(_goal(4.0, 0.0))
        assert g.spin_until(second.done, 5.0)
        assert 'goal_pose (4.00, 0.00)' in second.result().result.reason
        assert tuple(g.node.loop.goal) == (4.0, 0.0)
    finally:
        g.close()


def test_a_fall_ends_the_goal(context) -> None:
    g = Graph(context)
    fallen = g.io.create_publisher(LowLevelStatus, 'robot/lowlevel_status', 10)
    try:
        c = Client(g)
        _, result = c.send(6.0, 0.0)
        _step(g, 3, 0.0, 1)
        fallen.publish(LowLevelStatus(state=LowLevelStatus.STATE_FALLEN, step_index=2,
                                      message='tilt 1.2 rad > 0.8 rad'))
        assert g.spin_until(result.done, 5.0)
        r = result.result()
        assert r.status == GoalStatus.STATUS_ABORTED
        assert r.result.outcome == NavigateToGoal.Result.OUTCOME_FELL
        assert 'tilt 1.2 rad' in r.result.reason and g.node.loop.goal is None
    finally:
        g.close()

"""End to end: goals through the planner's navigate_to_goal action (szn_msgs/NavigateToGoal)
in the short lockstep scene (MuJoCo robot, ORCA crowd of three, low level, tracker,
prediction, planner), driven by rclpy's ActionClient on the graph's domain:

- a goal in another frame is refused at once, with the reason;
- a goal 1.2 m ahead is reached: feedback comes at every touchdown (distance remaining
  falling, steps counting, the planner's status, the clearance), the result is REACHED;
- a goal 6 m ahead, cancelled three touchdowns in: the result is CANCELLED and the robot
  comes to rest (stop steps, then touchdowns at walking speed below 0.15 m/s).

About 8 s of simulated time; the scene has no goal of its own (the launcher sends none).
"""
from __future__ import annotations

import math
import signal
import threading
import time

import pytest
from domains import domain
from test_e2e import CommandProbe, DATA, launch

WALL_TIMEOUT = 240      # the graph's start (about 20 s) and 8 s of lockstep time, loaded


class GoalClient(CommandProbe):
    """The test's probe node on the graph's domain (its StepCommands in ``commands``)
    with the ActionClient and the touchdowns."""

    def __init__(self, domain_id: int) -> None:
        from rclpy.action import ActionClient
        from szn_msgs.action import NavigateToGoal
        from szn_msgs.msg import LipState
        super().__init__(domain_id, use_sim_time=False)
        self.client = ActionClient(self.node, NavigateToGoal, 'navigate_to_goal')
        self.lips: list = []
        self.node.create_subscription(LipState, 'robot/lip_state', self.lips.append, 50)

    def send(self, x: float, y: float, tolerance: float, frame: str = 'world'):
        """Send a goal: (goal handle, result future, the feedback list it fills)."""
        from szn_msgs.action import NavigateToGoal
        goal = NavigateToGoal.Goal(tolerance=tolerance)
        goal.pose.header.frame_id = frame
        goal.pose.pose.position.x, goal.pose.pose.position.y = x, y
        feedback: list = []
        future = self.client.send_goal_async(
            goal, feedback_callback=lambda m: feedback.append(m.feedback))
        handle = wait(future.done, 30.0) and future.result()
        assert handle and handle.accepted
        return handle, handle.get_result_async(), feedback

    def close(self) -> None:
        self.running = False               # the spin thread first, then the client
        self.thread.join(timeout=2)
        self.client.destroy()
        super().close()


def wait(cond, timeout: float) -> bool:
    deadline = time.monotonic() + timeout
    while not cond() and time.monotonic() < deadline:
        time.sleep(0.05)
    return cond()


@pytest.fixture
def graph():
    """The scene under `szn launch` and the client on its domain; the launcher is
    interrupted at the end (exit 130: no goal of its own)."""
    d = domain()
    p = launch([str(DATA / 'e2e_goal_action.yaml'), '--domain-id', str(d), '--headless',
                '--timeout', str(WALL_TIMEOUT)])
    lines: list[str] = []
    reader = threading.Thread(target=lambda: lines.extend(p.stdout), daemon=True)
    reader.start()
    client = GoalClient(d)
    try:
        yield client, p, lines
    finally:
        client.close()
        if p.poll() is None:
            p.send_signal(signal.SIGINT)
        p.wait(timeout=60)
        reader.join(timeout=5)


def test_goals_through_the_action_refused_reached_and_cancelled(graph) -> None:
    from action_msgs.msg import GoalStatus
    from szn_msgs.action import NavigateToGoal
    client, p, lines = graph
    out = lambda: ''.join(lines)[-3000:]                          # noqa: E731
    assert wait(client.client.server_is_ready, 120.0), out()
    # refused: the wrong frame, at once and with the reason
    _, result, _ = client.send(1.2, 0.0, 0.4, frame='map')
    assert wait(result.done, 10.0), out()
    r = result.result()
    assert r.status == GoalStatus.STATUS_ABORTED
    assert r.result.outcome == NavigateToGoal.Result.OUTCOME_REFUSED
    assert "frame 'map', expected 'world'" in r.result.reason
    # reached, with feedback at every touchdown
    _, result, feedback = client.send(1.2, 0.0, 0.4)
    assert wait(result.done, WALL_TIMEOUT / 2), out()
    r = result.result()
    assert r.status == GoalStatus.STATUS_SUCCEEDED, r.result.reason
    assert r.result.outcome == NavigateToGoal.Result.OUTCOME_REACHED
    assert r.result.distance_remaining <= 0.4 and r.result.steps == len(feedback) >= 3
    assert [f.steps for f in feedback] == list(range(1, len(feedback) + 1))
    assert feedback[0].distance_remaining > feedback[-1].distance_remaining
    assert all(0.0 < f.min_pedestrian_clearance for f in feedback)
    assert math.isclose(r.result.min_pedestrian_clearance,
                        feedback[-1].min_pedestrian_clearance)
    # cancelled three touchdowns in: stop steps, the robot comes to rest
    handle, result, feedback = client.send(6.0, 0.0, 0.4)
    assert wait(lambda: len(feedback) >= 3, 60.0), out()
    cancel = handle.cancel_goal_async()
    assert wait(cancel.done, 10.0) and cancel.result().goals_canceling
    assert wait(result.done, 30.0), out()
    r = result.result()
    assert r.status == GoalStatus.STATUS_CANCELED, r.result.reason
    assert r.result.outcome == NavigateToGoal.Result.OUTCOME_CANCELLED
    n = len(client.lips)
    assert wait(lambda: len(client.lips) >= n + 6, 60.0), out()
    v = [abs(m.sagittal_velocity) for m in client.lips[n + 4:n + 6]]
    assert max(v) < 0.15, [m.sagittal_velocity for m in client.lips[n - 3:]]
    after = [c for c in client.commands if c.step_index > client.lips[n - 1].step_index + 1]
    assert after and all(math.isfinite(c.sagittal_velocity) and c.sagittal_velocity < 0.15
                         for c in after[2:]), [c.sagittal_velocity for c in after]

"""The launcher's monitor sends the scene's goal through navigate_to_goal and the result
decides arrival; a respawned planner gets the goal again, and the old one's result (never
coming) does not count. A test node plays the planner's action server."""
from __future__ import annotations

import os
import time

import rclpy
from rclpy.action import ActionServer
from rclpy.executors import SingleThreadedExecutor
from rclpy.task import Future

from szn_cli.launch.spec import Goal
from szn_msgs.action import NavigateToGoal


def test_the_goal_goes_through_the_action_again_after_a_planner_restart() -> None:
    from szn_cli.launch.monitor import LaunchMonitor
    context = rclpy.Context()
    rclpy.init(context=context, domain_id=100 + (os.getpid() + 71) % 100)
    monitor = LaunchMonitor(Goal(2.0, 0.5, tolerance=0.3), False, goal_action=True,
                            context=context)
    planner = rclpy.create_node('fake_planner', context=context)
    goals, first_done = [], Future()

    async def execute(handle):
        goals.append(handle.request)
        if len(goals) == 1:                     # the planner that dies: no result
            await first_done
            handle.abort()
            return NavigateToGoal.Result()
        handle.succeed()
        return NavigateToGoal.Result(outcome=NavigateToGoal.Result.OUTCOME_REACHED,
                                     reason='the CoM at a touchdown is 0.20 m from the goal')
    server = ActionServer(planner, NavigateToGoal, 'navigate_to_goal', execute)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(monitor)
    executor.add_node(planner)

    def spin_until(cond, timeout=20.0) -> bool:
        deadline = time.monotonic() + timeout
        while not cond() and time.monotonic() < deadline:
            monitor.send_goal()                 # what the launcher's loop calls
            executor.spin_once(timeout_sec=0.05)
        return cond()
    try:
        assert spin_until(lambda: goals), 'the monitor sent no goal'
        g = goals[0]
        assert (g.pose.pose.position.x, g.pose.pose.position.y, g.tolerance) == (2.0, 0.5, 0.3)
        assert g.pose.header.frame_id == 'world'
        assert not spin_until(lambda: len(goals) > 1, 1.0)    # one goal while it runs
        monitor.planner_restarted()
        assert spin_until(lambda: monitor.stats.reached), 'no result after the restart'
        assert len(goals) == 2 and monitor.stats.goal_outcome == 'reached'
        assert monitor.stats.reached_by.startswith('navigate_to_goal: the CoM')
        first_done.set_result(None)             # the old goal's end changes nothing
        spin_until(lambda: False, 0.5)
        assert monitor.stats.goal_outcome == 'reached' and len(goals) == 2
    finally:
        executor.shutdown()
        server.destroy()
        planner.destroy_node()
        monitor.destroy_node()
        context.try_shutdown()

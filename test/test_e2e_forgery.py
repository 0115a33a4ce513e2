"""End to end, issue 23 items 3 and 4: a node on the ROS domain that forges the graph's
inputs does not steer, stop or end the run.

Beside the short lockstep scene under ``szn launch`` (test/data/e2e_launch.yaml: 3 m to
the goal past three pedestrians), a forger in this process, at every touchdown, sends a
StepCommand that copies its stamp and step (a 0.26 rad turn in place) and an empty
prediction stamped like it (before the real one: it would hide every pedestrian), and
every 0.5 s of wall time a LowLevelStatus FALLEN and an Odometry at the goal. Before the
source check the run ended at once: 'fell: yes' (exit 3) or 'reached goal: yes' on the
forged odometry. Now the robot walks to the goal as the planner says, without a lockstep
stall, and the low level, the planner and the launcher name the forger.
"""
from __future__ import annotations

import json
import os
import subprocess
import time
from pathlib import Path

from domains import domain

ROOT = Path(__file__).resolve().parents[1]
ENV = {**os.environ, 'OMP_NUM_THREADS': '1'}
WALL_LIMIT = 300            # [s] the lockstep world runs slower on a loaded machine


class Forger:
    """The forging node and what it heard of the graph's reports."""

    def __init__(self, domain_id: int) -> None:
        import rclpy
        from nav_msgs.msg import Odometry
        from rclpy.qos import QoSProfile, ReliabilityPolicy

        from szn_msgs.msg import LipState, LowLevelStatus, PedestrianPredictionArray, \
            PlannerStatus, StepCommand

        self.context = rclpy.Context()
        rclpy.init(context=self.context, domain_id=domain_id)
        self.node = rclpy.create_node('e2e_forger', context=self.context)
        reliable = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)
        self.cmd = self.node.create_publisher(
            StepCommand, 'planner/step_command',
            QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE))
        self.pred = self.node.create_publisher(PedestrianPredictionArray,
                                               'prediction/pedestrians', reliable)
        self.status = self.node.create_publisher(LowLevelStatus, 'robot/lowlevel_status',
                                                 reliable)
        self.odom = self.node.create_publisher(Odometry, 'robot/odom', reliable)
        self.types = (StepCommand, PedestrianPredictionArray, LowLevelStatus, Odometry)
        self.lowlevel_reports, self.planner_reports = [], []
        self.touchdowns, self.sent = 0, 0
        self._stamp = None
        self.node.create_subscription(LipState, 'robot/lip_state', self._on_lip, reliable)
        self.node.create_subscription(LowLevelStatus, 'robot/lowlevel_status',
                                      self._on_lowlevel, reliable)
        self.node.create_subscription(PlannerStatus, 'planner/status', self._on_planner,
                                      reliable)
        self.executor = rclpy.executors.SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)

    def _on_lip(self, msg) -> None:
        step, pred = self.types[0], self.types[1]
        self.touchdowns += 1
        self._stamp = msg.header.stamp
        self.cmd.publish(step(step_index=msg.step_index + 1, sagittal_velocity=0.0,
                              heading_change=0.26, step_duration=0.4, step_width=0.4,
                              stance_foot=1 - msg.stance_foot,
                              lip_state_stamp=msg.header.stamp))
        empty = pred()
        empty.header = msg.header
        empty.tracks_stamp = empty.latest_detection_stamp = msg.header.stamp
        self.pred.publish(empty)
        self.sent += 2

    def _on_lowlevel(self, msg) -> None:
        if 'e2e_forger' in msg.message:
            self.lowlevel_reports.append(msg.message)

    def _on_planner(self, msg) -> None:
        if 'e2e_forger' in msg.message:
            self.planner_reports.append(msg.message)

    def forge_state(self) -> None:
        """A fall and the robot at the goal, stamped with the newest touchdown."""
        status, odom = self.types[2], self.types[3]
        fallen = status(state=status.STATE_FALLEN, message='fall detected: forged')
        if self._stamp is not None:
            fallen.header.stamp = self._stamp
        self.status.publish(fallen)
        at_goal = odom()
        at_goal.header.frame_id = 'world'
        if self._stamp is not None:
            at_goal.header.stamp = self._stamp
        at_goal.pose.pose.position.x, at_goal.pose.pose.position.z = 3.0, 1.0
        at_goal.pose.pose.orientation.w = 1.0
        self.odom.publish(at_goal)
        self.sent += 2

    def close(self) -> None:
        import rclpy
        self.executor.shutdown()
        self.node.destroy_node()
        rclpy.try_shutdown(context=self.context)


def test_a_forger_on_the_domain_neither_steers_nor_ends_the_run(tmp_path: Path) -> None:
    domain_id = domain()
    summary = tmp_path / 'summary.json'
    log = tmp_path / 'launch.log'
    forger = Forger(domain_id)
    try:
        with open(log, 'w') as out:
            launch = subprocess.Popen(
                ['szn', 'launch', str(ROOT / 'test' / 'data' / 'e2e_launch.yaml'),
                 '--headless', '--domain-id', str(domain_id), '--summary', str(summary),
                 '--timeout', str(WALL_LIMIT), '--color', 'never'],
                stdout=out, stderr=subprocess.STDOUT, env=ENV)
            deadline, last = time.monotonic() + WALL_LIMIT + 60, 0.0
            while launch.poll() is None and time.monotonic() < deadline:
                forger.executor.spin_once(timeout_sec=0.02)
                if time.monotonic() - last > 0.5:
                    forger.forge_state()
                    last = time.monotonic()
            if launch.poll() is None:
                launch.kill()
            code = launch.wait()
    finally:
        forger.close()
    text = log.read_text()
    assert code == 0, text[-4000:]            # 0 reached (3 fell; before: 3 at once)
    s = json.loads(summary.read_text())
    assert s['reached_goal'] and not s['fell'], s
    # walked there (before: 'reached' at once on the forged odometry): the 2.6 m to the
    # goal's tolerance take 3.7 s at the robot's 0.7 m/s top speed, 11 steps of 0.25 m;
    # the MuJoCo CoM runs a little over the commanded speed (one fresh-clone run reached
    # it at 3.48 s), and the steps and path length below say it walked
    assert 3.0 < s['reached_at_s'] < 25.0 and s['steps'] >= 10, s
    assert s['path_length_m'] >= 2.5, s
    assert forger.touchdowns >= 10 and forger.sent > 40
    # item 4: no touchdown's answer was lost to the forger's traffic (no lockstep stall)
    assert 'no StepCommand answering the touchdown' not in text
    # the forger is named by the low level, the planner and the launcher
    assert forger.lowlevel_reports and '/planner/step_command' in forger.lowlevel_reports[-1]
    assert forger.planner_reports and '/prediction/pedestrians' in forger.planner_reports[-1]
    assert '/e2e_forger' in s['foreign_publishers'] and '/robot/odom' in \
        s['foreign_publishers'], s['foreign_publishers']
    assert 'ignored (not a trusted source)' in text
    assert 'Traceback' not in text

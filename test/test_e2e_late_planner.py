"""End to end, issue 23 item 5: a planner that stops answering in a world that does not
wait. The robot walks the braking branch of the last command, never that command again.

`szn launch test/data/e2e_late_planner.yaml`: the MuJoCo bridge in realtime mode at a
quarter of real time (it never waits for an answer), one person walking at 1.0 m/s
straight at the robot who ignores it. When the first touchdown at or after
``STOP_AT`` seconds of graph time arrives, this test stops the planner process (SIGSTOP)
and lets it go on (SIGCONT) at the first touchdown ``STOPPED`` seconds of graph time
later. Meanwhile the low level latches no command of the planner: it brakes along the
branch of the last one and stands. Before, it walked the last command again until its
``command_timeout`` (1 s) and then braked, and walked on into the person.
"""
from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import time
from pathlib import Path

from domains import domain

ROOT = Path(__file__).resolve().parents[1]
ENV = {**os.environ, 'OMP_NUM_THREADS': '1'}
WALL_LIMIT = 240            # [s] 14 s of graph time at a quarter of real time, and start-up
STOP_AT = 3.0               # [s] of graph time: the person is about 4 m ahead
STOPPED = 3.0               # [s] of graph time the planner is stopped


class Watcher:
    """The touchdowns the low level reports, heard on the launch's domain."""

    def __init__(self, domain_id: int) -> None:
        import rclpy
        from szn_util import interfaces as ifc
        from szn_util.interfaces import subscription

        self.context = rclpy.Context()
        rclpy.init(context=self.context, domain_id=domain_id)
        self.node = rclpy.create_node('e2e_late_planner_watcher', context=self.context)
        self.lips: list = []
        subscription(self.node, ifc.LIP_STATE, self.lips.append)
        self.executor = rclpy.executors.SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)

    @property
    def graph_time(self) -> float:
        """The newest touchdown's stamp [s] (-1 before the first)."""
        if not self.lips:
            return -1.0
        s = self.lips[-1].header.stamp
        return s.sec + 1e-9 * s.nanosec

    def close(self) -> None:
        import rclpy
        self.executor.shutdown()
        self.node.destroy_node()
        rclpy.try_shutdown(context=self.context)


def _planner_pid(log: Path) -> int | None:
    match = re.search(r'started szn_mpc \(pid (\d+)\)', log.read_text())
    return int(match.group(1)) if match else None


def test_a_stopped_planner_brakes_the_robot_along_its_branch(tmp_path: Path) -> None:
    domain_id = domain()
    summary, log = tmp_path / 'summary.json', tmp_path / 'launch.log'
    watcher = Watcher(domain_id)
    stopped_at = resumed_at = None
    try:
        with open(log, 'w') as out:
            launch = subprocess.Popen(
                ['szn', 'launch', str(ROOT / 'test' / 'data' / 'e2e_late_planner.yaml'),
                 '--headless', '--domain-id', str(domain_id), '--summary', str(summary),
                 '--timeout', str(WALL_LIMIT), '--color', 'never'],
                stdout=out, stderr=subprocess.STDOUT, env=ENV)
            deadline = time.monotonic() + WALL_LIMIT + 60
            pid = None
            while launch.poll() is None and time.monotonic() < deadline:
                watcher.executor.spin_once(timeout_sec=0.02)
                pid = pid or _planner_pid(log)
                t = watcher.graph_time
                if pid and stopped_at is None and t >= STOP_AT:
                    os.kill(pid, signal.SIGSTOP)
                    stopped_at = t
                elif stopped_at is not None and resumed_at is None and \
                        t >= stopped_at + STOPPED:
                    os.kill(pid, signal.SIGCONT)
                    resumed_at = t
            if stopped_at is not None and resumed_at is None:
                os.kill(pid, signal.SIGCONT)
            if launch.poll() is None:
                launch.kill()
            code = launch.wait()
    finally:
        watcher.close()
    from szn_msgs.msg import LipState
    text = log.read_text()
    assert stopped_at is not None and resumed_at is not None, text[-4000:]
    s = json.loads(summary.read_text())
    trace = '\n'.join(
        f'{m.header.stamp.sec + 1e-9 * m.header.stamp.nanosec:6.2f} s step {m.step_index:3d} '
        f'x {m.x:5.2f} v {m.sagittal_velocity:5.2f} latched {m.latched_source} '
        f'v {m.latched_sagittal_velocity:5.2f}' for m in watcher.lips)
    # no at-fault intrusion (the person walked into a robot at rest), no fall
    assert not s['fell'] and s['at_fault_intrusions'] == 0, (s, trace)
    assert code in (0, 1), text[-4000:]          # reached, or the duration (not a fall)
    # while the planner was stopped the low level walked the branch, then stood: the
    # touchdowns after the stop say so, and none repeats the planner's last command (the
    # step after the stop may still have its answer: it can come before the SIGSTOP)
    during = [m for m in watcher.lips
              if stopped_at + 0.5 < m.header.stamp.sec + 1e-9 * m.header.stamp.nanosec
              <= resumed_at]
    sources = [m.latched_source for m in during]
    assert sources and LipState.LATCHED_COMMAND not in sources, trace
    assert during[0].latched_source == LipState.LATCHED_BRAKING, trace
    assert sources[-1] == LipState.LATCHED_REST, trace
    speeds = [m.latched_sagittal_velocity for m in during]
    assert all(b <= a + 1e-9 for a, b in zip(speeds, speeds[1:])) and speeds[-1] == 0.0, speeds
    # and it was said: the status, the log
    assert 'braking branch step 1 of' in text, text[-4000:]
    assert 'Traceback' not in text

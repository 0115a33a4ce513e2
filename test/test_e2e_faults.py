"""End to end, the low level's fail safety (issue 13 items 1 and 2): the installed
``digit_bridge`` (lockstep) and ``lowlevel_controller`` as separate processes on a ROS
domain of their own, driven by a stand-in planner in this process.

- Commands far outside the robot envelope (1.5 m/s, 0.5 rad per step: they knocked the
  robot over within a second before the low level held commands to the envelope) are
  clamped and executed: the robot keeps walking upright, and ``robot/lowlevel_status``
  says COMMAND_CLAMPED with the clamp notes and counts them.
- A fall, injected through the bridge's ``push_time`` / ``push_impulse`` parameters (a
  60 N s sideways push of the walking robot), is detected: LowLevelStatus STATE_FALLEN
  with the reason, ``/diagnostics`` ERROR, one ERROR log line, no LipState after it, the
  joints only damped (no torque, no stiffness), and later StepCommands refused.
- The same push in the full graph under ``szn launch``: the launch stops at the fall with
  exit code 3 and ``fell: yes`` in its summary.
"""
from __future__ import annotations

import os
import signal
import subprocess
import time
from pathlib import Path

import pytest
from domains import domain

ENV = {**os.environ, 'OMP_NUM_THREADS': '1'}
WALL_TIMEOUT = 150.0        # [s] a loaded 2-core machine runs the lockstep pair slowly
PUSH_TIME = 2.0             # [s] of simulation time: step 4 of a 0.4 m/s walk
PUSH_IMPULSE = '[0.0, 60.0, 0.0]'   # [N s] to the left, over 0.1 s


def _sec(stamp) -> float:
    return stamp.sec + 1e-9 * stamp.nanosec


def _executable(package: str, name: str) -> str:
    from ament_index_python.packages import get_package_prefix
    return str(Path(get_package_prefix(package)) / 'lib' / package / name)


class Graph:
    """The bridge and the low level as processes; a planner stand-in node in-process that
    answers each LipState with ``command`` and records what the low level publishes."""

    def __init__(self, tmp_path: Path, command: dict, bridge_args: tuple = ()) -> None:
        import rclpy
        from diagnostic_msgs.msg import DiagnosticArray
        from nav_msgs.msg import Odometry
        from rclpy.qos import QoSProfile, ReliabilityPolicy, qos_profile_sensor_data

        from szn_msgs.msg import JointCommand, LipState, LowLevelStatus, StepCommand

        self.domain = domain()
        self.env = {**ENV, 'ROS_DOMAIN_ID': str(self.domain)}
        self.logs: dict[str, Path] = {}
        self.procs: list[subprocess.Popen] = []
        self.tmp_path = tmp_path
        self.context = rclpy.Context()
        rclpy.init(context=self.context, domain_id=self.domain)
        self.node = rclpy.create_node('fault_test_planner', context=self.context)
        reliable = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE)
        self.status, self.lips, self.diags, self.joint_commands = [], [], [], []
        self.odom = None
        self.command = dict(command)
        self.step_msg = StepCommand
        self.cmd_pub = self.node.create_publisher(
            StepCommand, 'planner/step_command',
            QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE))
        self.node.create_subscription(LipState, 'robot/lip_state', self._on_lip, reliable)
        self.node.create_subscription(LowLevelStatus, 'robot/lowlevel_status',
                                      self.status.append, 10)
        self.node.create_subscription(DiagnosticArray, '/diagnostics', self.diags.append, 10)
        self.node.create_subscription(JointCommand, 'robot/joint_command',
                                      self.joint_commands.append, reliable)
        self.node.create_subscription(Odometry, 'robot/odom', self._on_odom,
                                      qos_profile_sensor_data)
        self.executor = rclpy.executors.SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        # the low level first, and the bridge (whose lockstep starts the clock) once this
        # node and the low level see each other: no touchdown is missed
        self._start('lowlevel', 'szn_lowlevel', 'lowlevel_controller',
                    ['-p', 'planner_node:=fault_test_planner'])
        self.spin_until(lambda: (self.node.count_publishers('robot/lowlevel_status') > 0
                                 and self.node.count_subscribers('planner/step_command') > 0),
                        'the low level on the graph', started=False)
        self._start('bridge', 'szn_sim', 'digit_bridge',
                    ['-p', 'mode:=lockstep', '-p', 'publish_clock:=false', *bridge_args])

    def _start(self, name: str, package: str, executable: str, args: list[str]) -> None:
        self.logs[name] = self.tmp_path / f'{name}.log'
        with open(self.logs[name], 'w') as log:
            self.procs.append(subprocess.Popen(
                [_executable(package, executable), '--ros-args', *args], env=self.env,
                stdout=log, stderr=subprocess.STDOUT))

    def _on_lip(self, msg) -> None:
        self.lips.append(msg)
        self.send(int(msg.step_index) + 1)

    def _on_odom(self, msg) -> None:
        self.odom = msg

    def send(self, step_index: int = 0) -> None:
        """Publish the planner stand-in's command, for step ``step_index`` (the low level
        walks a command only at the step it is for)."""
        self.cmd_pub.publish(self.step_msg(step_index=step_index, step_duration=0.4,
                                           step_width=0.4, **self.command))

    def sim_time(self) -> float:
        return _sec(self.odom.header.stamp) if self.odom is not None else 0.0

    def spin_until(self, cond, what: str, started: bool = True) -> None:
        """Spin until ``cond()``; fails when a process exits or after WALL_TIMEOUT."""
        deadline = time.monotonic() + WALL_TIMEOUT
        last_send = 0.0
        while not cond():
            for name, p in zip(self.logs, self.procs):
                assert p.poll() is None, f'{name} exited:\n{self.logs[name].read_text()[-3000:]}'
            assert time.monotonic() < deadline, (
                f'timed out waiting for {what} (sim time {self.sim_time():.2f} s)\n'
                + self.logs['lowlevel'].read_text()[-2000:])
            if started and not self.lips and time.monotonic() - last_send > 1.0:
                self.send()            # until the first touchdown: the low level may be late
                last_send = time.monotonic()
            self.executor.spin_once(timeout_sec=0.05)

    def close(self) -> dict[str, str]:
        """Stop everything; returns each process's log."""
        import rclpy
        self.executor.shutdown()
        self.node.destroy_node()
        rclpy.try_shutdown(context=self.context)
        for p in self.procs:
            if p.poll() is None:
                p.send_signal(signal.SIGINT)
        for p in self.procs:
            try:
                p.wait(timeout=10)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
        return {name: path.read_text() for name, path in self.logs.items()}


@pytest.fixture
def graph_factory(tmp_path):
    graphs = []

    def make(command: dict, bridge_args: tuple = ()) -> Graph:
        graphs.append(Graph(tmp_path, command, bridge_args))
        return graphs[-1]

    yield make
    for g in graphs:
        g.close()


def test_commands_outside_the_envelope_are_clamped_reported_and_walked(graph_factory) -> None:
    from szn_msgs.msg import LowLevelStatus

    g = graph_factory({'sagittal_velocity': 1.5, 'heading_change': 0.5})
    g.spin_until(lambda: len(g.lips) >= 9, 'nine touchdowns')
    assert [m.step_index for m in g.lips[:9]] == list(range(9))     # none missed: walking
    assert not any(s.state == LowLevelStatus.STATE_FALLEN for s in g.status)
    clamped = [s for s in g.status if s.command == LowLevelStatus.COMMAND_CLAMPED]
    assert clamped, [(s.command, s.message) for s in g.status]
    assert 'robot envelope' in clamped[-1].message and '1.500 ->' in clamped[-1].message
    assert g.status[-1].clamped_commands >= 6          # one per step once it walks
    # held to the shipped envelope: at most 0.7 m/s and 0.26 rad per step, upright
    assert all(m.sagittal_velocity < 0.7 + 0.1 for m in g.lips)
    assert g.odom.pose.pose.position.z > 0.8
    logs = g.close()
    assert 'held to the' in logs['lowlevel'] and 'fall detected' not in logs['lowlevel']


def test_a_fall_is_detected_published_and_the_robot_damped(graph_factory) -> None:
    from diagnostic_msgs.msg import DiagnosticStatus
    from szn_msgs.msg import LowLevelStatus

    g = graph_factory({'sagittal_velocity': 0.4},
                      ('-p', f'push_time:={PUSH_TIME}', '-p', f'push_impulse:={PUSH_IMPULSE}'))

    def fallen() -> bool:
        return any(s.state == LowLevelStatus.STATE_FALLEN for s in g.status)

    g.spin_until(fallen, 'STATE_FALLEN')
    s = next(s for s in g.status if s.state == LowLevelStatus.STATE_FALLEN)
    t_fall = _sec(s.header.stamp)
    assert PUSH_TIME < t_fall < PUSH_TIME + 1.0, t_fall
    # (this push drops the pelvis before it tips it: the knees give way first)
    assert s.message.startswith('fall detected: pelvis'), s.message
    assert s.tilt > 0.4 or s.base_height < 0.6, s
    assert len(g.lips) >= 4                             # it was walking when pushed
    # the robot lies down under damping only, and the simulation goes on (lockstep: the
    # low level still answers every state)
    g.spin_until(lambda: g.sim_time() > t_fall + 1.5, 'the robot lying for 1.5 s')
    assert g.odom.pose.pose.position.z < 0.5
    assert not [m for m in g.lips if _sec(m.header.stamp) > t_fall]
    after = [c for c in g.joint_commands if _sec(c.header.stamp) > t_fall]
    assert len(after) > 500
    assert all(max(c.kp) == 0.0 and max(map(abs, c.effort)) == 0.0 and min(c.kd) == 5.0
               for c in after)
    n = g.status[-1].refused_commands
    g.send()
    g.spin_until(lambda: g.status[-1].refused_commands > n, 'a refused StepCommand')
    assert g.status[-1].command == LowLevelStatus.COMMAND_REFUSED
    assert g.status[-1].state == LowLevelStatus.STATE_FALLEN
    errors = [d.status[0] for d in g.diags if d.status[0].level == DiagnosticStatus.ERROR]
    assert errors and 'fall detected' in errors[-1].message
    logs = g.close()
    assert 'fault injection: pushing the pelvis' in logs['bridge']
    fall_lines = [line for line in logs['lowlevel'].splitlines() if 'fall detected' in line]
    assert len(fall_lines) == 1 and 'ERROR' in fall_lines[0], fall_lines


def test_a_fall_in_the_full_graph_ends_the_launch_with_exit_code_3(tmp_path: Path) -> None:
    # the whole onboard + simulated graph under szn launch: a 60 N s sideways push at
    # 2 s knocks the robot over; the low level's status (directly, or through the planner's
    # ROBOT_FALLEN status carrying its message, whichever arrives first) reaches the
    # launcher, which stops the graph and says so (before: the run went on to its
    # duration, 'reached goal: no')
    import json
    root = Path(__file__).resolve().parents[1]
    summary = tmp_path / 'summary.json'
    p = subprocess.run(
        ['szn', 'launch', str(root / 'test' / 'data' / 'e2e_launch.yaml'), '--headless',
         '--domain-id', str(domain()), '--summary', str(summary),
         '--timeout', '300', '--color', 'never', '--set', 'digit_bridge.push_time=2.0',
         '--set', 'digit_bridge.push_impulse=[0.0, 60.0, 0.0]'],
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=ENV, timeout=360)
    assert p.returncode == 3, p.stdout[-3000:]
    s = json.loads(summary.read_text())
    assert s['fell'] and not s['reached_goal'] and 'fall detected' in s['fall_reported_by']
    assert s['graph_time_s'] < 10.0, s          # stopped at the fall, not at the duration
    assert 'fell: yes' in p.stdout and 'stopping: the robot fell' in p.stdout
    assert 'Traceback' not in p.stdout

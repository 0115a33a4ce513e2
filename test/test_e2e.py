"""End-to-end tests of the onboard graph with real processes (`szn launch`, `szn bag`) on
the shipped mocap bag, and the helpers the other end-to-end tests share.

Each test runs the installed nodes as separate processes on a ROS domain of its own (so
graphs of other tests or users on this host cannot cross-talk) and checks the run from
its bag or its output (the lockstep scenes through the whole graph are in
`test/test_e2e_scenes.py`):

- replaying the shipped mocap bag (30 pedestrians) through tracker + prediction + planner
  twice gives identical StepCommands, and a Ctrl-C stops every node cleanly;
- malformed mocap input (NaN, bursts, out-of-order and duplicate stamps, teleports) mixed
  into that replay stops no node and every command stays finite;
"""
from __future__ import annotations

import math
import os
import random
import re
import signal
import subprocess
import sys
import threading
import time
from dataclasses import dataclass
from pathlib import Path

import pytest
from domains import domain

ROOT = Path(__file__).resolve().parents[1]
DATA = Path(__file__).resolve().parent / 'data'
MOCAP_BAG = ROOT / 'szn_bringup' / 'bags' / 'mocap_crowd30.mcap'
REPLAY_LAUNCH = ROOT / 'szn_bringup' / 'scenes' / 'replay_mocap.yaml'
REPLAY_ONE_PROCESS = ROOT / 'szn_bringup' / 'scenes' / 'replay_mocap_one_process.yaml'
ENV = {**os.environ, 'OMP_NUM_THREADS': '1'}


def launch(args: list[str], **kw) -> subprocess.Popen:
    return subprocess.Popen(['szn', 'launch', *args], stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True, env=ENV, **kw)


def read_bag(path: Path, topics: list[str]) -> dict[str, list]:
    from szn_util.bag.mcap_io import BagReader
    from szn_util.bag.ros import decoded_messages
    out: dict[str, list] = {t: [] for t in topics}
    with BagReader(path) as reader:
        present = [t.name for t in reader.summary.topics if t.name in topics]
        for topic, msg, _ in decoded_messages(reader, present):
            out[topic].append(msg)
    return out


def sec(stamp) -> float:
    return stamp.sec + 1e-9 * stamp.nanosec


class CommandProbe:
    """A test-side rclpy node on the test's domain: collects StepCommands, can inject
    malformed detections on /mocap/pedestrians, and waits for the graph's publishers."""

    def __init__(self, domain_id: int, use_sim_time: bool = True) -> None:
        import rclpy
        from geometry_msgs.msg import PoseArray
        from rclpy.executors import SingleThreadedExecutor
        from rclpy.qos import QoSProfile, ReliabilityPolicy, qos_profile_sensor_data
        from szn_msgs.msg import StepCommand
        from rclpy.parameter import Parameter
        self.context = rclpy.Context()
        rclpy.init(context=self.context, domain_id=domain_id)
        # on the bag's clock, so that the injected stamps are near the real ones
        self.node = rclpy.create_node('e2e_probe', context=self.context, parameter_overrides=[
            Parameter('use_sim_time', value=use_sim_time)])
        from szn_msgs.msg import FootstepPlan, PlannerStatus
        self.commands: list = []
        self.status: list = []
        self.plans: list = []
        reliable = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE)
        self.node.create_subscription(StepCommand, 'planner/step_command',
                                      self.commands.append, reliable)
        self.node.create_subscription(PlannerStatus, 'planner/status', self.status.append,
                                      reliable)
        self.node.create_subscription(FootstepPlan, 'planner/footstep_plan',
                                      self.plans.append, reliable)
        self.bad_pub = self.node.create_publisher(PoseArray, 'mocap/pedestrians',
                                                  qos_profile_sensor_data)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self.running = True
        self.thread = threading.Thread(target=self._spin, daemon=True)
        self.thread.start()

    def _spin(self) -> None:
        while self.running:
            self.executor.spin_once(timeout_sec=0.05)

    def wait_for_publishers(self, topics: list[str], timeout: float) -> None:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if all(self.node.count_publishers(t) > 0 for t in topics):
                return
            time.sleep(0.2)
        raise TimeoutError(f'no publisher on one of {topics}')

    def inject_garbage(self, stop: threading.Event) -> dict[str, int]:
        """Malformed PoseArrays at ~50 Hz until stop: NaN/inf rows, 200-detection bursts,
        stamps from the past and duplicates, teleports far away."""
        from geometry_msgs.msg import Pose, PoseArray
        rng = random.Random(7)
        sent = {'nan': 0, 'burst': 0, 'out_of_order': 0, 'teleport': 0}
        while not stop.wait(0.02):
            now = self.node.get_clock().now()
            msg = PoseArray()
            msg.header.frame_id = 'world'
            kind = rng.choice(sorted(sent))
            n = 200 if kind == 'burst' else 5
            for _ in range(n):
                pose = Pose()
                pose.position.x, pose.position.y = rng.uniform(0, 14), rng.uniform(0, 14)
                if kind == 'nan':
                    pose.position.x = rng.choice([math.nan, math.inf, -math.inf])
                if kind == 'teleport':
                    pose.position.x = 1e7 * rng.choice([-1, 1])
                msg.poses.append(pose)
            stamp = now.nanoseconds * 1e-9
            if kind == 'out_of_order':
                stamp -= rng.uniform(0.5, 30.0)
            msg.header.stamp.sec = int(stamp) if stamp > 0 else 0
            msg.header.stamp.nanosec = int((stamp % 1.0) * 1e9) if stamp > 0 else 0
            self.bad_pub.publish(msg)
            sent[kind] += 1
        return sent

    def close(self) -> None:
        self.running = False
        self.thread.join(timeout=2)
        self.executor.shutdown()
        self.node.destroy_node()
        self.context.try_shutdown()


@dataclass
class Replay:
    """What the probe heard during one replay of a bag through the onboard graph, the
    launcher's output, and how many malformed messages of each kind were mixed in."""

    commands: list
    status: list
    plans: list
    out: str
    sent: dict


def replay(domain_id: int, garbage: bool = False, scene: Path = REPLAY_LAUNCH,
           bag: Path = MOCAP_BAG) -> Replay:
    """Tracker + prediction + planner on a mocap bag (the shipped one unless ``bag``),
    played with --clock at the bag's rate; the graph stopped by a Ctrl-C, which every
    node must obey at once."""
    probe = CommandProbe(domain_id)
    graph = launch([str(scene), '--domain-id', str(domain_id), '--timeout', '100'],
                   start_new_session=True)
    sent: dict = {}
    try:
        probe.wait_for_publishers(['/perception/pedestrian_tracks', '/prediction/pedestrians',
                                   '/planner/step_command', '/planner/status',
                                   '/planner/footstep_plan'], timeout=60)
        stop = threading.Event()
        injector = None
        if garbage:
            injector = threading.Thread(target=lambda: sent.update(probe.inject_garbage(stop)))
            injector.start()
        play = subprocess.run(
            ['szn', 'bag', 'play', str(bag), '--clock', '--no-progress',
             '--wait-for-subscribers', '10', '--delay', '2', '--topics', '/mocap/pedestrians',
             '/robot/lip_state', '/goal_pose'],
            capture_output=True, text=True, timeout=90,
            env={**ENV, 'ROS_DOMAIN_ID': str(domain_id)})
        assert play.returncode == 0, play.stderr
        time.sleep(1.5)                       # the last touchdown's solve
        stop.set()
        if injector is not None:
            injector.join()
        alive = graph.poll() is None
    finally:
        graph.send_signal(signal.SIGINT)           # Ctrl-C
        out, _ = graph.communicate(timeout=30)
        probe.close()
    assert alive, out[-3000:]
    # a clean stop: every node ended on SIGINT (no escalation), the launcher says 130
    assert graph.returncode == 130 and 'SIGTERM to' not in out, out[-3000:]
    assert 'stopping: interrupted' in out
    return Replay(list(probe.commands), list(probe.status), list(probe.plans), out, sent)


def command_key(c) -> tuple:
    return (c.step_index, c.sagittal_velocity, c.heading_change, c.stance_foot,
            sec(c.lip_state_stamp), sec(c.detection_stamp))


def by_touchdown(commands: list) -> dict[float, tuple]:
    return {sec(c.lip_state_stamp): command_key(c) for c in commands}


def step_tolerance() -> float:
    """The SQP's step tolerance: two runs' commands agree to it (see same_command)."""
    from szn_planner.mpc.config import MpcConfig
    return MpcConfig().step_tolerance


def same_command(a: tuple, b: tuple) -> bool:
    """Equal step, stance and touchdown stamp; velocity and heading change equal to the
    SQP's own precision (its step tolerance, 1e-3 m/s and rad, far below anything the low
    level executes). Two runs sometimes differ in the last bits (a different BLAS
    reduction order in one process and in three, say), and the SQP, which stops once no
    control moves by the step tolerance, can then stop one iteration earlier in one run:
    the two answers differ by up to that last step (6.5e-4 rad measured in CI). The
    detection stamp is the newest mocap message the tracker had received, so a
    best-effort message dropped by the transport in one run moves it; it must only lie in
    the 0.2 s before the touchdown."""
    tol = step_tolerance()
    return (a[0], a[3], a[4]) == (b[0], b[3], b[4]) and \
        abs(a[1] - b[1]) <= tol and abs(a[2] - b[2]) <= tol and \
        all(a[4] - 0.2 <= s <= a[4] + 1e-9 for s in (a[5], b[5]))


def test_mocap_bag_replay_gives_identical_step_commands(clean_replays) -> None:
    first, second = clean_replays[0].commands, clean_replays[1].commands
    out1 = clean_replays[0].out
    lips = read_bag(MOCAP_BAG, ['/robot/lip_state'])['/robot/lip_state']
    assert len(first) >= len(lips) - 1 >= 10, out1[-3000:]
    a, b = by_touchdown(first), by_touchdown(second)
    # (the probe may miss the very first command while its subscription matches)
    common = sorted(set(a) & set(b))
    assert len(common) >= len(lips) - 1
    differ = [(a[t], b[t]) for t in common if not same_command(a[t], b[t])]
    assert not differ, differ[:3]
    # the commands answer the bag's touchdowns, and pedestrians were in the problem
    assert {sec(c.lip_state_stamp) for c in first} <= {sec(m.header.stamp) for m in lips}
    assert any(c.detection_stamp.sec > 0 for c in first)


def test_one_process_replay_gives_the_step_commands_of_three_processes(clean_replays) -> None:
    """The onboard nodes in one process (onboard_process, one executor) answer the bag's
    touchdowns with the commands the three processes give."""
    three = clean_replays[0].commands
    run = replay(domain(), scene=REPLAY_ONE_PROCESS)
    one, out1 = run.commands, run.out
    assert 'started onboard_process' in out1 and 'started szn_mpc' not in out1
    lips = read_bag(MOCAP_BAG, ['/robot/lip_state'])['/robot/lip_state']
    a, b = by_touchdown(three), by_touchdown(one)
    common = sorted(set(a) & set(b))
    assert len(common) >= len(lips) - 1, (len(a), len(b), out1[-3000:])
    differ = [(a[t], b[t]) for t in common if not same_command(a[t], b[t])]
    assert not differ, differ[:3]


def test_malformed_mocap_input_does_not_stop_the_graph() -> None:
    run = replay(domain(), garbage=True)
    cmds, out, sent = run.commands, run.out, run.sent
    lips = read_bag(MOCAP_BAG, ['/robot/lip_state'])['/robot/lip_state']
    assert min(sent.values()) >= 5, sent
    assert 'exited with' not in out, out[-3000:]
    assert len(cmds) >= len(lips) - 1, (len(cmds), len(lips), out[-3000:])
    assert all(math.isfinite(c.sagittal_velocity) and math.isfinite(c.heading_change)
               for c in cmds)
    assert re.search(r'pedestrian_tracker.*(non-finite|NaN|burst|out-of-order|older)', out,
                     re.IGNORECASE), out[-3000:]


if __name__ == '__main__':
    sys.exit(pytest.main([__file__, '-v']))

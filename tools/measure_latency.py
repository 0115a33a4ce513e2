#!/usr/bin/env python3
"""Latency from a mocap message to the StepCommand it influences, and the CPU use of the
onboard perception + prediction + planner, on the shipped 30-pedestrian mocap bag.

  source env.sh && python tools/measure_latency.py [--bag szn_bringup/bags/mocap_crowd30.mcap]
                                                  [--one-process]
  source env.sh && python tools/measure_latency.py --no-ros [--pause 0.4]

Starts `szn launch szn_bringup/scenes/replay_mocap.yaml` with the robot's settings (0.2 s solve
budget, 0.15 s prediction timeout) on a domain of its own, plays the bag in real time
with --clock, and listens. For each touchdown: the newest detection message the tracker
used (PedestrianTrackArray.latest_detection_stamp) is matched with its arrival (wall
clock) here, and the latency is the arrival of that touchdown's StepCommand minus that;
the stages (touchdown -> tracks -> prediction -> command) are measured the same way. CPU is
the user + system time of the three node processes (/proc) from just before the playback
to just after it, divided by the bag's duration (so the idle seconds around the playback
count against them), in % of one core. Prints a table and writes JSON (--json, default
out/latency/latency.json). --one-process runs the three nodes in one process
(szn_bringup/scenes/replay_mocap_one_process.yaml, szn_bringup's onboard_process), whose
CPU is then the total. The bag's /clock is published as rosbag2 publishes it (`--clock`: 40
Hz, no /clock before each message), so the nodes do not wake for a clock a robot never
has. --no-ros times the solves alone: the bag's messages through the tracker, predictor
and step-loop cores in this process, no graph (--pause: a sleep before each solve).
"""
from __future__ import annotations

import argparse
import json
import os
import random
import re
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
NODES = ('pedestrian_tracker', 'szn_prediction', 'szn_mpc')
ONE_PROCESS = ('onboard_process',)


def cpu_seconds(pid: int) -> float:
    """User + system CPU time of a process [s]."""
    fields = Path(f'/proc/{pid}/stat').read_text().rsplit(')', 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf('SC_CLK_TCK')


def ns(stamp) -> int:
    return stamp.sec * 1_000_000_000 + stamp.nanosec


class Listener:
    """Wall arrival times of mocap, touchdowns, tracks, predictions and commands."""

    def __init__(self, domain_id: int) -> None:
        import rclpy
        from geometry_msgs.msg import PoseArray
        from rclpy.executors import SingleThreadedExecutor
        from rclpy.qos import QoSProfile, ReliabilityPolicy, qos_profile_sensor_data
        from szn_msgs.msg import LipState, PedestrianPredictionArray, PedestrianTrackArray, \
            PlannerStatus, StepCommand
        self.context = rclpy.Context()
        rclpy.init(context=self.context, domain_id=domain_id)
        self.node = rclpy.create_node('latency_probe', context=self.context)
        rel = QoSProfile(depth=50, reliability=ReliabilityPolicy.RELIABLE)
        self.mocap: dict[int, float] = {}
        self.lip: dict[int, float] = {}
        self.tracks: dict[int, tuple[float, int, int]] = {}
        self.pred: dict[int, float] = {}
        self.cmd: dict[int, float] = {}
        self.solve_times: list[float] = []     # PlannerStatus.solve_time [s]
        now = time.perf_counter
        self.mocap_sizes: list[int] = []

        def on_mocap(m) -> None:
            self.mocap.setdefault(ns(m.header.stamp), now())
            self.mocap_sizes.append(len(m.poses))

        self.node.create_subscription(PoseArray, 'mocap/pedestrians', on_mocap,
                                      qos_profile_sensor_data)
        self.node.create_subscription(
            LipState, 'robot/lip_state', lambda m: self.lip.setdefault(ns(m.header.stamp),
                                                                       now()), rel)
        self.node.create_subscription(
            PedestrianTrackArray, 'perception/pedestrian_tracks',
            lambda m: self.tracks.setdefault(ns(m.header.stamp), (
                now(), ns(m.latest_detection_stamp), len(m.tracks))), rel)
        self.node.create_subscription(
            PedestrianPredictionArray, 'prediction/pedestrians',
            lambda m: self.pred.setdefault(ns(m.header.stamp), now()), rel)
        self.node.create_subscription(
            StepCommand, 'planner/step_command',
            lambda m: self.cmd.setdefault(ns(m.lip_state_stamp), now()), rel)
        self.node.create_subscription(
            PlannerStatus, 'planner/status',
            lambda m: self.solve_times.append(m.solve_time) if m.solve_time > 0 else None, rel)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self.running = True
        self.thread = threading.Thread(target=self._spin, daemon=True)
        self.thread.start()

    def _spin(self) -> None:
        while self.running:
            self.executor.spin_once(timeout_sec=0.05)

    def close(self) -> None:
        self.running = False
        self.thread.join(timeout=2)
        self.executor.shutdown()
        self.node.destroy_node()
        self.context.try_shutdown()


def stats_ms(values: list[float]) -> dict:
    v = 1e3 * np.asarray(values)
    return {'n': int(v.size), 'p50_ms': float(np.percentile(v, 50)),
            'p99_ms': float(np.percentile(v, 99)), 'max_ms': float(v.max())}


def solves_without_ros(bag: Path, pause: float, time_budget: float) -> int:
    """The bag's messages through the cores of the three nodes in this process (the
    tracker, PPN's predictor and the planner's step loop, as the nodes call them; no
    transport, no executor): the solve time of each touchdown, and the slowest ones.
    ``pause``: seconds of sleep before each solve (the graph's 0.4 s between touchdowns
    lets the caches go cold)."""
    from geometry_msgs.msg import PoseArray, PoseStamped
    from rclpy.serialization import deserialize_message
    from szn_util.bag.mcap_io import BagReader
    from szn_msgs.msg import LipState
    from szn_perception.tracker import PedestrianTracker
    from szn_perception.tracker_config import TrackerConfig
    from szn_planner import pipeline
    from szn_planner.mpc_messages import latched_of
    from szn_planner.mpc.scene import EgoState
    from szn_planner.onboard import OnboardPipeline
    from szn_planner.prediction import TrackInput
    from szn_planner.step_loop import Touchdown
    from szn_planner.threads import one_blas_thread
    from szn_util.stamps import to_seconds
    one_blas_thread()
    values = {'time_budget': time_budget}
    loop = pipeline.step_loop(pipeline.load_planner(values), values)
    onboard = OnboardPipeline(pipeline.load_predictor({'calibration_coverage': 0.0}),
                              loop)                                      # as the replay
    tracker = PedestrianTracker(TrackerConfig())
    rows = []
    with BagReader(bag) as reader:
        for topic, data, _, _ in reader.messages():
            if topic == '/goal_pose':
                g = deserialize_message(data, PoseStamped).pose.position
                loop.set_goal(np.array([g.x, g.y]))
            elif topic == '/mocap/pedestrians':
                m = deserialize_message(data, PoseArray)
                xy = np.array([(q.position.x, q.position.y) for q in m.poses]).reshape(-1, 2)
                tracker.add_detections(to_seconds(m.header.stamp), xy)
            elif topic == '/robot/lip_state':
                lip = deserialize_message(data, LipState)
                t = to_seconds(lip.header.stamp)
                snap = tracker.snapshot(t, (lip.x, lip.y))
                tracks = [TrackInput(k.track_id, k.history, k.history_valid)
                          for k in snap.tracks]
                td = Touchdown(EgoState(lip.x, lip.y, lip.sagittal_velocity, lip.heading,
                                        lip.lateral_velocity), int(lip.step_index),
                               int(lip.stance_foot), latched_of(lip))
                if pause > 0:
                    time.sleep(pause)
                result = onboard.on_touchdown(td, tracks, time=t)
                plan = result.plan
                rows.append((plan.solve_time, plan.iterations, len(result.pedestrians),
                             plan.message))
    if not rows:
        print(f'{bag}: no /robot/lip_state message: nothing to solve', file=sys.stderr)
        return 1
    s = stats_ms([r[0] for r in rows])
    print(f"solve_time without ROS (pause {pause:g} s): n {s['n']}, p50 {s['p50_ms']:.1f} "
          f"ms, p99 {s['p99_ms']:.1f} ms, max {s['max_ms']:.1f} ms; the slowest:")
    for solve, its, n, message in sorted(rows, reverse=True)[:5]:
        print(f'  {1e3 * solve:6.1f} ms  {its} iterations  {n} pedestrians  {message[:70]}')
    return 0


def main(argv: list[str] | None = None) -> int:
    """Run the measurement, print and write the results."""
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--bag', type=Path,
                        default=ROOT / 'szn_bringup' / 'bags' / 'mocap_crowd30.mcap')
    parser.add_argument('--json', type=Path, default=ROOT / 'out' / 'latency' /
                        'latency.json')
    parser.add_argument('--one-process', action='store_true',
                        help='the three nodes in one process (onboard_process)')
    parser.add_argument('--time-budget', type=float, default=0.2, metavar='S',
                        help="the planner's time_budget [s] (default 0.2, the robot's)")
    parser.add_argument('--no-ros', action='store_true',
                        help='only the solves: the bag through the nodes\' cores in this '
                        'process, no graph')
    parser.add_argument('--pause', type=float, default=0.0, metavar='S',
                        help='with --no-ros: sleep this long before each solve (0.4: the '
                        "graph's time between touchdowns)")
    args = parser.parse_args(argv)
    if args.no_ros:
        return solves_without_ros(args.bag, args.pause, args.time_budget)
    if args.one_process:
        scene, processes, target = 'replay_mocap_one_process.yaml', ONE_PROCESS, \
            'onboard_process'
    else:
        scene, processes, target = 'replay_mocap.yaml', NODES, 'szn_mpc'
    domain_id = random.randint(100, 199)
    env = {**os.environ, 'OMP_NUM_THREADS': '1', 'ROS_DOMAIN_ID': str(domain_id)}
    listener = Listener(domain_id)
    graph = subprocess.Popen(
        ['szn', 'launch', str(ROOT / 'szn_bringup' / 'scenes' / scene), '--set',
         f'{target}.time_budget={args.time_budget}', '--set',
         f'{target}.prediction_timeout=0.15'],
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env,
        start_new_session=True)
    pids: dict[str, int] = {}
    log: list[str] = []

    def read() -> None:
        for line in graph.stdout:
            log.append(line)
            m = re.search(r'started (\S+) \(pid (\d+)\)', line)
            if m:
                pids[m.group(1)] = int(m.group(2))

    threading.Thread(target=read, daemon=True).start()
    try:
        deadline = time.monotonic() + 60
        topics = ['/perception/pedestrian_tracks', '/prediction/pedestrians',
                  '/planner/step_command']
        while not all(listener.node.count_publishers(t) for t in topics):
            if time.monotonic() > deadline or graph.poll() is not None:
                print(''.join(log[-30:]), file=sys.stderr)
                return 1
            time.sleep(0.2)
        cpu0 = {n: cpu_seconds(pids[n]) for n in processes}
        t0 = time.perf_counter()
        play = subprocess.run(['szn', 'bag', 'play', str(args.bag), '--clock', '--no-progress',
                               '--wait-for-subscribers', '10', '--delay', '2', '--topics',
                               '/mocap/pedestrians', '/robot/lip_state', '/goal_pose'],
                              env=env, capture_output=True, text=True)
        time.sleep(0.5)
        wall = time.perf_counter() - t0
        cpu = {n: cpu_seconds(pids[n]) - cpu0[n] for n in processes}
        if play.returncode != 0:
            print(play.stderr, file=sys.stderr)
            return 1
    finally:
        os.killpg(graph.pid, signal.SIGINT)
        graph.wait(timeout=30)
        listener.close()
    end_to_end, stages = [], {'touchdown_to_tracks': [], 'tracks_to_prediction': [],
                              'prediction_to_command': [], 'touchdown_to_command': []}
    peds = []
    for td, t_cmd in sorted(listener.cmd.items()):
        track = listener.tracks.get(td)
        if track is None or td not in listener.lip or td not in listener.pred:
            continue
        t_tracks, detection, n_tracks = track
        if detection in listener.mocap:
            end_to_end.append(t_cmd - listener.mocap[detection])
        peds.append(n_tracks)
        stages['touchdown_to_tracks'].append(t_tracks - listener.lip[td])
        stages['tracks_to_prediction'].append(listener.pred[td] - t_tracks)
        stages['prediction_to_command'].append(t_cmd - listener.pred[td])
        stages['touchdown_to_command'].append(t_cmd - listener.lip[td])
    if not end_to_end:
        print('no command could be matched to its detections', file=sys.stderr)
        return 1
    from szn_util.bag.mcap_io import BagReader
    with BagReader(args.bag) as reader:
        span = reader.summary.duration_ns * 1e-9
    result = {
        'bag': str(args.bag), 'one_process': args.one_process,
        'mocap_messages': len(listener.mocap),
        'detections_per_message_median': float(np.median(listener.mocap_sizes)),
        'tracks_per_snapshot_median': float(np.median(peds)),
        'mocap_to_step_command': stats_ms(end_to_end),
        **{k: stats_ms(v) for k, v in stages.items()},
        'planner_solve_time': stats_ms(listener.solve_times or [0.0]),
        'cpu_percent_of_one_core': {n: 100.0 * c / span for n, c in cpu.items()},
        'cpu_percent_total': 100.0 * sum(cpu.values()) / span, 'cpu_seconds': cpu,
        'bag_duration_s': span, 'measured_wall_s': wall}
    args.json.parent.mkdir(parents=True, exist_ok=True)
    args.json.write_text(json.dumps(result, indent=2) + '\n')
    print(f"{'latency [ms]':28s} {'n':>4s} {'p50':>7s} {'p99':>7s} {'max':>7s}")
    for key in ('mocap_to_step_command', *stages, 'planner_solve_time'):
        s = result[key]
        print(f"{key:28s} {s['n']:4d} {s['p50_ms']:7.1f} {s['p99_ms']:7.1f} {s['max_ms']:7.1f}")
    print(f'CPU [% of one core] over the {span:.1f} s bag: ' + ', '.join(
        f'{n} {p:.1f}' for n, p in result['cpu_percent_of_one_core'].items())
        + f", total {result['cpu_percent_total']:.1f}")
    print(f"detections per mocap message (median) "
          f"{result['detections_per_message_median']:.0f}, tracks per snapshot (median, "
          f"within the 4 m radius) {result['tracks_per_snapshot_median']:.0f}, mocap "
          f"messages {result['mocap_messages']}; json {args.json}")
    return 0


if __name__ == '__main__':
    sys.exit(main())

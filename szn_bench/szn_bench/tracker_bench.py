"""Benchmark of the pedestrian tracker: processing time per mocap message and per snapshot.

    python -m szn_bench.tracker_bench --pedestrians 30 --rate 100 --duration 20

Simulates pedestrians walking in a square scene (noisy, with dropped detections), feeds
them to the bare core and to the node's callbacks (reading the serialized PoseArray +
tracking; no DDS transport), and prints the median and p99 of the time each message and each 0.4 s
snapshot took. With ``--live`` it also runs the node as its own process, publishes the
scene to it in real time over DDS with a touchdown every 0.4 s, and prints the node's CPU
use and the delay from each touchdown to its PedestrianTrackArray. Measures and prints;
asserts nothing.
"""
from __future__ import annotations

import argparse
import time

import numpy as np


def _scene(n: int, rate: float, duration: float, noise: float, drop: float, seed: int):
    """Yield (t, detections) for ``n`` walkers bouncing in a 14 x 14 m square."""
    rng = np.random.default_rng(seed)
    pos = rng.uniform(-7, 7, (n, 2))
    heading = rng.uniform(-np.pi, np.pi, n)
    vel = rng.uniform(0.5, 1.5, n)[:, None] * np.stack([np.cos(heading), np.sin(heading)], 1)
    dt = 1.0 / rate
    for k in range(int(duration * rate)):
        pos = pos + vel * dt
        out = np.abs(pos) > 7
        vel[out] *= -1
        z = pos[rng.random(n) >= drop]
        yield k * dt, z + rng.normal(0, noise, z.shape)


def _stats(name: str, seconds: list[float]) -> None:
    ms = np.asarray(seconds) * 1e3
    print(f'{name:<34} n={len(ms):6d}  median {np.median(ms):7.3f} ms  '
          f'p99 {np.percentile(ms, 99):7.3f} ms  max {ms.max():7.3f} ms')


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0],
                                 formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    ap.add_argument('--pedestrians', type=int, default=30, help='walkers in the scene')
    ap.add_argument('--rate', type=float, default=100.0, help='mocap rate [Hz]')
    ap.add_argument('--duration', type=float, default=20.0, help='simulated time [s]')
    ap.add_argument('--noise', type=float, default=0.01, help='detection noise std [m]')
    ap.add_argument('--drop', type=float, default=0.05, help='detection dropout rate')
    ap.add_argument('--seed', type=int, default=0, help='scene seed')
    ap.add_argument('--core-only', action='store_true', help='skip the rclpy node part')
    ap.add_argument('--live', action='store_true',
                    help='also run the node as a process, fed in real time over DDS')
    args = ap.parse_args(argv)
    scene = list(_scene(args.pedestrians, args.rate, args.duration, args.noise, args.drop,
                        args.seed))
    steps = max(1, int(round(0.4 * args.rate)))
    print(f'{args.pedestrians} pedestrians, {args.rate:g} Hz, {args.duration:g} s '
          f'({len(scene)} messages), snapshot every {steps} messages')

    from szn_perception.tracker import PedestrianTracker
    tracker = PedestrianTracker()
    per_msg, per_snap = [], []
    for k, (t, z) in enumerate(scene):
        t0 = time.perf_counter()
        tracker.add_detections(t, z)
        per_msg.append(time.perf_counter() - t0)
        if k % steps == steps - 1:
            t0 = time.perf_counter()
            snap = tracker.snapshot(t, (0.0, 0.0))
            per_snap.append(time.perf_counter() - t0)
    _stats('core add_detections', per_msg)
    _stats('core snapshot', per_snap)
    print(f'  last snapshot: {len(snap.tracks)} tracks within 4 m; counters '
          f'{ {k: v for k, v in tracker.counters.items() if v} }')
    if not args.core_only:
        _bench_node(scene, steps)
    if args.live:
        _bench_live(scene, args.rate, steps)
    return 0


def _bench_node(scene, steps: int) -> None:
    """The node's callbacks, called directly: reading the serialized message included."""
    import rclpy
    from builtin_interfaces.msg import Time
    from geometry_msgs.msg import Pose, PoseArray
    from nav_msgs.msg import Odometry
    from rclpy.serialization import serialize_message
    from szn_msgs.msg import LipState

    from szn_perception.tracker_node import PedestrianTrackerNode

    def stamp(t: float) -> Time:
        ns = round((1000.0 + t) * 1e9)
        return Time(sec=ns // 10**9, nanosec=ns % 10**9)

    context = rclpy.Context()
    rclpy.init(context=context)
    try:
        node = PedestrianTrackerNode(context=context, parameter_overrides=[
            rclpy.parameter.Parameter('fallback_period', value=0.0),
            rclpy.parameter.Parameter('snapshot_wait', value=0.0)])
        odom = Odometry()
        odom.header.stamp = stamp(0.0)
        node._on_odom(odom)
        msgs = []
        for t, z in scene:       # serialize first: the sender's cost, not ours
            m = PoseArray(poses=[Pose() for _ in z])
            m.header.stamp, m.header.frame_id = stamp(t), 'world'
            for pose, (x, y) in zip(m.poses, z):
                pose.position.x, pose.position.y = float(x), float(y)
            msgs.append((m.header.stamp, serialize_message(m)))
        per_msg, per_snap = [], []
        for k, (m_stamp, data) in enumerate(msgs):
            t0 = time.perf_counter()
            node._on_raw_detections(data)      # what the subscription calls
            per_msg.append(time.perf_counter() - t0)
            if k % steps == steps - 1:
                lip = LipState()
                lip.header.stamp = m_stamp
                t0 = time.perf_counter()
                node._on_lip(lip)
                per_snap.append(time.perf_counter() - t0)
        _stats('node PoseArray callback (raw)', per_msg)
        _stats('node LipState -> published tracks', per_snap)
        node.destroy_node()
    finally:
        rclpy.shutdown(context=context)


def _bench_live(scene, rate: float, steps: int) -> None:
    """The node as a process: its CPU share and the touchdown -> tracks delay over DDS."""
    import subprocess
    import sys

    import rclpy
    from geometry_msgs.msg import Pose, PoseArray
    from nav_msgs.msg import Odometry
    from rclpy.qos import qos_profile_sensor_data
    from szn_msgs.msg import LipState, PedestrianTrackArray

    proc = subprocess.Popen([sys.executable, '-c',
                             'from szn_perception.tracker_node import main; main()'])
    context = rclpy.Context()
    rclpy.init(context=context)
    try:
        io = rclpy.create_node('tracker_bench_io', context=context)
        mocap = io.create_publisher(PoseArray, 'mocap/pedestrians', qos_profile_sensor_data)
        odom = io.create_publisher(Odometry, 'robot/odom', qos_profile_sensor_data)
        lip = io.create_publisher(LipState, 'robot/lip_state', 10)
        sent: dict[tuple[int, int], float] = {}
        delays: list[float] = []

        def on_tracks(msg) -> None:
            key = (msg.header.stamp.sec, msg.header.stamp.nanosec)
            if key in sent:
                delays.append(time.perf_counter() - sent.pop(key))
        io.create_subscription(PedestrianTrackArray, 'perception/pedestrian_tracks',
                               on_tracks, 10)
        executor = rclpy.executors.SingleThreadedExecutor(context=context)
        executor.add_node(io)
        deadline = time.monotonic() + 20
        while not lip.get_subscription_count() and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.05)
        clock = io.get_clock()
        cpu0, wall0 = _cpu_seconds(proc.pid), time.monotonic()
        for k, (_, z) in enumerate(scene):
            now = clock.now().to_msg()
            m = PoseArray(poses=[Pose() for _ in z])
            m.header.stamp, m.header.frame_id = now, 'world'
            for pose, (x, y) in zip(m.poses, z):
                pose.position.x, pose.position.y = float(x), float(y)
            mocap.publish(m)
            o = Odometry()
            o.header.stamp = now
            odom.publish(o)
            if k % steps == steps - 1:
                touchdown = LipState()
                touchdown.header.stamp = now
                sent[(now.sec, now.nanosec)] = time.perf_counter()
                lip.publish(touchdown)
            end = wall0 + (k + 1) / rate
            while time.monotonic() < end:
                executor.spin_once(timeout_sec=max(0.0, end - time.monotonic()))
        cpu, wall = _cpu_seconds(proc.pid) - cpu0, time.monotonic() - wall0
        for _ in range(20):
            executor.spin_once(timeout_sec=0.01)
        print(f'live node process: CPU {100 * cpu / wall:.1f} % of one core over {wall:.1f} s '
              f'at {rate:g} Hz')
        if delays:
            _stats('live touchdown -> tracks (DDS)', delays)
        print(f'  {len(delays)} of {len(delays) + len(sent)} snapshots received')
        io.destroy_node()
    finally:
        rclpy.shutdown(context=context)
        proc.terminate()
        proc.wait(timeout=10)


def _cpu_seconds(pid: int) -> float:
    """User + system CPU time of a process from /proc (Linux) [s]."""
    import os
    with open(f'/proc/{pid}/stat') as f:
        fields = f.read().rsplit(')', 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf('SC_CLK_TCK')


if __name__ == '__main__':
    raise SystemExit(main())

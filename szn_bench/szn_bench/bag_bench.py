"""Measure `szn bag` on the demo's heaviest stream: 30 pedestrians of mocap at 100 Hz.

Publishes geometry_msgs/PoseArray (30 poses) at 100 Hz and a StepCommand every 0.4 s for
--seconds while `szn bag record` runs in its own process; then prints what was recorded
(drops, file size), the recorder's CPU use, and how closely `szn bag play` reproduces the
recorded inter-message gaps at rate 1. Prints numbers; asserts nothing.

  source env.sh && python -m szn_bench.bag_bench --seconds 10
"""
import argparse
import os
import resource
import signal
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np
import rclpy
from geometry_msgs.msg import Pose, PoseArray
from rclpy.executors import SingleThreadedExecutor
from rclpy.qos import QoSProfile, ReliabilityPolicy
from szn_msgs.msg import StepCommand

from szn_util.bag.mcap_io import BagReader

MOCAP = QoSProfile(depth=10, reliability=ReliabilityPolicy.BEST_EFFORT)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--seconds', type=float, default=10.0)
    parser.add_argument('--pedestrians', type=int, default=30)
    args = parser.parse_args()
    os.environ.setdefault('ROS_DOMAIN_ID', str(150 + os.getpid() % 50))
    bag = Path(tempfile.mkdtemp()) / 'bench.mcap'

    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    node = rclpy.create_node('bench_bag', context=ctx)
    ex = SingleThreadedExecutor(context=ctx)
    ex.add_node(node)
    mocap = node.create_publisher(PoseArray, '/mocap/pedestrians', MOCAP)
    steps = node.create_publisher(StepCommand, '/planner/step_command', QoSProfile(depth=1))
    rec = subprocess.Popen(['szn', 'bag', 'record', '-o', str(bag), '--topics',
                            '/mocap/pedestrians', '/planner/step_command'],
                           stderr=subprocess.PIPE, text=True)
    while not (mocap.get_subscription_count() and steps.get_subscription_count()):
        ex.spin_once(timeout_sec=0.05)
    sent = 0
    start = time.monotonic()
    k = 0
    while time.monotonic() - start < args.seconds:
        msg = PoseArray()
        msg.header.frame_id = 'world'
        msg.poses = [Pose() for _ in range(args.pedestrians)]
        for i, pose in enumerate(msg.poses):
            pose.position.x, pose.position.y = 0.01 * k + i, 0.5 * i
        mocap.publish(msg)
        sent += 1
        if k % 40 == 0:
            steps.publish(StepCommand(step_index=k // 40))
        k += 1
        next_at = start + k * 0.01
        while time.monotonic() < next_at:
            ex.spin_once(timeout_sec=max(next_at - time.monotonic(), 0.0))
    time.sleep(0.5)
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    rec.send_signal(signal.SIGINT)
    rec.communicate(timeout=30)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime + after.ru_stime) - (before.ru_utime + before.ru_stime)
    wall = time.monotonic() - start
    with BagReader(bag) as reader:
        counts = {t.name: t.count for t in reader.summary.topics}
        mocap_times = [t for _, _, t, _ in reader.messages(['/mocap/pedestrians'])]
    got = counts.get('/mocap/pedestrians', 0)
    print(f'mocap: sent {sent}, recorded {got} ({100.0 * (sent - got) / sent:.1f} % lost), '
          f'step commands recorded {counts.get("/planner/step_command", 0)}')
    print(f'file {bag.stat().st_size / 1024:.0f} KiB for {wall:.1f} s; recorder CPU '
          f'{cpu:.2f} s = {100 * cpu / wall:.0f} % of one core (incl. start-up)')

    arrivals = []
    node.create_subscription(PoseArray, '/mocap/pedestrians',
                             lambda m: arrivals.append(time.monotonic()), MOCAP)
    play = subprocess.Popen(['szn', 'bag', 'play', str(bag), '--no-progress',
                             '--wait-for-subscribers', '10'], stderr=subprocess.PIPE, text=True)
    while play.poll() is None:
        ex.spin_once(timeout_sec=0.01)
    for _ in range(50):
        ex.spin_once(timeout_sec=0.01)
    want = np.diff(np.array(mocap_times) * 1e-9)
    have = np.diff(arrivals)
    n = min(len(want), len(have))
    err = np.abs(have[:n] - want[:n]) * 1e3
    span = (mocap_times[-1] - mocap_times[0]) * 1e-9
    print(f'play rate 1: received {len(arrivals)}/{got}; |gap error| p50 {np.median(err):.2f} '
          f'ms, p99 {np.percentile(err, 99):.2f} ms, max {err.max():.2f} ms; span '
          f'{arrivals[-1] - arrivals[0]:.3f} s vs recorded {span:.3f} s')
    ex.shutdown()
    node.destroy_node()
    rclpy.shutdown(context=ctx)


if __name__ == '__main__':
    main()

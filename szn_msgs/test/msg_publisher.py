"""Publisher side of the round-trip test, run as a separate process so every sample
crosses a real DDS transport and CDR (de)serialization.

Publishes each sample once, with reliable + transient-local QoS so a subscriber that
joins later still receives it, then spins until killed or ``--lifetime`` seconds pass.
"""
import argparse
import sys
import time
from pathlib import Path

import rclpy
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

sys.path.insert(0, str(Path(__file__).resolve().parent))
from msg_samples import samples  # noqa: E402

QOS = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                 durability=DurabilityPolicy.TRANSIENT_LOCAL)


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument('--lifetime', type=float, default=60.0)
    args = parser.parse_args()
    rclpy.init()
    node = rclpy.create_node('szn_msgs_roundtrip_publisher')
    pubs = []
    for name, msg in samples().items():
        pub = node.create_publisher(type(msg), f'roundtrip/{name}', QOS)
        pub.publish(msg)
        pubs.append(pub)
    print('published', len(pubs), flush=True)
    deadline = time.monotonic() + args.lifetime
    try:
        while time.monotonic() < deadline and rclpy.ok():
            rclpy.spin_once(node, timeout_sec=0.1)
    except KeyboardInterrupt:
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == '__main__':
    main()

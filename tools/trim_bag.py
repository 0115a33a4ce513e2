#!/usr/bin/env python3
"""Cut a time window and a topic subset out of an MCAP bag (to make the sample bags).

  python tools/trim_bag.py out/run.mcap szn_bringup/bags/mocap_crowd30.mcap --start 8 --length 12 \
      --topics /mocap/pedestrians /robot/lip_state /goal_pose --latched /goal_pose

--start is seconds after the bag's first message. The newest message of each --latched
topic before the window (a transient-local goal, say) is copied to the window's start, so
a replay of the cut bag still gets it. Messages are copied as stored (CDR), with their
topics' types, definitions, type hashes and recorded QoS. --retime TOPIC... sets those
messages' log times to their header stamps: a recorder on the lockstep simulator's
/clock logs a message some simulated milliseconds after it was published (the simulation
runs on while the message travels), and a replay would deliver it that late.
"""
from __future__ import annotations

import argparse
import struct
import sys
from pathlib import Path


def header_stamp_ns(data: bytes) -> int:
    """The header stamp of a CDR message that starts with std_msgs/Header [ns]."""
    order = '<' if data[1] == 1 else '>'        # the encapsulation says the byte order
    sec, nanosec = struct.unpack_from(order + 'iI', data, 4)
    return sec * 1_000_000_000 + nanosec


def main(argv: list[str] | None = None) -> int:
    """Parse, copy, print the counts."""
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('bag', type=Path)
    parser.add_argument('output', type=Path)
    parser.add_argument('--start', type=float, default=0.0, help='[s] after the first message')
    parser.add_argument('--length', type=float, default=float('inf'), help='[s]')
    parser.add_argument('--topics', nargs='+', default=None, help='default: all')
    parser.add_argument('--latched', nargs='*', default=[],
                        help='topics whose last message before the window is kept')
    parser.add_argument('--retime', nargs='*', default=[],
                        help='topics (stamped messages) logged at their header stamp')
    args = parser.parse_args(argv)
    from szn_util.bag.mcap_io import BagReader
    from szn_util.bag.mcap_writer import BagWriter
    with BagReader(args.bag) as reader:
        infos = {t.name: t for t in reader.summary.topics}
        topics = args.topics or sorted(infos)
        missing = [t for t in topics if t not in infos]
        if missing:
            print(f'trim_bag: not in {args.bag}: {", ".join(missing)}', file=sys.stderr)
            return 1
        t0 = reader.summary.start_ns + int(args.start * 1e9)
        t1 = t0 + int(min(args.length, 1e6) * 1e9)
        latched: dict[str, bytes] = {}
        kept: list[tuple[int, str, bytes]] = []
        for topic, data, log_ns, _ in reader.messages(topics):
            if topic in args.retime:
                log_ns = header_stamp_ns(data)
            if log_ns < t0:
                if topic in args.latched:
                    latched[topic] = data
                continue
            if log_ns <= t1:
                kept.append((log_ns, topic, data))
        kept += [(t0, name, data) for name, data in latched.items()]
        kept.sort(key=lambda m: m[0])
        with BagWriter(args.output) as writer:
            for name in topics:
                i = infos[name]
                writer.add_topic(name, i.type, i.definition, i.offered_qos,
                                 type_hash=i.type_hash)
            for log_ns, topic, data in kept:
                writer.write(topic, data, log_ns)
            counts = dict(writer.counts)
    print(f'{args.output}: ' + ', '.join(f'{t} {n}' for t, n in counts.items()))
    return 0


if __name__ == '__main__':
    sys.exit(main())

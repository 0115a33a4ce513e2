#!/usr/bin/env python3
"""Cut a time window and a topic subset out of an MCAP bag (to make the sample bags).

  python tools/trim_bag.py out/run.mcap bags/mocap_crowd30.mcap --start 8 --length 12 \
      --topics /mocap/pedestrians /robot/lip_state /goal_pose --latched /goal_pose

--start is seconds after the bag's first message. The newest message of each --latched
topic before the window (a transient-local goal, say) is copied to the window's start, so
a replay of the cut bag still gets it. Messages are copied as stored (CDR), with their
topics' types, definitions and recorded QoS.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path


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
    args = parser.parse_args(argv)
    from szn_cli.bag.mcap_io import BagReader, BagWriter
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
        with BagWriter(args.output) as writer:
            for name in topics:
                i = infos[name]
                writer.add_topic(name, i.type, i.definition, i.offered_qos)
            for topic, data, log_ns, _ in reader.messages(topics):
                if log_ns < t0:
                    if topic in args.latched:
                        latched[topic] = data
                    continue
                if log_ns > t1:
                    break
                for name in list(latched):
                    writer.write(name, latched.pop(name), t0)
                writer.write(topic, data, log_ns)
            counts = dict(writer.counts)
    print(f'{args.output}: ' + ', '.join(f'{t} {n}' for t, n in counts.items()))
    return 0


if __name__ == '__main__':
    sys.exit(main())

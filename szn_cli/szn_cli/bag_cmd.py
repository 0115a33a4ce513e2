"""Record, replay and summarize MCAP bags in the layout ROS 2 Jazzy's rosbag2 writes
(profile ros2, ros2msg schemas, CDR messages, each channel's QoS and type hash, the
rosbag2 metadata record), readable by the mcap CLI, Foxglove and `ros2 bag info|play`.

  szn bag record -o out/run.mcap --topics /planner/step_command /robot/lip_state
  szn bag record --all --duration 30
  szn bag info out/run.mcap
  szn bag play out/run.mcap --rate 2 --clock --topics /mocap/pedestrians /robot/odom

record stops on Ctrl-C, SIGTERM or --duration and always closes the file properly. Log
times are receive times [ns]: wall clock, or with --use-sim-time the latest /clock (for
a graph on simulated time, e.g. the lockstep simulator). play republishes with the
recorded timing divided by --rate and each topic's recorded QoS; --clock publishes the
bag's log time on /clock for nodes run with use_sim_time:=true.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import signal
import sys
import threading
import time
from contextlib import contextmanager
from pathlib import Path
from typing import Iterator

HELP = 'record, play and inspect MCAP bags (record | play | info)'
DEFAULT_OUT_DIR = Path('out') / 'bags'
RECOVER_HELP = ('read a bag that was not closed (e.g. its recorder was killed) up to the '
                'first damaged record, in file order')


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of `szn bag` and its three subcommands."""
    sub = parser.add_subparsers(dest='bag_command', metavar='<record|play|info>',
                                required=True)
    rec = sub.add_parser('record', help='record topics to an MCAP file',
                         description='Record topics to an MCAP file until Ctrl-C, SIGTERM '
                         'or --duration. Types are discovered from the graph; messages are '
                         'stored as received (CDR) with the wall receive time as log time. '
                         'Exit code: 0 recorded and closed; 1 the file could not take more '
                         '(a full disk, a file-size limit: the bag ends, readable, at its '
                         'last complete chunk, and the one error line says how many messages '
                         'it kept); 2 a bad option or an output path that cannot be a bag.')
    rec.add_argument('-o', '--output', default=None,   # a str: a trailing '/' counts
                     help=f'bag file (default: {DEFAULT_OUT_DIR}/bag_<UTC time>.mcap)')
    what = rec.add_mutually_exclusive_group(required=True)
    what.add_argument('--topics', nargs='+', metavar='TOPIC', help='topics to record')
    what.add_argument('-a', '--all', action='store_true',
                      help='record every topic (except hidden ones), also those that appear '
                      'later (the graph is re-read every 0.5 s)')
    rec.add_argument('--duration', type=float, default=None, metavar='S',
                     help='stop after S seconds of wall time')
    rec.add_argument('--use-sim-time', action='store_true',
                     help='log times from /clock instead of the wall clock (messages before '
                     'the first /clock are dropped)')
    rec.add_argument('--max-rate', action='append', default=[], metavar='TOPIC=HZ',
                     help='write at most HZ messages a second of TOPIC (log time), e.g. '
                     '/robot/odom=20; repeatable')
    rec.add_argument('--overwrite', action='store_true',
                     help='replace the output file if it exists')
    rec.add_argument('--compression', choices=('zstd', 'lz4', 'none'), default='zstd',
                     help='MCAP chunk compression (default: zstd)')
    rec.set_defaults(_bag=run_record)

    play = sub.add_parser('play', help='republish an MCAP bag',
                          description='Republish a bag with its recorded timing (scaled by '
                          '--rate) and QoS. Ctrl-C stops.')
    play.add_argument('bag', type=Path, help='the .mcap file')
    play.add_argument('-r', '--rate', type=float, default=1.0,
                      help='playback speed factor (default 1.0)')
    play.add_argument('--topics', nargs='+', metavar='TOPIC', default=None,
                      help='play only these topics')
    play.add_argument('--clock', action='store_true',
                      help='publish the bag time on /clock (for nodes with use_sim_time)')
    play.add_argument('--clock-rate', type=float, default=40.0, metavar='HZ',
                      help='/clock rate (wall time) with --clock (default 40, as rosbag2)')
    play.add_argument('--clock-topics', nargs='+', metavar='TOPIC', default=[],
                      help='with --clock, also publish /clock right before each message of '
                      'these topics (rosbag2\'s --clock-topics)')
    play.add_argument('--clock-topics-all', action='store_true',
                      help='with --clock, also publish /clock right before every message')
    play.add_argument('-l', '--loop', action='store_true', help='play again and again')
    play.add_argument('--start-offset', type=float, default=0.0, metavar='S',
                      help='start S seconds (bag time) after the first message')
    play.add_argument('--delay', type=float, default=0.0, metavar='S',
                      help='wait S seconds after creating the publishers (DDS discovery)')
    play.add_argument('--wait-for-subscribers', type=float, default=0.0, metavar='S',
                      help='wait up to S seconds until every played topic has a subscriber')
    play.add_argument('--no-progress', action='store_true', help='no progress bar')
    play.add_argument('--recover', action='store_true', help=RECOVER_HELP)
    play.set_defaults(_bag=run_play)

    info = sub.add_parser('info', help='summarize an MCAP bag',
                          description='Duration, start and end, and message count and type '
                          'of every topic, like `ros2 bag info`, and whether the bag\'s '
                          'rosbag2 metadata record (what `ros2 bag info` reads) agrees.')
    info.add_argument('bag', type=Path, help='the .mcap file')
    info.add_argument('--json', action='store_true', help='print the summary as JSON')
    info.add_argument('--recover', action='store_true', help=RECOVER_HELP)
    info.add_argument('--quick', action='store_true',
                      help='read only the summary (default: read every chunk and check '
                      'its CRC, which finds flipped bytes the summary cannot show)')
    info.set_defaults(_bag=run_info)


def run(args: argparse.Namespace) -> int:
    """Dispatch to the subcommand; a BagError is one clear line on stderr and exit 1."""
    from szn_util.bag import BagError
    try:
        return args._bag(args)
    except BagError as exc:
        print(f'szn bag {args.bag_command}: error: {exc}', file=sys.stderr)
        return 1


def run_info(args: argparse.Namespace) -> int:
    """`szn bag info`."""
    from szn_cli.bag_info import format_summary, summary_dict
    from szn_util.bag.mcap_io import BagReader
    with BagReader(args.bag, recover=args.recover) as reader:
        if reader.damage:
            print(f'szn bag info: warning: recovered: {reader.damage}', file=sys.stderr)
            check = 'not checked (recovered file)'
        elif args.quick:
            check = 'not checked (--quick)'
        else:
            check = f'{reader.verify()} chunks read, CRCs ok'
        summary = reader.summary
        if summary.rosbag2 is not None and summary.rosbag2_problem:
            print(f'szn bag info: warning: the rosbag2 metadata record disagrees with the '
                  f'bag: {summary.rosbag2_problem}', file=sys.stderr)
        if args.json:
            print(json.dumps({**summary_dict(reader.summary), 'integrity': check}, indent=2))
        else:
            print(format_summary(reader.summary) + f'\nIntegrity:         {check}')
    return 0


@contextmanager
def stop_on_signals(exit_after: float | None = None) -> Iterator[threading.Event]:
    """An event set by SIGINT and SIGTERM while the block runs (handlers restored after),
    so loops finish their current message and files are closed properly. With
    ``exit_after`` [s], a process still running that long after the first signal exits
    (code 0, one line on stderr): a recorder whose ROS teardown hangs must not outlive
    the launcher that asked it to stop.

    The watchdog thread needs the interpreter lock, which rclpy's destruction of DDS
    entities holds for seconds on a loaded machine (a recorder stopped with its graph
    stayed 11 s, to the launcher's SIGKILL); so the signal also arms
    :class:`szn_util.hard_exit.HardExit`, which needs no Python, ``HARD_EXIT_MARGIN_S``
    later. Leaving the block cancels it: the stop was finished."""
    from szn_util.hard_exit import HardExit
    from szn_util.stop import HARD_EXIT_MARGIN_S
    stop = threading.Event()
    previous = {}
    hard_exit = HardExit()

    def exit_later() -> None:
        time.sleep(exit_after)
        print(f'szn: still stopping {exit_after:g} s after the signal: exiting',
              file=sys.stderr, flush=True)
        os._exit(0)

    def handler(signum, frame) -> None:
        if exit_after is not None and not stop.is_set():
            after = exit_after + HARD_EXIT_MARGIN_S
            hard_exit.arm(after, f'szn: still stopping {after:g} s after the signal, '
                          'inside a C call that holds the interpreter lock: exiting')
            threading.Thread(target=exit_later, name='stop-watchdog', daemon=True).start()
        stop.set()

    for sig in (signal.SIGINT, signal.SIGTERM):
        previous[sig] = signal.signal(sig, handler)
    try:
        yield stop
    finally:
        hard_exit.cancel()
        for sig, old in previous.items():
            signal.signal(sig, old)


@contextmanager
def ros_context() -> Iterator[object]:
    """An initialized rclpy Context without rclpy's signal handlers (ours stop cleanly)."""
    import rclpy
    from rclpy.signals import SignalHandlerOptions
    context = rclpy.Context()
    rclpy.init(context=context, signal_handler_options=SignalHandlerOptions.NO)
    try:
        yield context
    finally:
        context.try_shutdown()


def parse_max_rates(items: list[str]) -> dict[str, float]:
    """``TOPIC=HZ`` options -> {topic: Hz}; ValueError naming the bad one."""
    out: dict[str, float] = {}
    for item in items:
        topic, sep, hz = item.rpartition('=')
        try:
            rate = float(hz)
        except ValueError:
            rate = math.nan
        if not (sep and topic and math.isfinite(rate) and rate > 0):
            raise ValueError(f'--max-rate {item[:80]!r}: expected TOPIC=HZ with HZ > 0')
        out[topic] = rate
    return out


RECORD_STOP_GRACE_S = 5.0


def run_record(args: argparse.Namespace) -> int:
    """`szn bag record`."""
    from rclpy.executors import SingleThreadedExecutor

    from szn_util.bag import BagError
    from szn_util.bag.mcap_writer import BagWriter
    from szn_util.bag.ros import BagRecorder, record
    output = Path(args.output) if args.output else DEFAULT_OUT_DIR / time.strftime(
        'bag_%Y%m%d_%H%M%S.mcap', time.gmtime())
    if args.duration is not None and not args.duration > 0:
        print('szn bag record: error: --duration must be positive', file=sys.stderr)
        return 2
    try:
        max_rates = parse_max_rates(args.max_rate)
    except ValueError as exc:
        print(f'szn bag record: error: {exc}', file=sys.stderr)
        return 2
    if (args.output or '').endswith(('/', os.sep)) or output.is_dir():
        print(f'szn bag record: error: -o {args.output} is a directory: give the bag a file '
              f'name, e.g. {output / "run.mcap"}', file=sys.stderr)
        return 2
    if Path(output).exists() and not args.overwrite:
        print(f'szn bag record: error: {output} exists (use --overwrite to replace it)',
              file=sys.stderr)
        return 2
    try:
        writer = BagWriter(output, compression=args.compression)
    except BagError as exc:           # an output path that cannot be a bag: a usage error
        print(f'szn bag record: error: {exc}', file=sys.stderr)
        return 2
    # the bag is closed as soon as the recording stops, before the ROS teardown, and a
    # stop that still runs RECORD_STOP_GRACE_S after the signal ends the process
    with stop_on_signals(RECORD_STOP_GRACE_S) as stop, ros_context() as context, writer:
        recorder = BagRecorder(writer, args.topics or (), args.all, context=context,
                               use_sim_time=args.use_sim_time, max_rates=max_rates)
        executor = SingleThreadedExecutor(context=context)
        executor.add_node(recorder)
        print(f'szn bag record: recording to {output} (Ctrl-C to stop)', file=sys.stderr)
        try:
            record(recorder, executor, stop, args.duration)
        finally:
            missing, dropped = recorder.missing(), recorder.dropped
            try:
                writer.close()
            except BagError as exc:    # the disk filled up while the last chunk was written
                recorder.failure = str(exc)
            executor.shutdown()
            recorder.destroy_node()
    if recorder.failure:
        print(f'szn bag record: error: {recorder.failure}; the recording is incomplete',
              file=sys.stderr)
        return 1
    total = sum(writer.counts.values())
    print(f'szn bag record: wrote {total} messages on {len(writer.counts)} topics to '
          f'{output}', file=sys.stderr)
    if dropped:
        print(f'szn bag record: warning: dropped {dropped} messages received before the first '
              '/clock', file=sys.stderr)
    if missing:
        print(f'szn bag record: warning: never saw a publisher on {", ".join(missing)}',
              file=sys.stderr)
    return 0


def run_play(args: argparse.Namespace) -> int:
    """`szn bag play`."""
    from tqdm import tqdm

    from szn_util.bag.mcap_io import BagReader
    from szn_util.bag.ros import BagPlayer, PlayOptions
    if not (args.rate > 0 and args.rate != float('inf')):
        print('szn bag play: error: --rate must be a positive number', file=sys.stderr)
        return 2
    if not args.clock_rate > 0:
        print('szn bag play: error: --clock-rate must be positive', file=sys.stderr)
        return 2
    options = PlayOptions(rate=args.rate, topics=args.topics,
                          start_offset_s=max(args.start_offset, 0.0), loop=args.loop,
                          clock=args.clock, clock_rate_hz=args.clock_rate,
                          clock_topics=None if args.clock_topics_all else args.clock_topics,
                          wait_for_subscribers_s=max(args.wait_for_subscribers, 0.0),
                          delay_s=max(args.delay, 0.0))
    with stop_on_signals() as stop, BagReader(args.bag, recover=args.recover) as reader, \
            ros_context() as context:
        if reader.damage:
            print(f'szn bag play: warning: recovered: {reader.damage}', file=sys.stderr)
        player = BagPlayer(reader, options, context=context)
        try:
            if options.wait_for_subscribers_s > 0 and not player.wait_for_subscribers(stop):
                print('szn bag play: warning: not every topic has a subscriber; playing '
                      'anyway', file=sys.stderr)
            span = max(reader.summary.end_ns - player.start_ns, 0) / 1e9
            with tqdm(total=round(span, 3), unit='s', desc='bag time', disable=(
                    args.no_progress or None), bar_format='{l_bar}{bar}| {n:.1f}/{total:.1f} '
                    's [{elapsed}<{remaining}]') as bar:
                def progress(bag_ns: int) -> None:
                    position = round(min(max(bag_ns - player.start_ns, 0) / 1e9, span), 3)
                    if position < bar.n:  # --loop started over
                        bar.reset(total=round(span, 3))
                    bar.update(position - bar.n)
                finished = player.play(stop, progress)
            if finished:
                player.wait_for_delivery()
        finally:
            published = player.published
            player.destroy_node()
    state = 'done' if finished else 'stopped'
    print(f'szn bag play: {state}, published {published} messages', file=sys.stderr)
    return 0

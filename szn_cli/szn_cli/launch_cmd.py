"""Start a node graph from a launch file: every node its own process (found like `szn
run`), prefixed colored logs, respawn of crashed nodes, clean shutdown on Ctrl-C/SIGTERM.

  szn launch szn_bringup/scenes/paper_scene.yaml --record out/demo.mcap --duration 60
  szn launch paper_scene --viewer                  # a scene of szn_bringup
  szn launch hw_stationary_and_approaching --set crowd_sim.seed=3 --summary out/s.json
  szn launch paper_scene --only crowd_sim digit_bridge      # one process group
  szn launch paper_scene --print                   # show the command lines, start nothing
  szn launch szn_bringup onboard.launch.yaml use_sim_time:=true   # as ros2 launch would

A launch file is a scene (szn_bringup/scenes: goal, scenario, record, ...; it includes the
packages' ROS 2 launch files for its nodes) or a ROS 2 launch file in the YAML format
(share/<pkg>/launch/*.launch.yaml), given as a path, as package://PKG/launch/FILE or as
PACKAGE FILE like ros2 launch, with launch arguments NAME:=VALUE.

The launcher sends the launch file's goal (or --goal X,Y) through the planner's
navigate_to_goal action (szn_msgs/NavigateToGoal) when it runs the planner (szn_mpc), and
publishes it on /goal_pose (the bag's record of it, and the goal of a planner another
launcher runs), and watches the run: it stops the graph when the action's result says the
goal was reached (the measured CoM at a touchdown within the goal tolerance; a launcher
without the planner judges by the same rule on the touchdowns) unless --keep-running, when the goal
was refused or cancelled (the result's reason is logged), when the robot falls (the low
level's LowLevelStatus or the planner's ROBOT_FALLEN), after --duration seconds of the
graph's clock (simulation time with use_sim_time), after --timeout seconds of wall time,
when a required node exits without respawn, or when a respawned node keeps failing at
start (its respawn limit). It then logs every node's exit code and prints a one-line
summary (reached goal, fell, steps, distance to the nearest pedestrian, median solve
time).

Exit code: 0 the robot reached the goal (or, with no goal, a clean stop); 1 it did not
(duration, timeout, every node exited, the goal refused or cancelled); 2 a bad launch file
or option; 3 the robot fell; 4 a node failed (a required node exited without respawn, or a
node kept failing at start past its respawn limit); 5 the --record bag is incomplete (the
recorder failed, e.g. a full disk: the bag ends, readable, at its last complete chunk);
130 interrupted before the goal.
Precedence: 3, 5, 0, 4, 130, 1.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import shlex
import signal
import sys
import time
from pathlib import Path


HELP = 'start a node graph from a launch file (record, respawn, exit code = goal reached)'
RECORDER = 'record'
EXIT_REACHED, EXIT_NOT_REACHED, EXIT_USAGE, EXIT_FELL, EXIT_NODE_FAILED = 0, 1, 2, 3, 4
EXIT_RECORDING_INCOMPLETE, EXIT_INTERRUPTED = 5, 130
# how long the launcher's own ROS teardown may take after the summary is out; rclpy's
# destruction of DDS entities took 1-5 s on two loaded cores (szn_util.hard_exit), and a
# Fast DDS shared-memory port left locked by a stopped node blocked it for good [s]
TEARDOWN_S = 10.0


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of `szn launch`."""
    parser.add_argument('--goal', default=None, metavar='X,Y',
                        help="navigation goal [m] instead of the launch file's (its frame "
                        'and tolerance are kept)')
    parser.add_argument('launch_file', help='launch file (.yaml), a scene of szn_bringup, '
                        'package://PKG/launch/FILE.launch.yaml, or a package (then FILE)')
    parser.add_argument('launch_args', nargs='*', metavar='[FILE] NAME:=VALUE',
                        help="the launch file in the package's share/PKG/launch when "
                        'launch_file is a package; launch arguments of a ROS 2 launch file')
    parser.add_argument('--record', type=Path, default=None, metavar='FILE.mcap',
                        help="record the launch file's `record` topics to this bag "
                        '(szn bag record, --use-sim-time when the graph runs on sim time)')
    parser.add_argument('--duration', type=float, default=None, metavar='S',
                        help='stop after S seconds of the graph clock (sim time with '
                        "use_sim_time; default: the launch file's duration, else none)")
    parser.add_argument('--timeout', type=float, default=None, metavar='S',
                        help='stop after S seconds of wall time')
    view = parser.add_mutually_exclusive_group()
    view.add_argument('--headless', dest='viewer', action='store_const', const=False,
                      default=None, help='no simulator viewer')
    view.add_argument('--viewer', dest='viewer', action='store_const', const=True,
                      help='open the simulator viewer (needs a display)')
    parser.add_argument('--only', nargs='+', metavar='NODE', default=None,
                        help='start only these nodes (a process group)')
    parser.add_argument('--exclude', nargs='+', metavar='NODE', default=None,
                        help='start all nodes but these')
    parser.add_argument('--set', action='append', default=[], metavar='NODE.PARAM=VALUE',
                        help='override a parameter (VALUE in YAML), e.g. crowd_sim.seed=3')
    parser.add_argument('--domain-id', type=int, default=None, metavar='N',
                        help='ROS_DOMAIN_ID of the launcher and every node')
    parser.add_argument('--keep-running', action='store_true',
                        help='do not stop when the goal is reached')
    parser.add_argument('--summary', type=Path, default=None, metavar='FILE.json',
                        help='write the run summary as JSON')
    parser.add_argument('--color', choices=('auto', 'always', 'never'), default='auto',
                        help='colored log prefixes (auto: when stdout is a terminal)')
    parser.add_argument('--print', dest='dry_run', action='store_true',
                        help='print the command lines and exit')


def _scenes_dir() -> Path | None:
    """The installed scenes of szn_bringup, None when it is not built."""
    from szn_cli.launch.spec import ament_share, LaunchError
    try:
        return ament_share('szn_bringup') / 'scenes'
    except LaunchError:          # not built or not sourced: paths only
        return None


def find_launch_file(name: str, rest: list[str] | None = None) -> tuple[Path, dict[str, str]]:
    """The launch file and its launch arguments from the command line: ``FILE`` (a path,
    else a scene of szn_bringup (share/szn_bringup/scenes/<name>[.yaml]), or
    ``package://PKG/FILE``) or ``PACKAGE FILE`` as
    ``ros2 launch`` takes them (FILE in share/PACKAGE/launch), then ``NAME:=VALUE``."""
    from szn_cli.launch.spec import LaunchError, ament_share, resolve_file
    rest = list(rest or [])
    if rest and ':=' not in rest[0]:
        package, file = name, rest.pop(0)
        path = resolve_file(f'package://{package}/launch/{file}', Path('.'), ament_share,
                            what='launch file')
    elif name.startswith('package://'):
        path = resolve_file(name, Path('.'), ament_share, what='launch file')
    else:
        scenes = _scenes_dir()
        candidates = [Path(name)] + ([scenes / name, scenes / f'{name}.yaml'] if scenes else [])
        path = next((c for c in candidates if c.is_file()), None)
        if path is None:
            where = f' (nor a scene in {scenes})' if scenes else ''
            raise LaunchError(f'launch file {name!r} not found{where}')
    arguments: dict[str, str] = {}
    for item in rest:
        key, sep, value = item.partition(':=')
        if not (sep and key):
            raise LaunchError(f'{item[:40]!r}: expected a launch argument NAME:=VALUE')
        arguments[key] = value
    return path, arguments


def parse_sets(items: list[str]) -> dict[str, dict[str, object]]:
    """``NODE.PARAM=VALUE`` options -> {node: {param: value}} (VALUE parsed as YAML)."""
    from szn_cli.launch.spec import LaunchError
    from szn_util.safe_yaml import YamlFileError, loads_yaml, short
    out: dict[str, dict[str, object]] = {}
    for item in items:
        key, sep, value = item.partition('=')
        node, dot, param = key.partition('.')
        if not (sep and dot and node and param):
            raise LaunchError(f'--set {short(item)}: expected NODE.PARAM=VALUE')
        try:
            out.setdefault(node, {})[param] = loads_yaml(value, f'--set {short(item)}')
        except YamlFileError as exc:
            raise LaunchError(str(exc)) from None
    return out


def parse_goal(text: str, base):
    """``--goal X,Y`` -> a Goal with ``base``'s frame and tolerance (defaults without)."""
    from szn_cli.launch.spec import Goal, LaunchError
    try:
        x, y = (float(v) for v in text.split(','))
    except ValueError:
        raise LaunchError(f'--goal {text[:40]!r}: expected X,Y in metres, e.g. 6.0,12.0') \
            from None
    if not (math.isfinite(x) and math.isfinite(y)):
        raise LaunchError(f'--goal {text[:40]!r}: X and Y must be finite')
    if base is None:
        return Goal(x, y)
    return Goal(x, y, base.frame_id, base.tolerance)


def build_children(spec, args, sets: dict[str, dict[str, object]]):
    """(node Children, recorder Child or None) with their full command lines."""
    from szn_cli.launch.spec import LaunchError, ament_share, command_line, \
        node_parameters, resolve_file
    from szn_cli.launch.supervisor import Child
    from szn_cli.run_cmd import executables

    base = spec.path.resolve().parent
    unknown = sorted(set(sets) - {n.name for n in spec.nodes})
    if unknown:
        raise LaunchError(f'--set: no node named {", ".join(unknown)}')
    if args.viewer and not spec.viewer_node:
        raise LaunchError(f'{spec.path} names no viewer node (viewer: {{node: ...}})')
    scenario = spec.scenario
    if scenario and ('/' in scenario or scenario.endswith('.yaml')) \
            and not Path(scenario).is_absolute():
        scenario = str(base / scenario)
    children = []
    for node in spec.select(args.only, args.exclude):
        try:
            found = executables(node.package)
        except LookupError:
            raise LaunchError(f'node {node.name}: package {node.package!r} not found in the '
                              'ament index (is the workspace built and sourced?)') from None
        if node.executable not in found:
            raise LaunchError(f'node {node.name}: no executable {node.executable!r} in '
                              f'{node.package} (has: {", ".join(sorted(found)) or "none"})')
        files = [resolve_file(f, base, ament_share) for f in node.parameter_files]
        params = node_parameters(spec, node, args.viewer, scenario)
        params.update(sets.get(node.name, {}))
        argv = command_line(found[node.executable], node, files, params)
        children.append(Child(node.name, argv, node.respawn, node.respawn_delay,
                              node.required, respawn_limit=node.respawn_limit,
                              wait_for=list(node.wait_for)))
    recorder = None
    if args.record is not None:
        if not spec.record_topics:
            raise LaunchError(f'--record: {spec.path} lists no `record` topics')
        args.record.parent.mkdir(parents=True, exist_ok=True)
        argv = [sys.executable, '-m', 'szn_cli.main', 'bag', 'record', '-o',
                str(args.record), '--overwrite', '--topics', *spec.record_topics]
        for topic, hz in spec.record_rates.items():
            argv.append(f'--max-rate={topic}={hz:g}')
        if spec.use_sim_time:
            argv.append('--use-sim-time')
        recorder = Child(RECORDER, argv, respawn=False, required=False)
    return children, recorder


def run(args: argparse.Namespace) -> int:
    """Start, watch, stop; the exit code says whether the goal was reached."""
    from szn_cli.launch.spec import LaunchError, load
    try:
        spec = load(*find_launch_file(args.launch_file, args.launch_args))
        sets = parse_sets(args.set)
        if args.goal is not None:
            spec.goal = parse_goal(args.goal, spec.goal)
        children, recorder = build_children(spec, args, sets)
    except LaunchError as exc:
        print(f'szn launch: error: {exc}', file=sys.stderr)
        return EXIT_USAGE
    for warning in spec.warnings:
        print(f'szn launch: warning: {warning}', file=sys.stderr)
    if args.dry_run:
        for child in children + ([recorder] if recorder else []):
            print(f'{child.name}: ' + shlex.join(child.argv))    # pasteable into a shell
        return 0
    if args.domain_id is not None:
        os.environ['ROS_DOMAIN_ID'] = str(args.domain_id)
    duration = spec.duration if args.duration is None else args.duration
    return supervise(spec, children, recorder, duration, args)


def supervise(spec, children, recorder, duration: float, args) -> int:
    """The launcher's main loop (see the module docstring for when it stops)."""
    from rclpy.experimental import EventsExecutor

    from szn_cli.bag_cmd import ros_context, stop_on_signals
    from szn_cli.launch.monitor import LaunchMonitor
    from szn_cli.launch.supervisor import Supervisor
    from szn_util.hard_exit import HardExit

    color = args.color == 'always' or (args.color == 'auto' and sys.stdout.isatty())
    sup = Supervisor(sys.stdout, color=color)
    for child in ([recorder] if recorder else []) + children:
        sup.add(child)
    t_wall = time.monotonic()
    teardown = HardExit()
    with stop_on_signals() as stop, ros_context() as context:
        # the touchdowns come from the scene's low level, or in a replay (a scene without
        # one) from the bag player
        trusted = {} if spec.node('lowlevel_controller') else {'robot/lip_state':
                                                               'szn_bag_player'}
        planner = next((c for c in children if c.name == 'szn_mpc'), None)
        monitor = LaunchMonitor(spec.goal, spec.use_sim_time, trusted,
                                goal_action=planner is not None,
                                arrival='touchdown', context=context)
        planner_starts = 0
        # the EventsExecutor (as the nodes: szn_util.node_main.spin_node): the monitor
        # hears the lockstep odometry at 500 Hz of simulated time
        executor = EventsExecutor(context=context)
        executor.add_node(monitor)
        sup.say(f'{spec.path}: {spec.description} ({len(children)} nodes, ROS_DOMAIN_ID '
                f'{os.environ.get("ROS_DOMAIN_ID", "0")})')
        sup.start_all()
        reason, foreign = '', ''
        try:
            while not reason:
                executor.spin_once(timeout_sec=0.05)
                sup.poll()
                if planner is not None and planner.starts != planner_starts:
                    if planner_starts:
                        monitor.planner_restarted()
                    planner_starts = planner.starts
                monitor.send_goal()
                for child in sup.waiting():
                    if not stop.is_set() and all(monitor.count_publishers(t) > 0
                                                 for t in child.wait_for):
                        sup.start(child)
                if stop.is_set():
                    reason = 'interrupted'
                elif monitor.stats.fell:
                    reason = f'the robot fell ({monitor.stats.fall_reason})'
                elif monitor.stats.reached and not args.keep_running:
                    reason = f'goal reached ({monitor.stats.reached_by})'
                elif monitor.stats.goal_outcome in ('refused', 'cancelled'):
                    reason = (f'goal {monitor.stats.goal_outcome} '
                              f'({monitor.stats.goal_outcome_reason})')
                elif sup.failed:
                    reason = sup.failure
                elif monitor.elapsed() >= duration:
                    reason = f'duration {duration:g} s reached'
                elif args.timeout is not None and time.monotonic() - t_wall >= args.timeout:
                    reason = f'wall timeout {args.timeout:g} s reached'
                elif not any(c.pid or c.restart_at is not None or c in sup.waiting()
                             for c in children):
                    reason = 'every node exited'
            sup.say(f'stopping: {reason}')
            foreign = monitor.sources_note()
            if foreign:
                sup.say(f'ignored (not a trusted source): {foreign}')
            sup.stop([c for c in sup.children if c is not recorder])
            if recorder is not None:
                sup.stop([recorder])
        finally:
            sup.stop()
            sup.say('exit codes: ' + ', '.join(f'{c.name} {_exit_text(c)}'
                                               for c in sup.children))
            # the run is over: its summary and exit code before the ROS teardown, which
            # can block in Fast DDS (a shared-memory port whose lock a stopped node left
            # held); a teardown that does not end exits with the run's code all the same
            try:
                code = report(spec, args, monitor, sup, children, recorder, reason, foreign,
                              time.monotonic() - t_wall)
                teardown.arm(TEARDOWN_S, f'szn launch: the ROS teardown did not end within '
                             f'{TEARDOWN_S:g} s of the summary (a DDS call blocked): '
                             f'exiting with the run\'s code {code}', code)
            finally:
                executor.shutdown()
                monitor.destroy_node()
    teardown.cancel()
    return code


def report(spec, args, monitor, sup, children, recorder, reason: str, foreign: str,
           wall_time: float) -> int:
    """Write the run's summary (``--summary``), print its line and return the exit code."""
    stats = monitor.stats
    summary = stats.as_dict()
    # the recorder exits 0 only when it closed the bag in full
    recording_complete = None if recorder is None else recorder.exits == [0]
    summary.update(reason=reason, foreign_publishers=foreign,
                   clock_jumps=monitor.clock.jumps,
                   wall_time_s=wall_time,
                   graph_time_s=monitor.elapsed(), launch_file=str(spec.path),
                   bag=str(args.record) if args.record else None,
                   recording_complete=recording_complete,
                   respawns={c.name: c.starts - 1 for c in children if c.starts > 1},
                   exit_codes={c.name: c.exits for c in sup.children})
    if args.summary is not None:
        args.summary.parent.mkdir(parents=True, exist_ok=True)
        args.summary.write_text(json.dumps(summary, indent=2, default=_json_default) + '\n')
    incomplete = '' if recording_complete is not False else \
        f' | recording INCOMPLETE (recorder exit {_exit_text(recorder)})'
    print(f'summary: {stats.line()} | {summary["graph_time_s"]:.1f} s graph time, '
          f'{summary["wall_time_s"]:.0f} s wall{incomplete}', flush=True)
    return exit_code(stats, reason, spec.goal is not None, sup.failed is not None,
                     recording_complete is not False)


def exit_code(stats, reason: str, has_goal: bool, node_failed: bool,
              recording_complete: bool = True) -> int:
    """The launcher's exit code (see the module docstring) from the run's stats, the
    reason it stopped and whether the bag asked for was closed in full."""
    if stats.fell:
        return EXIT_FELL
    if not recording_complete:
        return EXIT_RECORDING_INCOMPLETE
    if stats.reached:
        return EXIT_REACHED
    if node_failed:
        return EXIT_NODE_FAILED
    if reason == 'interrupted':
        return EXIT_INTERRUPTED
    return EXIT_NOT_REACHED if has_goal else EXIT_REACHED


def _exit_text(child) -> str:
    """A child's last exit code for the log (a negative code is the signal that ended it)."""
    if not child.exits:
        return 'never started'
    code = child.exits[-1]
    if code < 0:
        try:
            return f'{code} ({signal.Signals(-code).name})'
        except ValueError:
            return str(code)
    return str(code)


def _json_default(value):
    if isinstance(value, float) and not math.isfinite(value):
        return None
    raise TypeError(type(value).__name__)

"""Walking benchmark of the Digit-like robot: the ALIP + passivity controller in MuJoCo.

Conditions: commanded speed v in {0, 0.2, 0.4, 0.6, 0.8, 1.0} m/s (reached by a ramp of
0.2 m/s per step), heading changes of +-0.1 and +-0.2 rad per step at 0.4 m/s, 6 N s
forward and lateral pushes at 0.4 m/s, side steps of +-0.1 and +-0.2 m per step at 0 and
0.4 m/s and of +-0.1 m while turning +-0.2 rad per step at 0.4 m/s (the lateral velocity
d / (2 k) ramped like the speed; --grid: also every speed x turn-rate pair); 150 steps each
(--quick: 16). Prints the issue's metrics against its targets; --json writes them, --plots
draws heading tracking, velocity tracking and the CoM path with the footprints per
condition. --envelope OUT.yaml measures what the robot walks within the targets
(``szn_description.robot_envelope``) and writes it; --jobs N or --ray [ADDRESS] walk its
rows in parallel processes or as Ray tasks (szn_bench.parallel), the same rows and file.

Modes: in-process (controller core + MuJoCo in one loop: fast, deterministic) and graph
(the digit_bridge and lowlevel_controller nodes in lockstep, talking over ROS topics).

Example:
  szn walk-test --quick
  szn walk-test --json out/walk_test/results.json --plots out/walk_test
  szn walk-test --mode graph --quick --conditions v0.4
  szn walk-test --envelope szn_description/config/robot_envelope.yaml
  szn walk-test --envelope out/envelope.yaml --ray 192.168.1.10:6379
  szn walk-test --replay out/mujoco.json --replay-trial 4
"""
from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

HELP = 'walking benchmark of the MuJoCo Digit-like robot (in-process or node graph)'
QUICK_STEPS = 16
COLUMNS = (('falls', 'falls', '{:d}'), ('v rms', 'velocity_rms', '{:.3f}'),
           ('hdg max', 'heading_error_max', '{:.3f}'),
           ('dT max', 'step_duration_error_max', '{:.3f}'),
           ('width', 'spacing_mean', '{:.3f}'), ('width err', 'spacing_error_max', '{:.3f}'),
           ('w err lip', 'spacing_error_max_lip', '{:.3f}'),
           ('dy', 'lateral_step_mean', '{:+.3f}'), ('dy rms', 'lateral_error_rms', '{:.3f}'),
           ('dy lip', 'lateral_error_rms_lip', '{:.3f}'),
           ('sat', 'saturation_fraction', '{:.3f}'), ('tick ms', 'tick_median_ms', '{:.2f}'),
           ('RTF', 'real_time_factor', '{:.2f}'))


def add_arguments(parser: argparse.ArgumentParser) -> None:
    from szn_bench import parallel
    parser.add_argument('--mode', choices=['inprocess', 'graph'], default='inprocess',
                        help='in-process loop (default) or the two nodes in lockstep')
    parser.add_argument('--steps', type=int, default=150, help='steps per condition')
    parser.add_argument('--quick', action='store_true',
                        help=f'{QUICK_STEPS} steps per condition (for tests)')
    parser.add_argument('--conditions', default='',
                        help='comma-separated condition names (default: all; see --list)')
    parser.add_argument('--grid', action='store_true',
                        help='also every speed x turn-rate pair (20 more conditions)')
    parser.add_argument('--list', action='store_true', help='list the conditions and exit')
    parser.add_argument('--json', type=Path, default=None, help='write the metrics here')
    parser.add_argument('--plots', type=Path, default=None,
                        help='write one PNG per condition into this folder')
    parser.add_argument('--strict', action='store_true',
                        help='exit 1 when a condition misses a target')
    parser.add_argument('--quiet', action='store_true', help='no progress bar')
    parser.add_argument('--robot', default='envelope',
                        help="graph mode: the lowlevel_controller's robot envelope "
                        "('envelope', 'paper' or a YAML file); it clamps the conditions' "
                        "commands into it")
    parser.add_argument('--envelope', type=Path, default=None, metavar='OUT.yaml',
                        help='measure the robot envelope (speed, speed change, turn, side '
                        'step and their combinations within the targets) and write it')
    parser.add_argument('--envelope-steps', type=int, default=None,
                        help='steps per envelope row (default 30)')
    parser.add_argument('--envelope-name', default='mujoco_digit_like',
                        help='the name written into the envelope file')
    parser.add_argument('--envelope-cap', action='append', default=[], metavar='NAME=VALUE',
                        help='an upper end for the search (speed [m/s], turn [rad per step], '
                        'speed_change [m/s per step], side [m per step], side_change '
                        '[m/s per step], side_stop [m/s per step toward rest], turn_change '
                        '[rad per step: the heading change\'s change, at least the turn]; '
                        'repeatable): '
                        'the rows test each bound and its corners, not every combination a '
                        'planner sends, so cap a file at what the MuJoCo benchmark walks '
                        'without a fall')
    parser.add_argument('--envelope-resume', type=Path, default=None, metavar='EARLIER.yaml',
                        help='reuse the rows of an earlier envelope file (walked by the same '
                        'controller code with as many steps per row) instead of walking them '
                        'again; only the rows it lacks are walked')
    parallel.add_arguments(parser, '--envelope: the rows')
    replay = parser.add_argument_group(
        'replaying a benchmark trial', 'walk the step commands a `szn bench --robot-model '
        'mujoco --json FILE` trial latched, open loop (no planner, no crowd), through the '
        'same clamp, controller and MuJoCo robot: does a fall come from the commands '
        'alone? Edit the commands in the JSON to find which one causes it')
    replay.add_argument('--replay', type=Path, default=None, metavar='BENCH.json',
                        help='the szn bench --json file')
    replay.add_argument('--replay-planner', default=None,
                        help="the planner's trials (default: the file's only planner)")
    replay.add_argument('--replay-trial', type=int, default=0,
                        help="the trial's index in the file (default 0)")
    replay.add_argument('--replay-hold', type=int, default=3,
                        help='steps to hold the last command after the list (default 3): '
                        'the step a trial fell in has no recorded command')


def _cell(fmt: str, value, ok: bool | None) -> str:
    if isinstance(value, float) and math.isnan(value):
        text = '-'
    else:
        text = fmt.format(value)
    return text + ('' if ok is None else ('' if ok else '!'))


def format_table(results: list[dict]) -> str:
    """One row per condition; '!' marks a value that misses the issue's target."""
    head = ['condition'] + [c[0] for c in COLUMNS]
    rows = [head]
    for r in results:
        rows.append([r['name']] + [_cell(fmt, r[key], r['pass'].get(key))
                                   for _, key, fmt in COLUMNS])
    widths = [max(len(row[i]) for row in rows) for i in range(len(head))]
    return '\n'.join('  '.join(cell.rjust(w) for cell, w in zip(row, widths)) for row in rows)


def run_replay(args: argparse.Namespace) -> int:
    """``--replay``: one benchmark trial's commands walked again; a table of its
    touchdowns and whether (and when) the robot fell, against what the trial recorded."""
    from .command_replay import load_commands, replay
    if args.replay_trial < 0 or args.replay_hold < 0:
        print('szn walk-test: --replay-trial and --replay-hold must be >= 0', file=sys.stderr)
        return 2
    try:
        commands, robot, recorded = load_commands(args.replay, args.replay_planner,
                                                  args.replay_trial)
        result = replay(commands, robot, args.replay_hold)
    except ValueError as exc:
        print(f'szn walk-test: --replay {exc}', file=sys.stderr)
        return 2
    print(f'{"touchdown":>9s} {"t [s]":>6s} {"v cmd":>7s} {"dtheta":>7s} {"vl cmd":>7s} '
          f'{"v":>7s} {"vl":>7s}')
    for s in result.steps:
        v, dtheta, vl = s.command
        print(f'{s.touchdown:9d} {s.time:6.2f} {v:+7.3f} {dtheta:+7.3f} {vl:+7.3f} '
              f'{s.velocity:+7.3f} {s.lateral_velocity:+7.3f}')
    walked = (f'fell at {result.fall_time:.3f} s' if result.fell
              else f'walked {len(result.steps)} steps without a fall')
    trial = (f'the trial fell at {recorded:.3f} s' if math.isfinite(recorded)
             else 'the trial did not fall')
    print(f'replay of {len(commands)} commands (+{args.replay_hold} held), robot {robot!r}: '
          f'{walked}; {trial}')
    return 0


def run_envelope(args: argparse.Namespace) -> int:
    """``--envelope``: the envelope search with a progress bar, its rows and the file; on
    ``--jobs`` processes or ``--ray`` workers, the same rows and file."""
    from szn_bench.parallel import from_args, WorkersError

    from .envelope_search import STEPS
    steps = args.envelope_steps or STEPS
    if steps < 20:
        print('szn walk-test: --envelope-steps must be at least 20 (ramp, jumps, settling)',
              file=sys.stderr)
        return 2
    try:
        workers = from_args(args)
    except ValueError as err:
        print(f'szn walk-test: {err}', file=sys.stderr)
        return 2
    try:
        if workers.serial:
            return _search(args, steps, None)
        with workers.pool() as pool:
            return _search(args, steps, pool)
    except WorkersError as err:
        print(f'szn walk-test: {err}', file=sys.stderr)
        return 2


def _search(args: argparse.Namespace, steps: int, pool) -> int:
    """The envelope search (on ``pool``'s workers, or in this process for None)."""
    from tqdm import tqdm

    from .envelope_search import Caps, Search
    try:
        caps = Caps.parse(args.envelope_cap)
    except ValueError as exc:
        print(f'szn walk-test: --envelope-cap {exc}', file=sys.stderr)
        return 2
    expected_rows = 145                # about what the search runs (143 here); grows if needed
    with tqdm(total=expected_rows * steps, unit='step', disable=args.quiet,
              file=sys.stderr) as bar:
        done = [0]

        def on_steps(n: int) -> None:
            bar.update(n)
            done[0] += n
            if done[0] > bar.total:
                bar.total = done[0] + steps
                bar.refresh()

        def on_row(case, row) -> None:
            bar.set_description(f'{case.kind} {case.name}: '
                                f'{"pass" if row["pass"] else "miss"}')
            if args.quiet:
                return
            tqdm.write(f'{case.name:34s} {case.kind:12s} '
                       f'{"pass" if row["pass"] else "MISS " + ",".join(row["failed"])}',
                       file=sys.stderr)

        search = Search(steps, on_row=on_row, on_steps=on_steps, pool=pool, caps=caps)
        if args.envelope_resume is not None:
            from szn_description.robot_envelope import RobotEnvelope
            try:
                reused = search.preload(RobotEnvelope.load(args.envelope_resume).measured)
            except ValueError as exc:
                print(f'szn walk-test: --envelope-resume: {exc}', file=sys.stderr)
                return 2
            tqdm.write(f'{reused} rows reused from {args.envelope_resume}', file=sys.stderr)
        bounds = search.measure()
    source = (f'szn walk-test --envelope {args.envelope}'
              + (f' --envelope-steps {steps}' if args.envelope_steps else '')
              + (f' {caps.describe()}' if caps.describe() else '')
              + (f' --envelope-resume {args.envelope_resume}' if args.envelope_resume
                 else ''))
    env = search.envelope(bounds, args.envelope_name, source)
    print(f'envelope ({len(search.rows)} rows of {steps} steps; '
          f'{sum(r["pass"] for _, r in search.rows.values())} pass)')
    for key in ('sagittal_velocity', 'sagittal_step', 'sagittal_foot', 'velocity_change',
                'heading_change', 'lateral_velocity', 'lateral_step',
                'lateral_velocity_change', 'lateral_stop_change', 'lateral_slow_speed',
                'lateral_slow_velocity', 'lateral_slow_step', 'heading_change_change'):
        print(f'  {key:24s} {getattr(env, key)}')
    if not bounds.get('turn_change_walked', True):
        print('  warning: the turn_change rows miss even at the turn bound; the file '
              'carries the turn bound (the least a straight stop after a turn needs)')
    print(f'wrote {env.save(args.envelope)}')
    return 0


def run(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    from .walk_test import TARGETS, default_conditions, metrics
    if args.envelope is not None:
        return run_envelope(args)
    if args.replay is not None:
        return run_replay(args)
    if args.jobs is not None or args.ray is not None:
        print('szn walk-test: --jobs and --ray run the --envelope search (the conditions '
              'run in this process)', file=sys.stderr)
        return 2
    steps = QUICK_STEPS if args.quick else args.steps
    if steps < 2:
        print('szn walk-test: --steps must be at least 2', file=sys.stderr)
        return 2
    conditions = default_conditions(steps, grid=args.grid)
    if args.list:
        for c in conditions:
            print(f'{c.name:24s} v={c.velocity:.1f} m/s  dtheta={c.heading_change:+.1f} '
                  f'rad/step  side={c.lateral_step:+.1f} m/step  push={c.push}')
        return 0
    if args.conditions:
        wanted = [n.strip() for n in args.conditions.split(',') if n.strip()]
        unknown = sorted(set(wanted) - {c.name for c in conditions})
        if unknown:
            print(f'szn walk-test: unknown condition(s) {", ".join(unknown)} (see --list)',
                  file=sys.stderr)
            return 2
        conditions = [c for c in conditions if c.name in wanted]
    if args.mode == 'graph':
        from .graph_walk import run_condition_graph

        def runner(cond, on_step=None):
            return run_condition_graph(cond, on_step=on_step,
                                       extra_parameters={'robot': args.robot})
    else:
        from .walk_test import run_condition as runner
    results, records = [], []
    total = sum(c.steps for c in conditions)
    with tqdm(total=total, unit='step', disable=args.quiet, file=sys.stderr) as bar:
        for cond in conditions:
            bar.set_description(cond.name)
            done = [0]

            def on_step(k: int, done=done) -> None:
                bar.update(k - done[0])
                done[0] = k
            rec = runner(cond, on_step=on_step)
            bar.update(cond.steps - done[0])
            records.append(rec)
            results.append(metrics(rec))
    print(f'walk-test ({args.mode}, {steps} steps per condition; "!" misses the target)')
    print(format_table(results))
    print('targets: ' + ', '.join(f'{k} {op} {b}' for k, (op, b) in TARGETS.items()))
    all_pass = all(all(r['pass'].values()) for r in results)
    print('all targets met' if all_pass else 'some targets missed (marked !)')
    if args.json is not None:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        doc = {'mode': args.mode, 'steps': steps, 'targets': TARGETS, 'results': results,
               'touchdowns': {r.name: {k: v.tolist() for k, v in r.arrays().items()}
                              for r in records}}
        args.json.write_text(json.dumps(doc, indent=1, allow_nan=True))
        print(f'wrote {args.json}')
    if args.plots is not None:
        from .plots import plot_record
        for rec in records:
            print(f'wrote {plot_record(rec, args.plots / (rec.name + ".png"))}')
    return 1 if (args.strict and not all_pass) else 0

"""`szn bench`: the paper's Experiment 2 at the ROM level (no ROS needed).

14 x 14 m open space, goal (6, 12), start (0, U[0, 13]) with heading 0, at most 100
steps, success within 1 m of the goal. Each trial seeds the start and the crowd from
--seed + trial index, so every planner meets the same trials.

Planners: decoupled and coupled SZN-MPC, DCBF-MPC, decoupled without the social cost and
decoupled with the ESN trained without the STL losses (decoupled_nosocial /
decoupled_nostl: the paper's Experiment 1 (c), --plots draws social_metric.png), and two
floors: a blind straight-line
walker and an ORCA robot (holonomic RVO2 agent of radius 0.5 m capped at the robot's top
speed; --orca-radius and --orca-max-speed change them). The MPC planners run the robot's
pipeline (szn_planner.pipeline and step_loop: the nodes' parameter defaults, delay
compensation, the command executed one touchdown later, as the low level latches it);
--robot picks the step bounds (default: the envelope our MuJoCo robot was walk-tested
within; 'paper' for the paper's reproduction rows).

--scenario NAME runs a scene of szn_sim/config/scenarios (or a YAML path) instead: its
area, start, goal and pedestrians (scripted ones walk their routes) and the crowd model it
names (e.g. kinematic: non-reactive), unless --crowd is given. Trials then vary only what
the scene leaves random (a sampled start, random pedestrians or goals): a fully scripted
scene with a fixed start and a non-reactive crowd repeats one trial.

Planner parameters: --set szn_mpc.NAME=VALUE and --set szn_prediction.NAME=VALUE (VALUE in
YAML, repeatable) set any parameter of the two nodes that a trial runs, checked against
the nodes' own tables (szn_planner.pipeline: type, range, choices, and the configs built
from them); --safety-distance, --on-infeasible, --robot, --model-error-gp (szn_mpc) and
--set-coverage (szn_prediction calibration_coverage) are short forms of the same. The
planner's name decides szn_mpc's mode and social_cost; the parameters only a node uses
(frames, markers, waiting for or requiring a prediction, the step width sent to the low
level) are refused.

Safety (szn_bench.safety; robot and pedestrians move linearly between touchdowns): min
distance is continuous; safe = never closer than 0.5 m; at-fault = share of trials with a
step within 0.5 m of someone while walking toward them at > 0.1 m/s (passive: only other
intrusions, in the JSON); freeze = steps slower than 0.05 m/s per trial (mean); fallb =
share of the solves that sent a fallback step.

--robot-model mujoco runs each trial with the full-order robot instead of the LIP: the
MuJoCo Digit-like model walked by the ALIP low level in-process (szn_bench.mujoco_trial),
every command held to the robot envelope
as the lowlevel_controller holds it; the table then shows the falls (a fall ends a trial,
neither safe nor reached). Only the MPC planners run there.

--predictor oracle gives the MPC planners the crowd's true future as the sets (a crowd that
does not react to the robot only); --fault-report FILE.json splits every at-fault step into
unavoidable within the envelope / avoided by the oracle / the rest (szn_bench.fault_report).

--jobs N runs the trials in N local processes; --ray [ADDRESS] runs them as Ray tasks, on
a local Ray instance or the cluster whose head is at ADDRESS (szn_bench.parallel): the
same trials, seeds and JSON either way (the solve times aside).

Examples:
  szn bench                                   # 20 trials, 30 pedestrians, social force
  szn bench --trials 200 --jobs 2 --json out/bench.json --plots out/bench
  szn bench --trials 200 --ray 192.168.1.10:6379 --json out/bench.json
  szn bench --crowd orca --invisible --planners decoupled,dcbf,straight
  szn bench --scenario hw_oncoming_pair --trials 5 --planners decoupled,dcbf
  szn bench --robot-model mujoco --planners decoupled --trials 20
  szn bench --set szn_mpc.horizon=5 --set szn_prediction.sensory_radius=5.0
  szn bench --crowd replay --planners decoupled,dcbf --fault-report out/faults.json
  szn bench --density-sweep 10,30,60,120 --planners decoupled --trials 10 --out out/density
"""
from __future__ import annotations

import argparse
import json
import sys
from dataclasses import replace
from pathlib import Path

from .bench_parameters import allowed, node_tables, planner_parameters

HELP = "the paper's planner benchmark (ROM level): SZN-MPC vs DCBF-MPC and floors"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    from . import parallel
    from .trial import PLANNERS
    tables = node_tables()
    mpc, prediction = tables['szn_mpc'], tables['szn_prediction']
    parser.add_argument('--trials', type=int, default=20, help='trials per planner')
    parser.add_argument('--pedestrians', type=int, default=30,
                        help='crowd size (1 to 120; a scripted --scenario brings its own)')
    parser.add_argument('--crowd', default=None,
                        choices=['social_force', 'orca', 'replay', 'kinematic'],
                        help='pedestrian simulator (default social_force, or the one the '
                             '--scenario names; replay: UNIV test trajectories, kinematic: '
                             'straight routes at constant speed; both never react to the '
                             'robot)')
    parser.add_argument('--scenario', default='', metavar='NAME',
                        help='a scene of szn_sim/config/scenarios or a YAML path (default: '
                             "the paper's 14 x 14 m open space); trials vary only what it "
                             'leaves random (its sampled start, random pedestrians or goals)')
    parser.add_argument('--invisible', action='store_true',
                        help='the crowd ignores the robot (always so for replay)')
    parser.add_argument('--sf-factor', type=float, default=None,
                        help="social force: strength of the pedestrians' mutual repulsion "
                             '(pysocialforce social_force.factor; default 10, calibrated so '
                             'that close passes are as rare as in the UNIV data; the '
                             "library's own is 5.1)")
    parser.add_argument('--planners', default='decoupled,dcbf,straight,orca',
                        help=f'comma-separated, from {",".join(PLANNERS)}')
    parser.add_argument('--set', action='append', default=[], metavar='NODE.NAME=VALUE',
                        help='a parameter of szn_mpc or szn_prediction for every trial '
                             '(VALUE in YAML, checked against the node\'s table; repeatable), '
                             'e.g. szn_mpc.horizon=5; szn_mpc.esn_weights and ppn_weights '
                             'replace the shipped networks (not decoupled_nostl\'s ESN)')
    p = mpc['on_infeasible']
    parser.add_argument('--on-infeasible', default=None, metavar=allowed(p),
                        help='szn_mpc on_infeasible: MPC planners, failed solve and no safe '
                             'shifted plan: the step that keeps the most clearance from the '
                             "predicted sets, a stop step, or the least-violation plan's "
                             f'first step when that step is collision-free (default {p.default})')
    p = mpc['safety_distance']
    parser.add_argument('--safety-distance', type=float, default=None,
                        help="szn_mpc safety_distance: the robot's collision set covers a disc "
                             f'of this radius (d of navigation safety) [m], in {allowed(p)}; '
                             f'0: personal space alone (default {p.default:g})')
    p = prediction['calibration_coverage']
    parser.add_argument('--set-coverage', type=float, default=None,
                        help='szn_prediction calibration_coverage: inflate the first '
                             'predicted pedestrian sets so that this fraction of the recent '
                             f'observed positions fell inside them, in {allowed(p)} (0: '
                             f"PPN's sets as they are; default {p.default:g})")
    parser.add_argument('--robot', default=None,
                        help="szn_mpc robot, the robot's step bounds: 'envelope' (what the "
                             'MuJoCo robot was walk-tested within: speed, speed change, turn, '
                             "side step), 'paper' (the paper's table: 0.2 m steps, no side "
                             'steps) or an envelope YAML file (szn walk-test --envelope); '
                             f"default {mpc['robot'].default}")
    parser.add_argument('--step-length', type=float, default=None,
                        help="override the profile's |Delta x_loc| bound per 0.4 s step [m] "
                             "(the paper's table: 0.2, a mean speed of 0.5 m/s)")
    parser.add_argument('--orca-max-speed', type=float, default=None,
                        help="speed cap of the ORCA robot floor [m/s] (default: the robot "
                             "profile's top speed; pedestrians walk 1.0-1.4)")
    parser.add_argument('--orca-radius', type=float, default=0.5,
                        help='radius of the ORCA robot floor [m] (pedestrians are 0.3 in its '
                             'model: 0.5 keeps 0.8 m from their centers; 0.3 only 0.6 m, '
                             'which real reactions eat into)')
    parser.add_argument('--model-error-gp', default=None,
                        help="szn_mpc model_error_gp: G_mu from a model-error GP: 'shipped' "
                             'or a .npz (default none)')
    parser.add_argument('--max-steps', type=int, default=100)
    parser.add_argument('--robot-model', default='rom', metavar='NAME',
                        help="what walks: 'rom' (the planner's LIP, exactly) or 'mujoco' "
                             '(the MuJoCo robot walked by the ALIP low level)')
    parser.add_argument('--seed', type=int, default=0, help='seed of trial 0')
    parallel.add_arguments(parser, 'trials')
    parser.add_argument('--json', type=Path, default=None, help='write metrics and trials')
    parser.add_argument('--predictor', default='ppn', choices=['ppn', 'oracle'],
                        help="the sets the MPC planners avoid: 'ppn' (szn_prediction's) or "
                             "'oracle' (the pedestrians' true future, grown by the tracker's "
                             'noise; needs a crowd that does not react to the robot)')
    parser.add_argument('--fault-report', type=Path, default=None, metavar='FILE.json',
                        help='decompose every at-fault step (unavoidable within the '
                             'envelope / avoided by the oracle / the rest; reruns the trials '
                             'with one with --predictor oracle) and write it here')
    parser.add_argument('--plots', type=Path, default=None,
                        help='folder for the 4-panel figure and a storyboard')
    parser.add_argument('--density-sweep', default=None, metavar='N,N,...',
                        help='crowd density and cost growth: --trials trials of each planner '
                             'with each of these crowd sizes (e.g. 10,30,60,120) in the '
                             "paper's 14 x 14 m; solve time p50 / p99, touchdowns without a "
                             'command and safety per size, into --out (szn_bench.density)')
    parser.add_argument('--out', type=Path, default=None, metavar='DIR',
                        help='--density-sweep: folder for density.json and density.png')


# --robot-model: name -> (module, its trial function), imported only when asked for (the
# MuJoCo trial brings mujoco and the low level).
ROBOT_MODELS = {'rom': ('szn_bench.episode', 'run_trial'),
                'mujoco': ('szn_bench.mujoco_trial', 'run_trial')}


def robot_model_trial(name: str):
    """The trial function of a --robot-model ('rom': the planner's LIP, 'mujoco': the
    MuJoCo robot and the ALIP low level); a one-line ValueError for any other name."""
    if name not in ROBOT_MODELS:
        raise ValueError(f'no robot model {name!r} (choose from {", ".join(ROBOT_MODELS)})')
    from importlib import import_module
    module, function = ROBOT_MODELS[name]
    return getattr(import_module(module), function)


def _density_sweep(args: argparse.Namespace, specs: list, counts: list[int], condition: str,
                   step_duration: float, workers) -> int:
    """--density-sweep: szn_bench.density's sweep of each planner's first trial spec."""
    from .density import print_table, run_sweep, write
    try:
        results = run_sweep(specs, counts, args.trials, workers, step_duration)
    except (ImportError, FileNotFoundError, ValueError) as err:
        print(f'szn bench: {err}', file=sys.stderr)
        return 1
    print_table(results, condition)
    js, png = write(results, args.out, condition)
    print(f'wrote {js} and {png}')
    return 0


def _run(spec, robot_model: str = 'rom'):
    return robot_model_trial(robot_model)(spec)


def run(args: argparse.Namespace) -> int:
    import os
    os.environ.setdefault('OMP_NUM_THREADS', '1')
    from szn_planner.threads import one_blas_thread

    from szn_sim.crowd import load_scenario, NON_REACTIVE

    from .trial import MPC_DEFAULTS, PLANNERS, PREDICTION_DEFAULTS, TrialSpec
    from .parallel import from_args, session, WorkersError

    planners = [p.strip() for p in args.planners.split(',') if p.strip()]
    bad = [p for p in planners if p not in PLANNERS]
    if bad or not planners:
        print(f'unknown planner(s) {bad}; choose from {", ".join(PLANNERS)}', file=sys.stderr)
        return 2
    try:
        robot_model_trial(args.robot_model)
    except (ImportError, ValueError) as err:
        print(f'szn bench: --robot-model: {err}', file=sys.stderr)
        return 2
    if not 1 <= args.pedestrians <= 120 or args.trials < 1:
        print('need 1..120 pedestrians and --trials >= 1', file=sys.stderr)
        return 2
    try:
        workers = from_args(args)
    except ValueError as err:
        print(f'szn bench: {err}', file=sys.stderr)
        return 2
    counts = None
    if args.density_sweep is not None:
        from .density import parse_counts
        try:
            counts = parse_counts(args.density_sweep)
        except ValueError as err:
            print(f'szn bench: {err}', file=sys.stderr)
            return 2
        if args.out is None or args.scenario or args.robot_model != 'rom' \
                or args.fault_report or args.json or args.plots:
            print('szn bench: --density-sweep needs --out DIR and runs the ROM in the '
                  "paper's open space (no --scenario, --robot-model, --fault-report, --json "
                  'or --plots)', file=sys.stderr)
            return 2
    elif args.out is not None:
        print('szn bench: --out is the folder of --density-sweep', file=sys.stderr)
        return 2
    scene = None
    if args.scenario:
        try:
            scene = load_scenario(args.scenario)
        except ValueError as err:
            print(f'szn bench: {err}', file=sys.stderr)
            return 2
    crowd = args.crowd or (scene.crowd if scene is not None and scene.crowd else
                           'social_force')
    if scene is not None and scene.scripted:
        if crowd == 'replay':
            print(f'--crowd replay: scene {scene.name!r} scripts its pedestrians',
                  file=sys.stderr)
            return 2
        args.pedestrians = len(scene.pedestrians)
    params = {}
    if args.sf_factor is not None:
        if crowd != 'social_force' or args.sf_factor <= 0:
            print('--sf-factor needs --crowd social_force and a value > 0', file=sys.stderr)
            return 2
        params['forces'] = {'social_force': {'factor': args.sf_factor}}
    if args.step_length is not None and not 0.05 <= args.step_length <= 0.6:
        print('--step-length must be in [0.05, 0.6] m', file=sys.stderr)
        return 2
    try:
        mpc, prediction, lip = planner_parameters(args)
    except ValueError as err:
        print(f'szn bench: {err}', file=sys.stderr)
        return 2
    # the trial spec's own fields for these; the args record the values that ran
    args.on_infeasible = mpc.pop('on_infeasible', MPC_DEFAULTS['on_infeasible'])
    args.robot = mpc.pop('robot', MPC_DEFAULTS['robot'])
    args.model_error_gp = mpc.pop('model_error_gp', MPC_DEFAULTS['model_error_gp'])
    time_budget = mpc.pop('time_budget', MPC_DEFAULTS['time_budget'])
    args.set_coverage = prediction.pop('calibration_coverage',
                                       PREDICTION_DEFAULTS['calibration_coverage'])
    # the safety distance is always in the trial's mpc values (as the records have it)
    args.safety_distance = mpc.pop('safety_distance', MPC_DEFAULTS['safety_distance'])
    mpc = {'safety_distance': args.safety_distance, **mpc}
    if args.orca_max_speed is None:
        args.orca_max_speed = lip.v_bounds[1]     # the floor walks as fast as the robot
    if not 0.05 <= args.orca_max_speed <= 3.0 or not 0.05 <= args.orca_radius <= 2.0:
        print('--orca-max-speed must be in [0.05, 3] m/s and --orca-radius in [0.05, 2] m',
              file=sys.stderr)
        return 2
    visible = not args.invisible and crowd not in NON_REACTIVE
    try:
        from .fault_report import check_options
        check_options(planners, args.predictor, args.fault_report is not None,
                      args.robot_model, visible, crowd)
    except ValueError as err:
        print(f'szn bench: {err}', file=sys.stderr)
        return 2
    one_blas_thread()
    specs = [TrialSpec(p, crowd, args.pedestrians, visible, args.seed + i,
                       args.max_steps, crowd_params=params, on_infeasible=args.on_infeasible,
                       model_error_gp=args.model_error_gp, time_budget=time_budget, mpc=mpc,
                       set_coverage=args.set_coverage, orca_max_speed=args.orca_max_speed,
                       orca_radius=args.orca_radius, step_length=args.step_length,
                       robot=args.robot, scenario=args.scenario, prediction=prediction,
                       predictor=args.predictor, fault_windows=args.fault_report is not None)
             for p in planners for i in range(args.trials)]
    try:
        with session(workers):
            return _trials(args, specs, planners, scene, crowd, visible, lip, workers, counts)
    except WorkersError as err:
        print(f'szn bench: {err}', file=sys.stderr)
        return 2


def _trials(args: argparse.Namespace, specs: list, planners: list[str], scene, crowd: str,
            visible: bool, lip, workers, counts: list[int] | None) -> int:
    """Run the trials on ``workers``, print the table, write the JSON, the fault report
    and the plots."""
    from functools import partial

    from .parallel import parallel_map
    from .summary import four_panel, print_table, social_violins, storyboard, summarize

    if counts is not None:
        condition = (f'{crowd}, {"visible" if visible else "invisible"} robot, '
                     f'{args.on_infeasible} fallback, robot {args.robot}, '
                     f'{args.trials} trials per size' + ''.join(f', {s}' for s in args.set))
        return _density_sweep(args, specs[::args.trials], counts, condition,
                              lip.step_duration, workers)
    results: dict[str, list] = {p: [] for p in planners}
    try:
        done = parallel_map(partial(_run, robot_model=args.robot_model), specs, workers,
                            'trials', 'trial')
        for spec, res in zip(specs, done):
            results[spec.planner].append(res)
    except (ImportError, FileNotFoundError, ValueError) as err:
        print(f'szn bench: {err}', file=sys.stderr)
        return 1
    condition = ((f'scenario {scene.name}, ' if scene is not None else '')
                 + f'{crowd}{"" if args.sf_factor is None else f" x{args.sf_factor}"}, '
                 f'{args.pedestrians} pedestrians, {"visible" if visible else "invisible"} robot'
                 f', {args.on_infeasible} fallback, safety distance {args.safety_distance} m, '
                 f'set coverage {args.set_coverage}'
                 + f', robot {args.robot} (v <= {lip.v_bounds[1]:g} m/s, step '
                 f'{args.step_length or lip.dx_bounds[1]:g} m, side step '
                 f'{lip.lateral_peak_bounds[1]:g} m)'
                 + (f', ORCA robot r {args.orca_radius} m {args.orca_max_speed} m/s'
                    if 'orca' in planners else ''))
    if args.robot_model != 'rom':
        condition += f', robot model {args.robot_model}'
    if args.predictor != 'ppn':
        condition += f', predictor {args.predictor}'
    if args.set:
        condition += ', ' + ', '.join(args.set)
    summary = {p: summarize(results[p]) for p in planners}
    print_table(summary, f'{condition}, {args.trials} trials')
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(
            {'condition': condition, 'args': {k: str(v) for k, v in vars(args).items()
                                              if k != 'func'},
             'summary': summary,
             'trials': {p: [t.to_json() for t in results[p]] for p in planners}}, indent=1))
        print(f'wrote {args.json}')
    if args.fault_report:
        from .fault_report import report_bench
        report_bench(specs, [r for p in planners for r in results[p]],
                     f'{condition}, {args.trials} trials', workers, args.fault_report,
                     args.plots)
    if args.plots:
        args.plots.mkdir(parents=True, exist_ok=True)
        four_panel(results, args.plots / 'benchmark.png', condition)
        social_violins(results, args.plots / 'social_metric.png', condition)
        first = planners[0]
        story = _run(replace(specs[0], keep_frames=True), args.robot_model)  # trial 0
        storyboard(story, args.plots / f'storyboard_{first}.png')
        print(f'wrote {args.plots}/benchmark.png, social_metric.png and storyboard_{first}.png')
    return 0

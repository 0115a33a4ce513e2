"""The planner parameters of `szn bench` (ROS-free): ``--set NODE.NAME=VALUE`` and the
planner flags, checked against the nodes' own parameter tables (szn_planner.pipeline) and
the configs built from them, as the nodes check them."""
from __future__ import annotations

import argparse

# The nodes a trial runs the parameters of (--set NODE.NAME=VALUE).
NODES = ('szn_mpc', 'szn_prediction')
# Their parameters a trial does not take from --set, and why.
NOT_SET = {
    'szn_mpc': {'mode': 'the planner follows --planners',
                'social_cost': 'the planner follows --planners (decoupled_nosocial)',
                'frame_id': 'the bench has no frames',
                'step_width': 'the bench sends no StepCommand to a low level',
                'prediction_timeout': 'the bench predicts every touchdown before its solve',
                'require_prediction': 'the bench predicts every touchdown before its solve'},
    'szn_prediction': {'frame_id': 'the bench has no frames',
                       'publish_markers': 'the bench publishes nothing',
                       'input_wait': 'the bench predicts every touchdown before its solve'},
}
# The planner flags: short forms of --set NODE.NAME (their defaults: the table's).
FLAGS = {'safety_distance': ('szn_mpc', 'safety_distance'),
         'on_infeasible': ('szn_mpc', 'on_infeasible'),
         'robot': ('szn_mpc', 'robot'),
         'model_error_gp': ('szn_mpc', 'model_error_gp'),
         'set_coverage': ('szn_prediction', 'calibration_coverage')}


def node_tables() -> dict:
    """{node: {name: Param}} of the nodes a trial runs."""
    from szn_planner.pipeline import MPC_PARAMETERS, PREDICTION_PARAMETERS
    from szn_util.parameters import by_name
    return {'szn_mpc': by_name(MPC_PARAMETERS),
            'szn_prediction': by_name(PREDICTION_PARAMETERS)}


def allowed(p) -> str:
    """A parameter's range or choices as the help shows them."""
    if p.choices is not None:
        return '{' + ','.join(p.choices) + '}'
    return f'[{p.range[0]:g}, {p.range[1]:g}]' if p.range is not None else ''


def parse_sets(items: list[str], tables: dict) -> dict[str, dict]:
    """``--set NODE.NAME=VALUE`` options -> {node: {name: value}} (VALUE parsed as YAML,
    typed as the parameter's default; a later one wins); ValueError (one line) for a node
    the bench does not run, a name its table lacks or the bench does not take, a value
    that is no YAML, of the wrong type or outside the parameter's range or choices."""
    from szn_util.parameters import check, coerce
    from szn_util.safe_yaml import loads_yaml, short, YamlFileError
    out: dict[str, dict] = {node: {} for node in NODES}
    for item in items:
        key, sep, text = item.partition('=')
        node, dot, name = key.partition('.')
        where = f'--set {short(item)}'
        if not (sep and dot and node and name):
            raise ValueError(f'{where}: expected NODE.NAME=VALUE')
        if node not in tables:
            raise ValueError(f'{where}: a trial runs the parameters of '
                             f'{" and ".join(NODES)}, not of {short(node)}')
        if name not in tables[node]:
            raise ValueError(f'{where}: {node} has no parameter {short(name)}')
        if name in NOT_SET[node]:
            raise ValueError(f'{where}: not taken by the bench ({NOT_SET[node][name]})')
        try:
            out[node][name] = coerce(tables[node][name], loads_yaml(text, where))
            check(tables[node].values(), {name: out[node][name]})
        except YamlFileError as err:
            raise ValueError(str(err)) from None
        except ValueError as err:
            raise ValueError(f'{where}: {err}') from None
    return out


def planner_parameters(args: argparse.Namespace):
    """The ``szn_mpc`` and ``szn_prediction`` values of ``--set`` and the planner flags
    and the robot's LIP bounds: ({name: value}, {name: value}, LipParams), checked as the
    nodes check them (each value against its table entry: type, range, choices; then the
    configs built from them all: the rules between parameters, the robot file); ValueError
    (one line) otherwise. Only the values given are returned."""
    from szn_planner import pipeline
    from szn_util.parameters import check, coerce
    tables = node_tables()
    values = parse_sets(args.set, tables)
    for flag, (node, name) in FLAGS.items():
        given = getattr(args, flag)
        if given is None:
            continue
        option = '--' + flag.replace('_', '-')
        if name in values[node]:
            raise ValueError(f'{option} and --set {node}.{name}: give one of them')
        try:
            values[node][name] = coerce(tables[node][name], given)
            check(tables[node].values(), {name: values[node][name]})
        except ValueError as err:
            raise ValueError(f'{option}: {err}') from None
    mpc, prediction = values['szn_mpc'], values['szn_prediction']
    robot = mpc.get('robot', tables['szn_mpc']['robot'].default)
    try:
        lip = pipeline.robot_lip(robot)
    except ValueError as err:
        what = '--robot' if args.robot is not None else 'szn_mpc robot'
        raise ValueError(f'{what}: {err}') from None
    try:
        pipeline.loop_settings(mpc, lip)
    except ValueError as err:
        raise ValueError(f'szn_mpc: {err}') from None
    try:
        pipeline.predictor_inputs(prediction)
        pipeline.predictor_settings(prediction)
    except ValueError as err:
        raise ValueError(f'szn_prediction: {err}') from None
    return mpc, prediction, lip

"""The parameter tables the nodes declare and the bench builds from, and their YAML files."""
from pathlib import Path

import pytest
import yaml

from szn_planner import pipeline
from szn_planner.mpc.config import MpcConfig
from szn_planner.perception_health import PerceptionLimits

CONFIG = Path(__file__).resolve().parents[1] / 'config'


@pytest.mark.parametrize('node, table', [('szn_mpc', pipeline.MPC_PARAMETERS),
                                         ('szn_prediction', pipeline.PREDICTION_PARAMETERS)])
def test_the_shipped_parameter_files_hold_the_table_defaults(node, table) -> None:
    # the bench runs the tables' defaults, the launch files the YAML: they must agree
    text = (CONFIG / f'{node}.yaml').read_text()
    values = yaml.safe_load(text)[f'/**/{node}']['ros__parameters']
    assert values == pipeline.defaults(table)


def test_mpc_config_follows_the_parameters() -> None:
    cfg = pipeline.mpc_config({'robot': 'paper', 'mode': 'dcbf', 'horizon': 3,
                               'safety_distance': 0.6, 'hard_steps': 9})
    assert cfg.mode == 'dcbf' and cfg.horizon == 3 and cfg.safety_distance == 0.6
    assert cfg.hard_steps == 3                        # capped at the horizon
    assert cfg.lip.dx_bounds == (-0.2, 0.2) and not cfg.lip.lateral     # the paper's table
    with pytest.raises(ValueError, match='mode'):
        pipeline.mpc_config({'robot': 'paper', 'mode': 'fast'})
    with pytest.raises(ValueError):
        pipeline.mpc_config({'robot': '/nonexistent/envelope.yaml'})


def _other_value(p):
    """A value of parameter ``p`` other than its default, inside its range or choices."""
    if p.choices is not None:
        return next(c for c in p.choices if c != p.default)
    if isinstance(p.default, bool):
        return not p.default
    if isinstance(p.default, str):
        return p.default + 'x'
    low, high = p.range
    value = (low + p.default) / 2 if p.default > low else min(high, p.default + 1)
    return type(p.default)(value) if type(p.default)(value) != p.default else high


def test_every_config_parameter_reaches_its_config() -> None:
    # the configs are built from the values by name (szn_util.parameters.from_values):
    # each parameter of MpcConfig, PerceptionLimits and LoopSettings lands in its field
    from szn_util.parameters import declared
    lip = pipeline.robot_lip('paper')
    for cls, part in ((MpcConfig, lambda s: s.config),
                      (PerceptionLimits, lambda s: s.perception),
                      (pipeline.LoopSettings, lambda s: s)):
        for field_name, p in declared(cls):
            value = 'osqp' if p.name == 'qp_solver' else _other_value(p)
            values = {p.name: value}
            if p.name == 'perception_max_age':
                values['perception_stop_age'] = 10.0
            if p.name == 'hard_steps':
                values['horizon'] = 7
            settings = pipeline.loop_settings(values, lip)
            assert getattr(part(settings), field_name) == value, (cls.__name__, p.name)
    # derived: the personal space from its two parameters, the LIP's backward speed
    cfg = pipeline.mpc_config({'personal_space_a': 0.5, 'personal_space_b': 0.1,
                               'min_velocity': 0.0}, lip)
    assert cfg.personal_space == (0.5, 0.1) and cfg.lip.v_bounds == (0.0, lip.v_bounds[1])
    assert pipeline.mpc_config({}, lip).personal_space == (
        pipeline.PlannerInputs.personal_space_a, pipeline.PlannerInputs.personal_space_b)


def test_predictor_follows_the_parameters() -> None:
    pred = pipeline.load_predictor({'sensory_radius': 3.0, 'calibration_coverage': 0.0})
    assert pred.sensory_radius == 3.0 and pred.calibration is None
    with pytest.raises(ValueError, match='calibration_coverage'):
        pipeline.load_predictor({'calibration_coverage': 1.5})


def test_declared_ranges_hold_the_defaults() -> None:
    ranged = [p for p in pipeline.MPC_PARAMETERS if p.range is not None]
    assert {'perception_max_age', 'perception_stop_age', 'stale_max_velocity',
            'vanish_min_tracks', 'workspace_radius', 'max_goal_coordinate'} <= \
        {p.name for p in ranged}
    for p in ranged:
        assert p.range[0] <= p.default <= p.range[1], p.name
        assert type(p.range[0]) is type(p.default), p.name     # the node's range kind

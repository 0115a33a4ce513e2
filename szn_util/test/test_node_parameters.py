"""Parameters declared from a table: what `ros2 param describe` shows, what `ros2 param
set` is told, and when a live change reaches the node (at its next step, never half
way through one)."""
from __future__ import annotations

import math

import pytest
import rclpy
from rclpy.exceptions import InvalidParameterTypeException, InvalidParameterValueException
from rclpy.node import Node
from rclpy.parameter import Parameter

from szn_util.node_parameters import NodeParameters
from szn_util.parameters import check, defaults, Param

TABLE = (
    Param('mode', 'fast', 'how to run', choices=('fast', 'careful')),
    Param('gain', 2.0, 'a live gain [-]', (0.0, 10.0), live=True),
    Param('low', 0.5, 'lower limit [m]', (0.0, 5.0), live=True),
    Param('high', 1.0, 'upper limit [m]', (0.0, 5.0), live=True),
    Param('count', 3, 'how many [-]', (1, 7)),
    Param('limit', math.inf, 'no limit by default [m]', (0.0, math.inf), live=True),
    Param('style', 'a', 'a live choice', choices=('a', 'b'), live=True),
)


def _build(values: dict) -> tuple[float, float]:
    if not values['low'] < values['high']:
        raise ValueError(f"low must be below high, not {values['low']} >= {values['high']}")
    return values['low'], values['high']


@pytest.fixture
def context():
    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    yield ctx
    rclpy.shutdown(context=ctx)


def _node(context, **overrides) -> tuple[Node, NodeParameters]:
    node = Node('demo', context=context, parameter_overrides=[
        Parameter(k, value=v) for k, v in overrides.items()])
    return node, NodeParameters(node, TABLE, _build)


def _set(node: Node, **values):
    return node.set_parameters([Parameter(k, value=v) for k, v in values.items()])


def test_the_table_checks_its_own_defaults() -> None:
    with pytest.raises(ValueError, match='outside'):
        Param('x', 11.0, '', (0.0, 10.0))
    with pytest.raises(ValueError, match='not one of'):
        Param('x', 'c', '', choices=('a', 'b'))
    assert defaults(TABLE)['gain'] == 2.0
    with pytest.raises(ValueError, match='parameter gain'):
        check(TABLE, {'gain': math.nan})


def test_descriptors_carry_ranges_choices_and_read_only(context) -> None:
    node, params = _node(context)
    mode, gain, count, limit = (node.describe_parameter(n)
                                for n in ('mode', 'gain', 'count', 'limit'))
    assert mode.read_only and 'careful' in mode.additional_constraints
    assert not gain.read_only and gain.description == 'a live gain [-]'
    assert (gain.floating_point_range[0].from_value,
            gain.floating_point_range[0].to_value) == (0.0, 10.0)
    assert (count.integer_range[0].from_value, count.integer_range[0].to_value) == (1, 7)
    assert limit.floating_point_range[0].to_value == math.inf and params['limit'] == math.inf
    node.destroy_node()


def test_start_values_out_of_range_of_the_wrong_type_or_not_a_choice_raise(context) -> None:
    # spin_node turns each of these into one FATAL line and exit code 2
    with pytest.raises(InvalidParameterValueException):
        _node(context, gain=11.0)
    with pytest.raises(InvalidParameterTypeException):
        _node(context, count=2.5)
    with pytest.raises(ValueError, match="'slow' is not one of"):
        _node(context, mode='slow')
    with pytest.raises(ValueError, match='low must be below high'):
        _node(context, low=2.0)


def test_changes_are_refused_with_the_reason_and_change_nothing(context) -> None:
    node, params = _node(context)
    cases = [({'gain': -1.0}, 'out of range'), ({'gain': math.nan}, 'out of range'),
             ({'mode': 'careful'}, 'read-only'), ({'count': 5}, 'read-only'),
             ({'gain': 'high'}, 'type'), ({'style': 'c'}, "'c' is not one of: a, b"),
             ({'low': 1.5}, 'low must be below high')]
    for values, reason in cases:
        (result,) = _set(node, **values)
        assert not result.successful and reason in result.reason, (values, result.reason)
    assert params.take() is None and not params.pending
    assert node.get_parameter('low').value == 0.5 and params.built == (0.5, 1.0)
    node.destroy_node()


def test_accepted_changes_wait_for_the_nodes_next_step(context) -> None:
    node, params = _node(context)
    # each change is checked against the values accepted before it: high first, then low
    assert _set(node, high=3.0)[0].successful
    assert _set(node, low=2.0)[0].successful
    assert node.get_parameter('low').value == 2.0           # what `ros2 param get` says
    assert params['low'] == 0.5 and params.built == (0.5, 1.0)     # the step in progress
    change = params.take()
    assert change.names == {'low', 'high'} and change.built == (2.0, 3.0)
    assert params['low'] == 2.0 and params.built == (2.0, 3.0)
    assert params.take() is None
    # a parameter that is not in the table (rclpy's own) passes through
    assert _set(node, use_sim_time=True)[0].successful and params.take() is None
    node.destroy_node()

"""Parameters declared once on a config dataclass: the table built from its fields, the
config's own checks from the same entries, building it from values, typing a value and
the Markdown rendering."""
from __future__ import annotations

import math
from dataclasses import dataclass

import pytest

from szn_util.parameters import by_name, coerce, defaults, from_values, markdown, Param, \
    param, table, validate


@dataclass(frozen=True)
class Demo:
    """A config with two parameters, one under another name, and a derived field."""

    gain: float = param(2.0, 'a live gain [-]', (0.0, 10.0), live=True)
    mode: str = param('fast', 'how to run', choices=('fast', 'careful'))
    limit: float = param(math.inf, 'no limit | by default [m]', (0.0, math.inf),
                         name='demo_limit')
    pair: tuple = (1, 2)                 # derived from other parameters: no entry

    def __post_init__(self) -> None:
        validate(self)


@dataclass(frozen=True)
class Other:
    count: int = param(3, 'how many [-]', (1, 7))
    enabled: bool = param(True, 'on or off', live=True)


def test_the_table_is_the_declared_fields_in_order() -> None:
    t = table(Demo, Other)
    assert [p.name for p in t] == ['gain', 'mode', 'demo_limit', 'count', 'enabled']
    assert t[0] == Param('gain', 2.0, 'a live gain [-]', (0.0, 10.0), live=True)
    assert t[1].choices == ('fast', 'careful') and not t[1].live
    assert defaults(t) == {'gain': 2.0, 'mode': 'fast', 'demo_limit': math.inf, 'count': 3,
                           'enabled': True}
    with pytest.raises(ValueError, match='declared twice'):
        table(Demo, Demo)


def test_a_default_outside_its_range_is_refused_when_the_table_is_built() -> None:
    @dataclass(frozen=True)
    class Bad:
        x: float = param(11.0, 'x', (0.0, 10.0))
    with pytest.raises(ValueError, match='parameter x: default 11.0 is outside'):
        table(Bad)


def test_the_config_checks_its_values_against_the_same_entries() -> None:
    assert Demo(gain=10.0).gain == 10.0
    with pytest.raises(ValueError, match=r'parameter gain: 11.0 is outside \[0, 10\]'):
        Demo(gain=11.0)
    with pytest.raises(ValueError, match='parameter gain'):
        Demo(gain=math.nan)
    with pytest.raises(ValueError, match="parameter mode: 'slow' is not one of"):
        Demo(mode='slow')
    with pytest.raises(ValueError, match='parameter demo_limit'):      # the parameter's name
        Demo(limit=-1.0)


def test_a_config_is_built_from_values_by_parameter_name() -> None:
    d = from_values(Demo, {'gain': 4.0, 'demo_limit': 1.0, 'unrelated': 'x'}, pair=(3, 4))
    assert d == Demo(gain=4.0, mode='fast', limit=1.0, pair=(3, 4))
    assert from_values(Demo, {}) == Demo()
    assert from_values(Demo, {'gain': 4.0}, gain=5.0).gain == 5.0     # explicit wins
    with pytest.raises(ValueError, match='parameter gain'):
        from_values(Demo, {'gain': -1.0})


def test_values_are_typed_as_their_default() -> None:
    p = by_name(table(Demo, Other))
    assert coerce(p['gain'], 3) == 3.0 and isinstance(coerce(p['gain'], 3), float)
    assert coerce(p['count'], 4) == 4 and coerce(p['enabled'], False) is False
    for name, value in (('gain', 'high'), ('gain', True), ('count', 2.5), ('count', True),
                        ('enabled', 1), ('mode', 3)):
        with pytest.raises(ValueError, match=f'parameter {name}: expected'):
            coerce(p[name], value)


def test_markdown_renders_one_row_per_parameter() -> None:
    text = markdown(table(Demo, Other))
    lines = text.splitlines()
    assert lines[0] == '| name | default | range/choices | live | description |'
    assert lines[1] == '|---|---|---|---|---|'
    assert lines[2:] == [
        '| `gain` | `2` | [0, 10] | yes | a live gain [-] |',
        '| `mode` | `"fast"` | fast, careful | no | how to run |',
        '| `demo_limit` | `.inf` | [0, .inf] | no | no limit \\| by default [m] |',
        '| `count` | `3` | [1, 7] | no | how many [-] |',
        '| `enabled` | `true` |  | yes | on or off |',
    ]
    assert text.endswith('|\n')

"""A node's parameters as one table, ROS-free: name, default, description, range, allowed
values and whether the parameter may change while the node runs.

Each parameter is declared once, with :func:`param`, as a field of the config dataclass
that uses it (``szn_planner.mpc.config.MpcConfig``, the tracker's ``TrackerConfig``, the
low level's ``FallConfig``, ...; what only a node reads sits on a small dataclass next to
its core). A node's table is :func:`table` of those dataclasses
(``szn_planner.pipeline.MPC_PARAMETERS``, ...); the dataclasses check their own values
against the same entries (:func:`validate` in their ``__post_init__``), and
:func:`from_values` builds one from a node's parameter values where the parameter and
field names agree (the few values a config derives from several parameters are passed
explicitly). :mod:`szn_util.node_parameters` declares a table on an rclpy node with
ranges and read-only flags in the descriptors (what ``ros2 param describe`` shows and
``ros2 param set`` is checked against); the benchmark and the tests read the same
defaults with :func:`defaults`, and :func:`markdown` renders a table for a README. A
parameter is live only where the node can take a new value at its next step without
rebuilding what depends on the others (a weight, a distance, a gate); the rest (the mode,
files, frames, array sizes) are read only after start.
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from functools import lru_cache
from typing import Any, Iterable, TypeVar

T = TypeVar('T')


@dataclass(frozen=True)
class Param:
    """One declared parameter.

    ``range``: (low, high), inclusive, for a float or an integer parameter (low or high
    may be +-inf); ``choices``: the allowed values of a string parameter; ``live``: a
    change at run time is validated and applied at the node's next step (else the
    parameter is read only once the node runs)."""

    name: str
    default: Any
    description: str
    range: tuple | None = None
    choices: tuple[str, ...] | None = None
    live: bool = False

    def __post_init__(self) -> None:
        if self.range is not None:
            low, high = self.range
            if not low <= high:
                raise ValueError(f'parameter {self.name}: range {self.range} is empty')
            if isinstance(self.default, (int, float)) and not isinstance(self.default, bool):
                if problem := self.problem(self.default):
                    raise ValueError(f'parameter {self.name}: default {problem}')
        if self.choices is not None and self.default not in self.choices:
            raise ValueError(f'parameter {self.name}: default {self.default!r} is not one '
                             f'of {self.choices}')

    def problem(self, value: Any) -> str:
        """Why ``value`` is not acceptable for this parameter ('' when it is): a value
        outside the range, a NaN, a string that is not one of the choices. Types are
        checked by rclpy."""
        if self.range is not None and isinstance(value, (int, float)) \
                and not isinstance(value, bool):
            low, high = self.range
            if math.isnan(value) or not low <= value <= high:
                return f'{value!r} is outside [{low:g}, {high:g}]'
        if self.choices is not None and value not in self.choices:
            return f'{value!r} is not one of: {", ".join(map(str, self.choices))}'
        return ''


def defaults(table: Iterable[Param]) -> dict[str, Any]:
    """{name: default} of a parameter table."""
    return {p.name: p.default for p in table}


def by_name(table: Iterable[Param]) -> dict[str, Param]:
    """{name: Param} of a table; a name given twice is a ValueError."""
    out: dict[str, Param] = {}
    for p in table:
        if p.name in out:
            raise ValueError(f'parameter {p.name} is declared twice')
        out[p.name] = p
    return out


def check(table: Iterable[Param], values: dict[str, Any]) -> None:
    """ValueError (one line naming the parameter) if a value breaks its table entry."""
    for name, p in by_name(table).items():
        if name in values and (problem := p.problem(values[name])):
            raise ValueError(f'parameter {name}: {problem}')


def coerce(p: Param, value: Any) -> Any:
    """``value`` as the type of ``p``'s default (an integer is taken for a float; what a
    parameter file or a ``--set`` option gives); ValueError (one line naming the
    parameter) for another type. Range and choices are :meth:`Param.problem`'s."""
    kind = type(p.default)
    if kind is float and isinstance(value, int) and not isinstance(value, bool):
        return float(value)
    if type(value) is not kind:
        raise ValueError(f'parameter {p.name}: expected {kind.__name__}, not {value!r}')
    return value


# Where param() keeps a field's entry in the field's metadata.
_KEY = 'szn_util.parameters'


@dataclass(frozen=True)
class _Entry:
    description: str
    range: tuple | None
    choices: tuple[str, ...] | None
    live: bool
    name: str | None


def param(default: Any, description: str, range: tuple | None = None,
          choices: tuple[str, ...] | None = None, live: bool = False,
          name: str | None = None) -> Any:
    """A dataclass field that is also a node parameter: ``dataclasses.field(default=...)``
    with the entry's description, range, choices and live flag in its metadata (see
    :class:`Param`); ``name``: the parameter's name where it is not the field's (a
    ``fall_`` prefix, say)."""
    return dataclasses.field(default=default, metadata={
        _KEY: _Entry(description, range, choices, live, name)})


@lru_cache(maxsize=None)
def declared(cls: type) -> tuple[tuple[str, Param], ...]:
    """(field name, Param) of the fields of the dataclass ``cls`` declared with
    :func:`param`, in field order (each Param checks its default against its range and
    choices)."""
    out = []
    for f in dataclasses.fields(cls):
        entry = f.metadata.get(_KEY)
        if entry is not None:
            out.append((f.name, Param(entry.name or f.name, f.default, entry.description,
                                      entry.range, entry.choices, entry.live)))
    return tuple(out)


def table(*classes: type) -> tuple[Param, ...]:
    """The parameter table of dataclasses: their :func:`param` fields, class by class in
    field order; a name declared twice is a ValueError."""
    out = tuple(p for cls in classes for _, p in declared(cls))
    by_name(out)
    return out


def validate(config: Any) -> None:
    """ValueError (one line naming the parameter) if a :func:`param` field of the
    dataclass instance ``config`` breaks its entry; for ``__post_init__``."""
    for field_name, p in declared(type(config)):
        if problem := p.problem(getattr(config, field_name)):
            raise ValueError(f'parameter {p.name}: {problem}')


def from_values(cls: type[T], values: dict[str, Any], **others: Any) -> T:
    """``cls`` built from parameter values: each :func:`param` field takes the value of
    its parameter (its default where ``values`` has none); ``others``: the remaining
    fields and any derived value, which win over ``values``."""
    kwargs = {f: values[p.name] for f, p in declared(cls) if p.name in values}
    return cls(**{**kwargs, **others})


def _cell(value: Any) -> str:
    """A default or a bound as a Markdown table shows it (YAML's spelling)."""
    if isinstance(value, bool):
        return 'true' if value else 'false'
    if isinstance(value, str):
        return f'"{value}"'
    if isinstance(value, float):
        return '.inf' if value == math.inf else '-.inf' if value == -math.inf else f'{value:g}'
    return str(value)


def markdown(params: Iterable[Param]) -> str:
    """A parameter table as a Markdown table: name | default | range/choices | live |
    description ('|' in a description escaped)."""
    rows = ['| name | default | range/choices | live | description |',
            '|---|---|---|---|---|']
    for p in params:
        if p.range is not None:
            allowed = f'[{_cell(p.range[0])}, {_cell(p.range[1])}]'
        elif p.choices is not None:
            allowed = ', '.join(p.choices)
        else:
            allowed = ''
        cells = (f'`{p.name}`', f'`{_cell(p.default)}`', allowed, 'yes' if p.live else 'no',
                 p.description.replace('|', '\\|'))
        rows.append('| ' + ' | '.join(cells) + ' |')
    return '\n'.join(rows) + '\n'

"""A node's parameters as one table, ROS-free: name, default, description, range, allowed
values and whether the parameter may change while the node runs.

Each node keeps one table next to its core (``szn_planner.pipeline.MPC_PARAMETERS``, the
tracker's, the low level's, ...). :mod:`szn_util.node_parameters` declares a table on an
rclpy node with ranges and read-only flags in the descriptors (what ``ros2 param
describe`` shows and ``ros2 param set`` is checked against); the benchmark and the tests
read the same defaults with :func:`defaults`. A parameter is live only where the node
can take a new value at its next step without rebuilding what depends on the others (a
weight, a distance, a gate); the rest (the mode, files, frames, array sizes) are read
only after start.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Iterable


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

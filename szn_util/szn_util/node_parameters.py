"""A parameter table (:mod:`szn_util.parameters`) on an rclpy node.

:class:`NodeParameters` declares every entry with its description, range (a
``FloatingPointRange`` / ``IntegerRange``), allowed values (``additional_constraints``)
and ``read_only`` for the entries that are not live, so ``ros2 param describe`` shows
them and rclpy itself refuses a wrong type, an out-of-range value or a change of a
read-only parameter with its reason. A change of a live parameter is checked once more
against the table and then against the node's own ``build`` function (the one that made
its core's config at start: cross-parameter rules, e.g. a stop age above the stale age);
a refusal carries the reason back to ``ros2 param set``. An accepted change is held until
the node takes it (:meth:`NodeParameters.take`) at its next step, so no solve or update
ever runs half on old and half on new values.

Out-of-range or wrong-type values at start (``-p``, a parameter file) raise rclpy's
exceptions, and ``build`` raises ValueError: :func:`szn_util.node_main.spin_node` turns
each into one FATAL line and exit code 2.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Generic, Iterable, TypeVar

from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor, \
    SetParametersResult
from rclpy.node import Node

from .parameters import by_name, check, Param

T = TypeVar('T')
INT64_MAX = 2 ** 63 - 1


def descriptor(p: Param) -> ParameterDescriptor:
    """The rclpy descriptor of a table entry."""
    d = ParameterDescriptor(description=p.description, read_only=not p.live)
    if p.range is not None and isinstance(p.default, float):
        d.floating_point_range = [FloatingPointRange(
            from_value=float(p.range[0]), to_value=float(p.range[1]), step=0.0)]
    elif p.range is not None and isinstance(p.default, int) \
            and not isinstance(p.default, bool):
        low, high = (max(-INT64_MAX, int(max(p.range[0], -INT64_MAX))),
                     min(INT64_MAX, int(min(p.range[1], INT64_MAX))))
        d.integer_range = [IntegerRange(from_value=low, to_value=high, step=1)]
    if p.choices is not None:
        d.additional_constraints = 'one of: ' + ', '.join(map(str, p.choices))
    return d


@dataclass(frozen=True)
class Change(Generic[T]):
    """Accepted live changes not yet taken by the node: the rebuilt config and the names
    of the parameters that changed since the node last took one."""

    built: T
    names: frozenset[str]
    values: dict[str, Any]


class NodeParameters(Generic[T]):
    """The table's parameters on ``node``: :attr:`values` ({name: value}) and
    :attr:`built` (``build(values)``, the node's typed config) as of the node's last
    step; live changes wait in :meth:`take`."""

    def __init__(self, node: Node, table: Iterable[Param],
                 build: Callable[[dict[str, Any]], T] | None = None) -> None:
        self._node = node
        self._table = by_name(table)
        self._build: Callable[[dict[str, Any]], Any] = build or (lambda values: values)
        self.values: dict[str, Any] = {
            p.name: node.declare_parameter(p.name, p.default, descriptor(p)).value
            for p in self._table.values()}
        check(self._table.values(), self.values)       # choices: rclpy cannot check them
        self.built: T = self._build(dict(self.values))
        self._accepted = dict(self.values)     # the values after every accepted change
        self._pending: Change[T] | None = None
        node.add_on_set_parameters_callback(self._on_set)

    def __getitem__(self, name: str) -> Any:
        return self.values[name]

    @property
    def pending(self) -> bool:
        """Whether an accepted change waits for the node's next step."""
        return self._pending is not None

    def take(self) -> Change[T] | None:
        """The accepted changes since the last call (None: none); the node calls this at
        the start of its step and applies ``built``."""
        change, self._pending = self._pending, None
        if change is not None:
            self.values, self.built = dict(change.values), change.built
        return change

    def _on_set(self, parameters) -> SetParametersResult:
        new = dict(self._accepted)
        names = []
        for prm in parameters:
            spec = self._table.get(prm.name)
            if spec is None:               # rclpy's own (use_sim_time), qos overrides
                continue
            if problem := spec.problem(prm.value):
                return SetParametersResult(successful=False, reason=f'{prm.name}: {problem}')
            new[prm.name] = prm.value
            names.append(prm.name)
        if not names:
            return SetParametersResult(successful=True)
        try:
            built = self._build(dict(new))
        except (ValueError, TypeError) as exc:
            reason = ' '.join(str(exc).split()) or type(exc).__name__
            return SetParametersResult(successful=False, reason=reason)
        self._accepted = new
        before = self._pending.names if self._pending is not None else frozenset()
        self._pending = Change(built, before | frozenset(names), dict(new))
        self._node.get_logger().info(
            'parameter change accepted, applied at the next step: '
            + ', '.join(f'{n} = {new[n]!r}' for n in names))
        return SetParametersResult(successful=True)

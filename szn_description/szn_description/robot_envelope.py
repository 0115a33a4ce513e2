"""The robot envelope: the step commands the robot was measured to walk (ROS-free, no
MuJoCo). It is part of the robot's description: the planner plans inside it and the low
level holds every command to it, both from this one file and this one clamp.

A :class:`RobotEnvelope` bounds the step-to-step LIP quantities of ``szn_planner.lip`` (SI
units; the LIP of H = ``com_height``, T = ``step_duration``): the touchdown velocity along
the heading v, the CoM step dx = k (v_q + v_{q+1}), the stance foot ahead of the CoM at
touchdown u_f, the speed change |v_{q+1} - v_q| and heading change |dtheta| per step, the
side step's lateral velocity |vl| beyond the periodic sway, its step |dy| = k |vl_q +
vl_{q+1}| and its change |vl_{q+1} - vl_q| per step; |vl| may fall toward rest faster than
it rises or reverses (``lateral_stop_change``, :func:`change_window`: a biped stops its
sideways motion in fewer steps than it builds it up). The heading change itself may
change by at most ``heading_change_change`` from one step to the next (a turn reversed at
the top speed while side-stepping tips the MuJoCo robot over: a turn to the other side
passes through a straight step). The side step may be wider when the
robot walks slowly (a box is too coarse: at the top speed with turns it side-steps less
than standing): up to ``lateral_slow_velocity`` (step ``lateral_slow_step``) at speeds
|v| <= ``lateral_slow_speed``, falling linearly in |v| to ``lateral_velocity``
(``lateral_step``) at the top speed max |sagittal_velocity|
(:meth:`RobotEnvelope.lateral_bounds`); ``lateral_velocity`` and ``lateral_step`` hold at
every speed, so a reader that knows only them stays inside the measured envelope.
``szn walk-test --envelope OUT.yaml`` measures one (``szn_bench.walking.envelope_search``);
the planner keeps its commands inside it (``szn_planner.lip.LipParams.from_envelope``) and
holds each with :meth:`RobotEnvelope.clamp`, the very clamp the ``lowlevel_controller``'s
guard applies to every command it receives.

Files are YAML, read with ``yaml.safe_load`` only and at most :data:`MAX_FILE_BYTES`;
every problem is a one-line ``ValueError`` naming the file and the field.
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path
from typing import Any

import yaml

MAX_FILE_BYTES = 1 << 20          # an envelope file is a few kB; refuse anything near 1 MiB
PACKAGE = 'szn_description'
SHIPPED = 'config/robot_envelope.yaml'
PAIRS = ('sagittal_velocity', 'sagittal_step', 'sagittal_foot')
# bounds on magnitudes: >= 0; the change bounds may be .inf (no bound, as in the paper)
MAGNITUDES = ('velocity_change', 'heading_change', 'lateral_velocity', 'lateral_step',
              'lateral_velocity_change', 'lateral_stop_change', 'lateral_slow_speed',
              'lateral_slow_velocity', 'lateral_slow_step', 'heading_change_change')
OPTIONAL = ('lateral_stop_change', 'heading_change_change', 'lateral_slow_speed',
            'lateral_slow_velocity', 'lateral_slow_step', 'measured', 'source')
UNBOUNDED_OK = ('velocity_change', 'lateral_velocity_change',
                'heading_change_change')


@dataclass(frozen=True)
class RobotEnvelope:
    """What the robot walks within its tracking targets and without a fall (SI units)."""

    name: str
    step_duration: float                       # T [s]
    com_height: float                          # H [m]
    sagittal_velocity: tuple[float, float]     # v at a touchdown [m/s]
    sagittal_step: tuple[float, float]         # dx per step [m]
    sagittal_foot: tuple[float, float]         # u_f: stance foot ahead of the CoM [m]
    velocity_change: float                     # |v_{q+1} - v_q| per step [m/s]
    heading_change: float                      # |dtheta| per step [rad]
    lateral_velocity: float                    # |vl| beyond the sway [m/s]
    lateral_step: float                        # |dy| per step [m]
    lateral_velocity_change: float             # |vl_{q+1} - vl_q| per step [m/s]
    # how far |vl| may fall toward 0 in one step [m/s] (at most to 0; below
    # lateral_velocity_change it is lateral_velocity_change: see lateral_stop_bound)
    lateral_stop_change: float = 0.0
    # the wider side step of slow walking (0: none; see the module docstring)
    lateral_slow_speed: float = 0.0            # |v| up to which it holds [m/s]
    lateral_slow_velocity: float = 0.0         # |vl| bound there [m/s]
    lateral_slow_step: float = 0.0             # |dy| bound there [m]
    # |dtheta_{q+1} - dtheta_q| per step [rad] (.inf: none; at least heading_change, so
    # that the braking branch's straight stop may follow any turn)
    heading_change_change: float = math.inf
    # the walk-test rows behind it: condition, commands, metrics, pass
    measured: dict = field(default_factory=dict, compare=False, hash=False)
    source: str = ''                           # the command that produced it

    def __post_init__(self) -> None:
        _validate(self)

    @property
    def lateral(self) -> bool:
        """Whether the envelope allows side steps at all."""
        return (max(self.lateral_velocity, self.lateral_slow_velocity) > 0.0
                and max(self.lateral_step, self.lateral_slow_step) > 0.0)

    @property
    def lateral_slope(self) -> float:
        """How fast the |vl| bound falls with |v| between ``lateral_slow_speed`` and the
        top speed [-] (0: a box)."""
        wide = self.lateral_slow_velocity - self.lateral_velocity
        if wide <= 0.0:
            return 0.0
        return wide / (self.top_speed - self.lateral_slow_speed)

    @property
    def lateral_stop_bound(self) -> float:
        """How far |vl| may fall toward rest in one step [m/s]: ``lateral_stop_change``,
        never less than the change bound."""
        return max(self.lateral_stop_change, self.lateral_velocity_change)

    @property
    def turn_change_bound(self) -> float:
        """How far the heading change may move from one step to the next [rad]: from one
        turn bound to the other (2 ``heading_change``) unless ``heading_change_change``
        is lower."""
        return min(self.heading_change_change, 2.0 * self.heading_change)

    @property
    def top_speed(self) -> float:
        """max |v| of the speed range [m/s]."""
        return max(abs(self.sagittal_velocity[0]), abs(self.sagittal_velocity[1]))

    def lateral_bounds(self, sagittal_velocity: float) -> tuple[float, float]:
        """(|vl| bound [m/s], |dy| bound [m]) for a step that ends at the sagittal
        velocity ``sagittal_velocity``: the slow side step, falling linearly in |v| to the
        box's at the top speed (concave in v: a convex set of (v, vl), linear rows for a
        QP)."""
        slope = self.lateral_slope
        if slope == 0.0:
            return self.lateral_velocity, self.lateral_step
        share = min(max((self.top_speed - abs(sagittal_velocity))
                        / (self.top_speed - self.lateral_slow_speed), 0.0), 1.0)
        return (self.lateral_velocity + share * (self.lateral_slow_velocity
                                                 - self.lateral_velocity),
                self.lateral_step + share * max(self.lateral_slow_step - self.lateral_step,
                                                0.0))

    def clamp(self, sagittal_velocity: float, heading_change: float,
              lateral_velocity: float, last_sagittal: float | None = None,
              last_lateral: float | None = None, last_heading: float | None = None
              ) -> tuple[tuple[float, float, float], list[str]]:
        """A step command held to the envelope: ((v, dtheta, vl), what was clamped).

        The speed change, lateral-velocity change and heading change's change are taken
        against the last latched command (``last_*``; None: none yet, only the absolute
        bounds apply). Non-finite values are the caller's to refuse: they raise
        ValueError here."""
        values = (sagittal_velocity, heading_change, lateral_velocity)
        if not all(math.isfinite(v) for v in values):
            raise ValueError(f'step command is not finite: {values}')
        notes: list[str] = []
        v = _clip(sagittal_velocity, *self.sagittal_velocity, 'v', notes)
        if last_sagittal is not None and math.isfinite(self.velocity_change):
            v = _clip(v, last_sagittal - self.velocity_change,
                      last_sagittal + self.velocity_change, 'v change', notes)
            # the change bound never pushes v out of the speed range (the last command may
            # lie outside it, e.g. after the envelope was changed): the range wins
            v = min(max(v, self.sagittal_velocity[0]), self.sagittal_velocity[1])
        dtheta = _clip(heading_change, -self.heading_change, self.heading_change, 'dtheta',
                       notes)
        turn = self.turn_change_bound
        if last_heading is not None and turn < 2.0 * self.heading_change:
            dtheta = _clip(dtheta, last_heading - turn, last_heading + turn,
                           'dtheta change', notes)
            dtheta = min(max(dtheta, -self.heading_change), self.heading_change)
        # the side step's bound at the speed this step ends with (held above)
        vb = self.lateral_bounds(v)[0]
        vl = _clip(lateral_velocity, -vb, vb, 'vl', notes)
        if last_lateral is not None and math.isfinite(self.lateral_velocity_change):
            vl = _clip(vl, *change_window(last_lateral, self.lateral_velocity_change,
                                          self.lateral_stop_bound), 'vl change', notes)
            vl = min(max(vl, -vb), vb)
        return (v, dtheta, vl), notes

    # -- files ------------------------------------------------------------------------
    def to_dict(self) -> dict:
        """Plain YAML-safe mapping (tuples as lists)."""
        out = asdict(self)
        for name in PAIRS:
            out[name] = [float(x) for x in out[name]]
        if math.isinf(self.heading_change_change):
            del out['heading_change_change']        # optional: absent is no bound
        return out

    def save(self, path: str | Path) -> Path:
        """Write the envelope as YAML; returns the path."""
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        text = ('# Robot envelope (szn_description.robot_envelope.RobotEnvelope), SI units; '
                'produced by the command in "source".\n'
                + yaml.safe_dump(self.to_dict(), sort_keys=False, width=100))
        path.write_text(text)
        return path

    @classmethod
    def from_dict(cls, doc: Any, where: str = 'envelope') -> 'RobotEnvelope':
        """Build from a mapping (as ``yaml.safe_load`` gives it); one-line ValueErrors."""
        if not isinstance(doc, dict):
            raise ValueError(f'{where}: expected a mapping of envelope fields, got '
                             f'{type(doc).__name__}')
        names = [f.name for f in fields(cls)]
        unknown = sorted(set(map(str, doc)) - set(names))
        if unknown:
            raise ValueError(f'{where}: unknown field(s) {", ".join(unknown)}')
        required = [n for n in names if n not in OPTIONAL]
        missing = [n for n in required if n not in doc]
        if missing:
            raise ValueError(f'{where}: missing field(s) {", ".join(missing)}')
        kw: dict[str, Any] = {}
        for name in names:
            if name not in doc:
                continue
            value = doc[name]
            if name in PAIRS:
                if (not isinstance(value, (list, tuple)) or len(value) != 2
                        or not all(_is_number(x) for x in value)):
                    raise ValueError(f'{where}: field {name} must be a [low, high] pair of '
                                     f'numbers, got {value!r}')
                value = (float(value[0]), float(value[1]))
            elif name in ('name', 'source'):
                if not isinstance(value, str):
                    raise ValueError(f'{where}: field {name} must be a string')
            elif name == 'measured':
                if not isinstance(value, dict):
                    raise ValueError(f'{where}: field measured must be a mapping')
            else:
                if not _is_number(value):
                    raise ValueError(f'{where}: field {name} must be a number, got '
                                     f'{value!r}')
                value = float(value)
            kw[name] = value
        try:
            return cls(**kw)
        except ValueError as exc:
            raise ValueError(f'{where}: {exc}') from None

    @classmethod
    def load(cls, path: str | Path) -> 'RobotEnvelope':
        """Read an envelope YAML file (safe_load only, size-capped)."""
        path = Path(path)
        try:
            size = path.stat().st_size
        except OSError as exc:
            raise ValueError(f'{path}: cannot read the envelope file ({exc.strerror})') from None
        if size > MAX_FILE_BYTES:
            raise ValueError(f'{path}: {size} bytes, more than an envelope file may hold '
                             f'({MAX_FILE_BYTES})')
        try:
            doc = yaml.safe_load(path.read_text())
        except (yaml.YAMLError, UnicodeDecodeError) as exc:
            first = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
            raise ValueError(f'{path}: not valid YAML ({first})') from None
        return cls.from_dict(doc, str(path))


def change_window(last, change: float, stop: float | None = None, xp=None):
    """(lo, hi) of a velocity one step after ``last`` [m/s]: within ``change`` of it, and
    toward 0 by up to ``stop`` (>= change; None: ``change``) but no further than 0, so a
    reversal is still bound by ``change``. On floats, or on arrays with ``xp`` = numpy."""
    if stop is None or not stop > change:
        return last - change, last + change
    if xp is None:
        lo = min(last - change, max(last - stop, 0.0)) if last >= 0.0 else last - change
        hi = max(last + change, min(last + stop, 0.0)) if last <= 0.0 else last + change
        return lo, hi
    return (xp.where(last >= 0.0, xp.minimum(last - change, xp.maximum(last - stop, 0.0)),
                     last - change),
            xp.where(last <= 0.0, xp.maximum(last + change, xp.minimum(last + stop, 0.0)),
                     last + change))


def _is_number(x: Any) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)


NOTE_TOLERANCE = 1e-6   # a value this close to a bound is held to it without a warning


def _clip(value: float, lo: float, hi: float, what: str, notes: list[str]) -> float:
    clipped = min(max(value, lo), hi)
    # a planner at a bound computes it in its own floats: a last-digit excess is no news
    if abs(clipped - value) > NOTE_TOLERANCE:
        notes.append(f'{what} {value:.3f} -> {clipped:.3f}')
    return clipped


def _validate(env: RobotEnvelope) -> None:
    """One-line ValueErrors with the field name (the dataclass is frozen: checked once)."""
    if not isinstance(env.name, str) or not env.name:
        raise ValueError('field name must be a non-empty string')
    for name in ('step_duration', 'com_height'):
        value = getattr(env, name)
        if not _is_number(value) or not math.isfinite(value) or value <= 0:
            raise ValueError(f'field {name} must be finite and > 0, got {value!r}')
    for name in PAIRS:
        pair = getattr(env, name)
        if (not isinstance(pair, tuple) or len(pair) != 2
                or not all(_is_number(x) and math.isfinite(x) for x in pair)):
            raise ValueError(f'field {name} must be a finite (low, high) pair, got {pair!r}')
        if pair[0] > pair[1]:
            raise ValueError(f'field {name}: low {pair[0]} above high {pair[1]}')
    for name in MAGNITUDES:
        value = getattr(env, name)
        if not _is_number(value) or math.isnan(value):
            raise ValueError(f'field {name} must be a number, got {value!r}')
        if value < 0:
            raise ValueError(f'field {name} is a bound on a magnitude: must be >= 0, '
                             f'got {value}')
        if math.isinf(value) and name not in UNBOUNDED_OK:
            raise ValueError(f'field {name} must be finite, got {value}')
    if env.lateral_slow_velocity > env.lateral_velocity:
        if not env.lateral_slow_speed < env.top_speed:
            raise ValueError(f'field lateral_slow_speed ({env.lateral_slow_speed}) must be '
                             f'below the top speed {env.top_speed}')
        if env.lateral_slow_step < env.lateral_step:
            raise ValueError(f'field lateral_slow_step ({env.lateral_slow_step}) must be at '
                             f'least lateral_step ({env.lateral_step})')
    if env.heading_change_change < env.heading_change:
        raise ValueError(f'field heading_change_change ({env.heading_change_change}) must be '
                         f'at least heading_change ({env.heading_change}): the braking '
                         'branch walks straight after any turn')
    if not isinstance(env.measured, dict):
        raise ValueError('field measured must be a mapping')
    if not isinstance(env.source, str):
        raise ValueError('field source must be a string')


# The SZN-MPC paper's parameter table: no side steps, no speed-change bound.
PAPER = RobotEnvelope(
    name='paper', step_duration=0.4, com_height=0.95,
    sagittal_velocity=(-0.1, 1.0), sagittal_step=(-0.2, 0.2), sagittal_foot=(-0.1, 0.4),
    velocity_change=math.inf, heading_change=math.radians(15.0),
    lateral_velocity=0.0, lateral_step=0.0, lateral_velocity_change=0.0,
    source="the SZN-MPC paper's parameter table")


def shipped_path(relative: str = SHIPPED) -> Path:
    """A file this package ships (default: ``robot_envelope.yaml``): the installed share
    folder's, else the one next to the sources (a source checkout)."""
    try:
        from ament_index_python.packages import (PackageNotFoundError,
                                                 get_package_share_directory)
        try:
            path = Path(get_package_share_directory(PACKAGE)) / relative
            if path.is_file():
                return path
        except PackageNotFoundError:
            pass
    except ImportError:           # no ROS in this environment: the source tree only
        pass
    return Path(__file__).resolve().parents[1] / relative


def resolve(name_or_path: str | Path) -> RobotEnvelope:
    """'envelope' (the shipped, measured file), 'paper' (:data:`PAPER`) or a YAML path."""
    text = str(name_or_path).strip()
    if text == 'paper':
        return PAPER
    if text == 'envelope':
        return RobotEnvelope.load(shipped_path())
    if not text:
        raise ValueError("robot envelope: empty name (use 'envelope', 'paper' or a path)")
    return RobotEnvelope.load(Path(text).expanduser())


__all__ = ['MAX_FILE_BYTES', 'PAPER', 'RobotEnvelope', 'change_window', 'resolve',
           'shipped_path']

"""Measure the robot envelope: what the MuJoCo robot walks within the walk test's tracking
targets and without a fall (``szn walk-test --envelope OUT.yaml``).

Each row is a short in-process walk (``benchmark.simulate``) of one command schedule:

- ``speed``: a steady speed (reached by the walk test's 0.2 m/s-per-step ramp), forward up
  the ladder :data:`FORWARD` and backward down :data:`BACKWARD` until the first miss;
- ``turn``: a steady heading change per step, both signs: up :data:`TURNS` at 0.4 m/s and
  checked standing; then down the speeds from the straight-line top speed until one turns
  the paper's 15 degrees per step (:data:`TURN_FLOOR`) both ways: that is v_max (speed and
  turn trade off in a box, and a planner that cannot turn at its top speed is no use), and
  the heading bound is what v_max turns;
- ``side``: a steady side step d per step (vl = d / (2 k)), both signs, up
  :data:`SIDE_STEPS` at 0.4 m/s and checked standing;
- ``combo``: the corners: v_max with the side step, and the side step while turning (at
  0.4 m/s and at v_max; the side step both ways). A corner that misses shrinks the side
  step one notch until they all pass; then the fastest backward speed must turn and
  side-step as much (else it moves one rung toward 0);
- ``speed_change``: steady walking that jumps by dv in one step, back, and again (0 <-> dv,
  v_max - dv <-> v_max and v_min <-> v_min + dv);
- ``side_change``: the side step's vl jumps by dvl in one step (between d_max - 2 k dvl and
  d_max; beyond vl_max that is a reversal), back and again, standing and while turning
  both ways at 0.4 m/s and at v_max.

A row passes when every walk-test target that describes the robot passes (falls, v rms,
heading error, step duration, spacing, lateral error, torque saturation; the tick time and
real-time factor measure the machine, not the robot; the lateral error against the LIP
with the start velocity turned into the step's frame, ``lateral_error_rms_lip``) and, for
the rows with jumps, the
errors over the SETTLE_STEPS touchdowns after each jump (the ones the settled metrics leave
out; the planner's model assumes each step reaches its command) stay within the same rms
targets.

The envelope's ranges are the LIP quantities of the commands of the passing rows inside
it: dx = k (v_q + v_{q+1}), u_f = (ch v_q - v_{q+1}) / (omega sh), dy = k (vl_q + vl_{q+1});
the measured values (CoM and feet) are kept per row in ``measured``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np

from szn_lowlevel import alip
from szn_bench.parallel import Lookahead
from szn_bench.walking.walk_test import (RAMP, SETTLE_STEPS, TARGETS, TURN_START, check,
                                         lateral_gain, metrics, simulate)
from szn_lowlevel.controller import StepCommand
from szn_description.robot_envelope import RobotEnvelope

STEPS = 30                        # steps per row (the ramp to 1.4 m/s takes 7)
JUMP_AT = 10                      # first jump of a *_change row [step]
HOLD = 6                          # steps between jumps [-]
FORWARD = (0.0, 0.5, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6, 1.8, 2.0)    # [m/s], ascending
BACKWARD = (-0.1, -0.2, -0.3, -0.4, -0.5, -0.6, -0.8, -1.0)          # [m/s], descending
SPEED_LADDER = tuple(round(2.0 - 0.1 * i, 1) for i in range(17))     # 2.0 .. 0.4, descending
SPEED_CHANGES = (0.1, 0.15, 0.2, 0.25, 0.3, 0.4, 0.5, 0.6, 0.8)      # [m/s per step]
TURN_SPEEDS = (0.0, 0.4)          # the last is the hardest (ladder there) [m/s]
TURNS = (0.1, 0.15, 0.2, 0.26, 0.3, 0.35, 0.4, 0.5)                  # [rad per step]
TURN_FLOOR = 0.26                 # the paper's 15 degrees per step (a rung of TURNS) [rad]
SIDE_SPEEDS = (0.0, 0.4)          # the last is the hardest (ladder there) [m/s]
SIDE_STEPS = (0.05, 0.1, 0.15, 0.2, 0.25, 0.3)                       # [m per step]
SIDE_CHANGES = (0.1, 0.2, 0.3, 0.4, 0.6, 0.8, 1.0, 1.2)              # [m/s per step]
# the metrics that describe the robot (not the machine running the simulation)
ROBOT_TARGETS = tuple(k for k in TARGETS if k not in ('tick_median_ms', 'real_time_factor'))
# the lateral displacement is judged against the LIP with the step's start velocity turned
# into the step's frame: the robot's tracking, not the k v sin(dtheta) per step that a
# step map without that turn leaves out (it alone exceeds 0.03 m above 0.65 m/s at 0.26 rad)
JUDGED = {'lateral_error_rms': 'lateral_error_rms_lip'}
KEPT = ('falls', 'velocity_rms', 'heading_error_max', 'step_duration_error_max',
        'spacing_error_max', 'spacing_min', 'lateral_error_rms', 'lateral_error_rms_lip',
        'lateral_step_mean', 'saturation_fraction')


@dataclass(frozen=True)
class Case:
    """One envelope row: a command schedule (SI units)."""

    name: str
    kind: str
    velocity: float                       # steady (or jump-target) v [m/s]
    heading_change: float = 0.0           # per step from TURN_START [rad]
    lateral_step: float = 0.0             # steady (or jump-target) d per step [m]
    velocity_other: float | None = None   # speed_change: v before / between the jumps
    lateral_other: float | None = None    # side_change: d before / between the jumps
    steps: int = STEPS

    @property
    def jumps(self) -> bool:
        """Whether the schedule has step changes after the start."""
        return self.velocity_other is not None or self.lateral_other is not None

    def _jumped(self, k: int) -> bool:
        return k >= JUMP_AT and ((k - JUMP_AT) // HOLD) % 2 == 0

    def command(self, k: int) -> StepCommand:
        """The command of step k: ramps at the start, one-step jumps after JUMP_AT."""
        v, d = self.velocity, self.lateral_step
        if self.velocity_other is not None and not self._jumped(k):
            v = self.velocity_other
        if self.lateral_other is not None and not self._jumped(k):
            d = self.lateral_other
        vl = d / (2.0 * lateral_gain())
        if k < JUMP_AT or not self.jumps:     # the walk test's start ramp
            v = math.copysign(min(abs(v), RAMP * (k + 1)), v)
            vl = math.copysign(min(abs(vl), RAMP * (k + 1)), vl)
        return StepCommand(v, self.heading_change if k >= TURN_START else 0.0, vl)

    def describe(self) -> dict:
        """The commands of this row, for the YAML."""
        out = {'v': self.velocity, 'dtheta': self.heading_change, 'side_step': self.lateral_step}
        if self.velocity_other is not None:
            out['v_other'] = self.velocity_other
        if self.lateral_other is not None:
            out['side_step_other'] = self.lateral_other
        return out


def _rms(x: np.ndarray) -> float:
    return float(np.sqrt(np.mean(x ** 2))) if x.size else float('nan')


def _span(x) -> list[float]:
    x = np.asarray(x, float)
    x = x[np.isfinite(x)]
    return [float(np.min(x)), float(np.max(x))] if x.size else [math.nan, math.nan]


def evaluate(case: Case, rec) -> dict:
    """One row: the walk-test metrics, the jump rows' transient errors, and the commanded
    (LIP) and measured dx, u_f and dy of every step."""
    m = metrics(rec)
    a = rec.arrays()
    row = {'condition': case.name, 'kind': case.kind, 'command': case.describe(),
           'metrics': {k: m[k] for k in KEPT}}
    failed = [k for k in ROBOT_TARGETS if not check(m[JUDGED.get(k, k)], *TARGETS[k])]
    n = len(rec.velocity)
    if case.jumps and n:
        # the touchdowns the walk test's settled metrics leave out after each jump
        k = np.arange(1, n + 1)
        after = (k > JUMP_AT) & (a['changed'] < SETTLE_STEPS)
        v_err = _rms((a['velocity'] - a['velocity_cmd'])[after])
        lat = (a['lateral_step'] - a['lateral_step_model_lip'])[after]
        lat_err = _rms(lat[np.isfinite(lat)])
        row['metrics']['jump_velocity_rms'] = v_err
        row['metrics']['jump_lateral_error_rms'] = lat_err
        if not check(v_err, *TARGETS['velocity_rms']):
            failed.append('jump_velocity_rms')
        if not check(lat_err, *TARGETS['lateral_error_rms']):
            failed.append('jump_lateral_error_rms')
    row['pass'] = not failed and not rec.fell
    row['failed'] = failed
    # per-step LIP quantities of the commands (touchdown i - 1 -> i) and measured ones
    T, H = 0.4, 0.95
    kk = alip.step_gain(T, H)
    vc, lc = a['velocity_cmd'], a['lateral_velocity_cmd']
    if n > 1:
        row['lip'] = {'dx': _span(kk * (vc[:-1] + vc[1:])),
                      'u_f': _span([alip.foot_offset(vc[i - 1], vc[i], T, H)
                                    for i in range(1, n)]),
                      'dy': _span(np.abs(kk * (lc[:-1] + lc[1:]))),
                      'v': _span(vc), 'vl': _span(np.abs(lc)),
                      'dv': float(np.max(np.abs(np.diff(vc)))),
                      'dvl': float(np.max(np.abs(np.diff(lc))))}
        com, feet = a['com'], a['foot']
        dx = [math.cos(feet[i - 1, 2]) * (com[i, 0] - com[i - 1, 0])
              + math.sin(feet[i - 1, 2]) * (com[i, 1] - com[i - 1, 1]) for i in range(1, n)]
        uf = [math.cos(feet[i, 2]) * (feet[i, 0] - com[i, 0])
              + math.sin(feet[i, 2]) * (feet[i, 1] - com[i, 1]) for i in range(n)]
        row['measured'] = {'dx': _span(dx), 'u_f': _span(uf),
                           'dy': _span(np.abs(a['lateral_step'])),
                           'v': _span(a['velocity']),
                           'vl': _span(np.abs(a['lateral_velocity']))}
    return row


def walk_row(case: Case, on_step: Callable[[int], None] | None = None) -> dict:
    """Walk one row in this process and :func:`evaluate` it (``on_step(k)`` after each
    step k); the work item the search runs, in this process or on its pool's workers."""
    return evaluate(case, simulate(case.name, case.command, case.steps, on_step=on_step))


class Search:
    """Runs the rows (each once), remembers them, and builds the envelope.

    With a ``pool`` (an executor of :meth:`szn_bench.parallel.Workers.pool`) the rows walk
    on its workers, and the search starts the rows it may ask for next before it needs
    them (the rungs of a ladder ahead, every row of a check); it records only the rows it
    asks for, in the order it asks, so the rows and the envelope are those of the search
    in one process."""

    def __init__(self, steps: int = STEPS, on_row: Callable[[Case, dict], None] | None = None,
                 on_steps: Callable[[int], None] | None = None, pool=None) -> None:
        self.steps = steps
        self.rows: dict[str, tuple[Case, dict]] = {}
        self.on_row = on_row
        self.on_steps = on_steps          # n more steps walked (of the rows recorded)
        self.ahead = None if pool is None else Lookahead(walk_row, pool, lambda c: c.name)

    def run(self, case: Case) -> bool:
        """Walk one row (cached by name); True when it passes."""
        if case.name not in self.rows:
            if self.ahead is None:
                step = None if self.on_steps is None else (lambda k: self.on_steps(1))
                row = walk_row(case, step)
            else:
                row = self.ahead.get(case)
                if self.on_steps is not None:
                    self.on_steps(case.steps)
            self.rows[case.name] = (case, row)
            if self.on_row is not None:
                self.on_row(case, row)
        return self.rows[case.name][1]['pass']

    def passes(self, cases: list[Case]) -> bool:
        """Whether every row passes (started together; stops at the first miss)."""
        self.start_ahead([cases], idle=False)
        return all(self.run(c) for c in cases)

    def start_ahead(self, groups: list[list[Case]], idle: bool = True) -> None:
        """Start walking the groups' rows not yet recorded on the pool (``idle``: in
        order, while it has idle workers); nothing without a pool."""
        if self.ahead is not None:
            new = [[c for c in cases if c.name not in self.rows] for cases in groups]
            if idle:
                self.ahead.start_ahead(new)
            else:
                self.ahead.start(c for cases in new for c in cases)

    def case(self, kind: str, v: float, dtheta: float = 0.0, d: float = 0.0,
             v_other: float | None = None, d_other: float | None = None) -> Case:
        """A row named by its commands (so that the same commands run once, whichever
        part of the search asks for them first)."""
        name = f'v{v:+.2f}'
        if v_other is not None:
            name += f'_from{v_other:+.2f}'
        if dtheta:
            name += f'_turn{dtheta:+.2f}'
        if d or d_other is not None:
            name += f'_side{d:+.2f}'
        if d_other is not None:
            name += f'_from{d_other:+.2f}'
        return Case(name, kind, v, dtheta, d, v_other, d_other, self.steps)

    def ladder(self, values, make: Callable[[float], list[Case]]) -> float | None:
        """The last value of an ascending ladder whose rows all pass (None: the first
        misses); stops at the first miss."""
        best = None
        values = list(values)
        for i, x in enumerate(values):
            self.start_ahead([make(y) for y in values[i:]])
            if not self.passes(make(x)):    # stops at the first miss
                break
            best = x
        return best

    # -- the search -------------------------------------------------------------------
    def measure(self) -> dict:
        """Run the whole search; returns the envelope's bounds (SI units)."""
        v_straight = self.ladder(FORWARD, lambda v: [self.case('speed', v)])
        if v_straight is None:
            raise RuntimeError('the robot does not even step in place within the targets')
        v_lo = self.ladder(BACKWARD, lambda v: [self.case('speed', v)]) or 0.0
        # turns: the ladder at 0.4 m/s, then standing must turn as much (else descend there)
        turn = self._both_signs(TURNS, lambda x, v: self.case('turn', v, x), TURN_SPEEDS)
        # speed and turn trade off in a box: the top speed is the fastest (down from the
        # straight-line one) that still turns min(turn, 15 degrees) per step both ways, as
        # the paper's planner does; the heading bound is what that speed turns
        floor = min(turn, TURN_FLOOR)
        measured_at = max(TURN_SPEEDS)              # where ``turn`` was measured
        v_hi = min(v_straight, measured_at)         # it turns there (or cannot turn at all)
        if floor == 0.0:
            v_hi = v_straight
        speeds = [x for x in SPEED_LADDER if measured_at < x <= v_straight + 1e-9]
        for i, v in enumerate(speeds):
            if floor > 0.0:
                self.start_ahead([[self.case('turn', u, s * floor) for s in (1, -1)]
                                  for u in speeds[i:]])
            if floor > 0.0 and self._turns(v, floor):
                v_hi = v
                turn = self.ladder([x for x in TURNS if floor - 1e-9 <= x <= turn + 1e-9],
                                   lambda x: [self.case('turn', v, x),
                                              self.case('turn', v, -x)]) or 0.0
                break
        # side steps: the ladder at 0.4 m/s, standing as much; then the corners shrink it
        side = self._both_signs(SIDE_STEPS, lambda x, v: self.case('side', v, 0.0, x),
                                SIDE_SPEEDS)
        side = self._corners(v_hi, turn, side)
        v_lo = self._backward_corners(v_lo, turn, side)
        vl = side / (2.0 * lateral_gain())
        # one-step changes at the final bounds: start / stop, top-speed and top-backward-
        # speed changes of the speed; start / stop and reversals of the side step
        dv = self.ladder([x for x in SPEED_CHANGES if x <= v_hi + 1e-9], lambda x: [
            self.case('speed_change', x, v_other=0.0),
            self.case('speed_change', v_hi, v_other=round(v_hi - x, 3))]
            + ([self.case('speed_change', v_lo, v_other=round(v_lo + x, 3))]
               if v_lo < 0 else [])) or 0.0
        dvl = 0.0
        if side > 0:
            dvl = self.ladder([x for x in SIDE_CHANGES if x <= 2 * vl + 1e-9],
                              lambda x: self._side_changes(x, side, v_hi, turn)) or 0.0
        return {'v': (v_lo, v_hi), 'v_straight': v_straight, 'dv': dv, 'turn': turn,
                'side': side, 'vl': vl, 'dvl': dvl}

    def _side_changes(self, dvl: float, side: float, v_hi: float, turn: float) -> list[Case]:
        """The rows of one rung of the side-step change ladder: standing, and while
        turning both ways at 0.4 m/s and at v_max (a side step that changes while the robot
        turns at speed is what the planner asks for when it dodges; at 0.7 m/s and
        0.26 rad per step a 0.4 m/s reversal of vl makes the heading diverge)."""
        d_other = round(side - 2 * lateral_gain() * dvl, 4)
        cases = [self.case('side_change', 0.0, 0.0, side, d_other=d_other)]
        if turn > 0:
            for v in sorted({0.4, v_hi}):
                cases += [self.case('side_change', v, s * turn, side, d_other=d_other)
                          for s in (1, -1)]
        return cases

    def _turns(self, v: float, x: float) -> bool:
        return self.passes([self.case('turn', v, x), self.case('turn', v, -x)])

    def _both_signs(self, ladder, make: Callable[[float, float], Case], speeds) -> float:
        """The largest rung that passes, both signs, at every speed of ``speeds``: the
        ladder at the last (hardest) speed, then the others from that rung down."""
        best = self.ladder(ladder, lambda x: [make(x, speeds[-1]), make(-x, speeds[-1])])
        best = best or 0.0
        for v in speeds[:-1]:
            while best > 0 and not self.passes([make(s * best, v) for s in (1, -1)]):
                best = _notch_down(ladder, best)
        return best

    def _corners(self, v_hi: float, turn: float, side: float) -> float:
        """Side steps at the corners: at v_max, and while turning at 0.4 m/s and at v_max
        (turn and side step both ways); the side step shrinks one notch down its ladder
        until every corner passes (speed and turn were settled before)."""
        while side > 0:
            cases = [self.case('combo', v_hi, 0.0, side), self.case('combo', v_hi, 0.0, -side)]
            if turn > 0:
                for v in sorted({0.4, v_hi}):
                    cases += [self.case('combo', v, turn, side),
                              self.case('combo', v, turn, -side)]
            if self.passes(cases):
                return side
            side = _notch_down(SIDE_STEPS, side)
        return 0.0

    def _backward_corners(self, v_lo: float, turn: float, side: float) -> float:
        """The fastest backward speed is a corner too: it must turn and side-step (and
        both at once) within the bounds, else it moves one rung toward 0."""
        while v_lo < 0:
            cases = []
            if turn > 0:
                cases += [self.case('turn', v_lo, turn), self.case('turn', v_lo, -turn)]
            if side > 0:
                cases += [self.case('combo', v_lo, 0.0, side),
                          self.case('combo', v_lo, 0.0, -side)]
            if turn > 0 and side > 0:
                cases += [self.case('combo', v_lo, turn, side),
                          self.case('combo', v_lo, turn, -side)]
            if self.passes(cases):
                return v_lo
            v_lo = min([x for x in BACKWARD if x > v_lo + 1e-9], default=0.0)
        return 0.0

    def envelope(self, bounds: dict, name: str, source: str) -> RobotEnvelope:
        """The :class:`RobotEnvelope` of the bounds, with the LIP ranges of the passing rows
        inside them and every row in ``measured``."""
        inside = [row for case, row in self.rows.values()
                  if row['pass'] and _inside(case, bounds)]
        lip = {key: _span(np.concatenate([row['lip'][key] for row in inside]))
               for key in ('dx', 'u_f')}
        k = lateral_gain()
        rows = [_plain(row) for _, row in self.rows.values()]
        return RobotEnvelope(
            name=name, step_duration=0.4, com_height=0.95,
            # not rounded: a bound rounded inward would clamp the very commands that passed
            sagittal_velocity=tuple(float(x) for x in bounds['v']),
            sagittal_step=tuple(float(x) for x in lip['dx']),
            sagittal_foot=tuple(float(x) for x in lip['u_f']),
            velocity_change=float(bounds['dv']), heading_change=float(bounds['turn']),
            lateral_velocity=float(bounds['vl']),
            lateral_step=float(2 * k * bounds['vl']),
            lateral_velocity_change=float(bounds['dvl']),
            measured={'steps_per_row': self.steps,
                      'criteria': 'every robot target of the walk test (' + ', '.join(
                          f'{key} {TARGETS[key][0]} {TARGETS[key][1]}'
                          for key in ROBOT_TARGETS) + '; lateral_error_rms judged as '
                      'lateral_error_rms_lip, the LIP with the start velocity turned into '
                      f'the step frame); rows with jumps: v rms and '
                      f'lateral rms also over the {SETTLE_STEPS} touchdowns after each jump',
                      'rows': rows},
            source=source)


def _notch_down(ladder, x: float) -> float:
    lower = [v for v in ladder if v < x - 1e-9]
    return max(lower) if lower else 0.0


def _inside(case: Case, b: dict) -> bool:
    """Whether a row's commands lie inside the bounds ``b``."""
    eps = 1e-9
    vs = [case.velocity] + ([case.velocity_other] if case.velocity_other is not None else [])
    ds = [case.lateral_step] + ([case.lateral_other] if case.lateral_other is not None else [])
    dv = abs(case.velocity - case.velocity_other) if case.velocity_other is not None else 0
    dvl = (abs(case.lateral_step - case.lateral_other) / (2 * lateral_gain())
           if case.lateral_other is not None else 0)
    return (all(b['v'][0] - eps <= v <= b['v'][1] + eps for v in vs)
            and dv <= b['dv'] + eps and abs(case.heading_change) <= b['turn'] + eps
            and all(abs(d) <= b['side'] + eps for d in ds) and dvl <= b['dvl'] + eps)


def _plain(row: dict) -> dict:
    """YAML-friendly copy: floats rounded to 4 decimals, NaN as None."""
    if isinstance(row, dict):
        return {k: _plain(v) for k, v in row.items()}
    if isinstance(row, (list, tuple)):
        return [_plain(v) for v in row]
    if isinstance(row, (bool, str, type(None))):
        return row
    if isinstance(row, (int, np.integer)):
        return int(row)
    x = float(row)
    return None if math.isnan(x) else round(x, 4)


__all__ = ['Case', 'Search', 'evaluate', 'walk_row']

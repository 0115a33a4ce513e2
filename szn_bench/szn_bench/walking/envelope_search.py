"""Measure the robot envelope: what the MuJoCo robot walks within the walk test's tracking
targets and without a fall (``szn walk-test --envelope OUT.yaml``).

Each row is a short in-process walk (``benchmark.simulate``) of one command schedule:

- ``speed``: a steady speed (reached by the walk test's 0.2 m/s-per-step ramp), forward up
  the ladder :data:`FORWARD` and backward down :data:`BACKWARD` until the first miss;
- ``turn``: a steady heading change per step, both signs: up :data:`TURNS` at 0.4 m/s and
  checked standing; then down the speeds from the straight-line top speed until one turns
  the paper's 15 degrees per step (:data:`TURN_FLOOR`) both ways: that is v_max (speed and
  turn trade off in a box, and a planner that cannot turn at its top speed is no use), and
  the heading bound is what v_max turns, lowered toward 15 degrees where its corners
  would side-step less than :data:`SIDE_FLOOR` (speed first, then the side step, then the
  turn);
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
  both ways at 0.4 m/s and at v_max;
- ``slow_side``: slow walking side-steps wider than the corners at v_max allow (a box is
  too coarse): up the side-step ladder above d_max, each rung d at |v| <= SLOW_SPEED
  standing, at SLOW_SPEED turning both ways, at the backward top speed (also turning),
  changing by dvl (standing and turning at SLOW_SPEED), and the linear fall to d_max at
  v_max checked halfway (the mean of d and d_max at the mean speed, turning both ways).
  The last rung that passes is the envelope's ``lateral_slow_step``;
- ``lateral_stop``: how fast the side step stops (``lateral_stop_change``): the braking
  branch's stop (``szn_planner.mpc.braking.brake`` on the bounds found so far, vl toward
  rest by D per step and v by the speed-change bound, no turn) from the side step's
  corners: standing, at SLOW_SPEED and at the backward top speed turning both ways (the
  slow side step) and at v_max straight and turning both ways, up :data:`STOP_CHANGES`
  above the change bound; judged like the jump rows, over the stop and the touchdowns
  after it;
- ``turn_change``: how far the heading change may move from one step to the next
  (``heading_change_change``): the turn jumps from the heading bound by D in one step (to a
  straighter turn, through 0 to the other side beyond D = turn), back, and again, at the
  side step's corners: at v_max and at SLOW_SPEED with the (slow) side step both ways
  (turning one way: the robot is symmetric), up :data:`TURN_CHANGES` from the turn bound
  (the least, so that the braking branch's straight stop may follow any turn) to a full
  reversal, 2 turn; judged like the jump rows.

Each row is judged by ``szn_bench.walking.envelope_rows.evaluate``.

The envelope's ranges are the LIP quantities of the commands of the passing rows inside
it: dx = k (v_q + v_{q+1}), u_f = (ch v_q - v_{q+1}) / (omega sh), dy = k (vl_q + vl_{q+1});
the measured values (CoM and feet) are kept per row in ``measured``.
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, fields
from typing import Callable

import numpy as np

from szn_bench.walking.envelope_rows import (HOLD, JUMP_AT, ROBOT_TARGETS, SLOW_SPEED, STEPS,
                                             Case, _inside, _plain, _span, evaluate)
from szn_bench.walking.envelope_walks import Rows
from szn_bench.walking.walk_test import SETTLE_STEPS, TARGETS, lateral_gain
from szn_description.robot_envelope import RobotEnvelope
from szn_planner.lip import LipParams

FORWARD = (0.0, 0.5, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6, 1.8, 2.0)    # [m/s], ascending
BACKWARD = (-0.1, -0.2, -0.3, -0.4, -0.5, -0.6, -0.8, -1.0)          # [m/s], descending
SPEED_LADDER = tuple(round(2.0 - 0.1 * i, 1) for i in range(17))     # 2.0 .. 0.4, descending
SPEED_CHANGES = (0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.5, 0.6, 0.8)   # [m/s per step]
TURN_SPEEDS = (0.0, 0.4)          # the last is the hardest (ladder there) [m/s]
TURNS = (0.1, 0.15, 0.2, 0.26, 0.3, 0.35, 0.4, 0.5)                  # [rad per step]
TURN_FLOOR = 0.26                 # the paper's 15 degrees per step (a rung of TURNS) [rad]
SIDE_SPEEDS = (0.0, 0.4)          # the last is the hardest (ladder there) [m/s]
SIDE_STEPS = (0.05, 0.1, 0.15, 0.2, 0.25, 0.3)                       # [m per step]
SIDE_CHANGES = (0.1, 0.2, 0.3, 0.4, 0.6, 0.8, 1.0, 1.2)              # [m/s per step]
STOP_CHANGES = (0.15, 0.2, 0.3, 0.45, 0.6, 0.8)                      # [m/s per step]
TURN_CHANGES = (0.3, 0.35, 0.4, 0.45, 0.5, 0.6, 0.7, 0.8)            # [rad per step]
SIDE_FLOOR = 0.1                  # the top speed's corners must side-step this much [m]


@dataclass(frozen=True)
class Caps:
    """Upper ends of the ladders the search climbs (SI units; inf: none). The rows test
    each bound and its corners, not every combination a planner sends at once: a box
    measured to 0.8 m/s, 0.3 rad and 0.6 m/s per step with the velocity feed-forward passed
    every row, but the MuJoCo robot fell in 3-5 of 10 invisible-crowd trials under the
    planner's turn reversals with side steps at that speed (docs/results.md, the agile low
    level), so such a file is searched below caps the benchmark walks without a fall."""

    speed: float = float('inf')           # top forward speed [m/s]
    turn: float = float('inf')            # heading change per step [rad]
    speed_change: float = float('inf')    # speed change per step [m/s]
    side: float = float('inf')            # side step per step at the box's corners [m]
    side_change: float = float('inf')     # lateral velocity change per step [m/s]
    side_stop: float = float('inf')       # lateral velocity change toward rest [m/s]
    # the heading change's change per step [rad] (never below the turn bound found)
    turn_change: float = float('inf')

    @classmethod
    def parse(cls, items: list[str]) -> 'Caps':
        """From ``NAME=VALUE`` strings (names: the fields); ValueError says what is
        wrong."""
        names = {f.name for f in fields(cls)}
        values = {}
        for item in items:
            name, sep, value = item.partition('=')
            if not sep or name not in names:
                raise ValueError(f'{item!r}: expected NAME=VALUE with NAME one of '
                                 f'{", ".join(sorted(names))}')
            try:
                values[name] = float(value)
            except ValueError:
                raise ValueError(f'{item!r}: {value!r} is not a number') from None
            if not values[name] > 0:
                raise ValueError(f'{item!r}: a cap must be positive')
        return cls(**values)

    def describe(self) -> str:
        """The caps that are set, as the command line takes them ('' for none)."""
        return ' '.join(f'--envelope-cap {f.name}={getattr(self, f.name):g}'
                        for f in fields(self) if np.isfinite(getattr(self, f.name)))


class Search(Rows):
    """The envelope search: the ladders of the module docstring on :class:`Rows` (on a
    ``pool`` its rows walk ahead on the workers; the rows and the envelope are those of
    the search in one process), under the :class:`Caps`, and the envelope they give."""

    def __init__(self, steps: int = STEPS, on_row: Callable[[Case, dict], None] | None = None,
                 on_steps: Callable[[int], None] | None = None, pool=None,
                 caps: Caps = Caps()) -> None:
        super().__init__(steps, on_row, on_steps, pool)
        self.caps = caps

    def measure(self) -> dict:
        """Run the whole search; returns the envelope's bounds (SI units)."""
        caps = self.caps
        turns = tuple(x for x in TURNS if x <= caps.turn + 1e-9)
        v_straight = self.ladder(FORWARD, lambda v: [self.case('speed', v)])
        if v_straight is None:
            raise RuntimeError('the robot does not even step in place within the targets')
        v_lo = self.ladder(BACKWARD, lambda v: [self.case('speed', v)]) or 0.0
        # turns: the ladder at 0.4 m/s, then standing must turn as much (else descend there)
        turn = self._both_signs(turns, lambda x, v: self.case('turn', v, x), TURN_SPEEDS)
        # speed and turn trade off in a box: the top speed is the fastest (down from the
        # straight-line one) that still turns min(turn, 15 degrees) per step both ways, as
        # the paper's planner does; the heading bound is what that speed turns
        floor = min(turn, TURN_FLOOR)
        measured_at = max(TURN_SPEEDS)              # where ``turn`` was measured
        turn_there = turn
        # side steps: the ladder at 0.4 m/s, standing as much; the corners shrink it below
        side_alone = self._both_signs(tuple(x for x in SIDE_STEPS if x <= caps.side + 1e-9),
                                      lambda x, v: self.case('side', v, 0.0, x), SIDE_SPEEDS)
        # a top speed whose corners (turning 15 degrees with a side step) allow less than
        # SIDE_FLOOR of side step is no use among people: the next slower one that turns
        side, side_floor = 0.0, min(SIDE_FLOOR, side_alone)
        candidates = [x for x in SPEED_LADDER
                      if measured_at < x <= min(v_straight, caps.speed) + 1e-9]
        if floor == 0.0:
            candidates = []
        for i, v in enumerate(candidates + [None]):
            if v is None:                           # none faster: where the turn was measured
                v_hi = (min(v_straight, caps.speed) if floor == 0.0
                        else min(v_straight, measured_at, caps.speed))
                turn = turn_there
            else:
                # the turns of the faster rungs walk ahead on idle workers of a pool
                self.start_ahead([[self.case('turn', u, s * floor) for s in (1, -1)]
                                  for u in candidates[i:]])
                if not self._turns(v, floor):
                    continue
                v_hi = v
                turn = self.ladder([x for x in turns if floor - 1e-9 <= x <= turn_there + 1e-9],
                                   lambda x: [self.case('turn', v, x),
                                              self.case('turn', v, -x)]) or 0.0
            # a turn above the floor is kept only where its corners still side-step
            # SIDE_FLOOR: speed first, then the side step, then the turn beyond 15 degrees
            side = self._corners(v_hi, turn, side_alone)
            while side < side_floor - 1e-9 and turn > floor + 1e-9:
                turn = max(_notch_down(turns, turn), floor)
                side = self._corners(v_hi, turn, side_alone)
            if side >= side_floor - 1e-9:
                break
        v_lo = self._backward_corners(v_lo, turn, side)
        vl = side / (2.0 * lateral_gain())
        # one-step changes at the final bounds: start / stop, top-speed and top-backward-
        # speed changes of the speed; start / stop and reversals of the side step
        dv_ladder = [x for x in SPEED_CHANGES if x <= min(v_hi, caps.speed_change) + 1e-9]
        dv = self.ladder(dv_ladder, lambda x: [
            self.case('speed_change', x, v_other=0.0),
            self.case('speed_change', v_hi, v_other=round(v_hi - x, 3))]
            + ([self.case('speed_change', v_lo, v_other=round(v_lo + x, 3))]
               if v_lo < 0 else [])) or 0.0
        dvl = 0.0
        if side > 0:
            dvl = self.ladder([x for x in SIDE_CHANGES
                               if x <= min(2 * vl, caps.side_change) + 1e-9],
                              lambda x: self._side_changes(x, side, v_hi, turn)) or 0.0
        slow = self._slow_side(side, turn, v_lo, v_hi, dvl) if side > 0 else 0.0
        bounds = {'v': (v_lo, v_hi), 'v_straight': v_straight, 'dv': dv, 'turn': turn,
                  'side': side, 'vl': vl, 'dvl': dvl, 'slow_side': slow}
        bounds['stop'] = self._lateral_stop(bounds) if side > 0 and dvl > 0 else dvl
        bounds['turn_change'], bounds['turn_change_walked'] = self._turn_change(bounds)
        return bounds

    def _turn_change(self, bounds: dict) -> tuple[float, bool]:
        """How far the heading change may move per step, and whether its rows passed
        there: the ladder of turn jumps from the turn bound (module docstring). When even
        the turn bound's rows miss, it is the turn bound all the same (a stop must be able
        to follow any turn), and False says so."""
        turn = bounds['turn']
        if turn <= 0:
            return 0.0, True
        v_hi = bounds['v'][1]
        side, slow = bounds['side'], max(bounds['slow_side'], bounds['side'])
        corners = [(v_hi, d) for d in (side, -side)]
        if v_hi > SLOW_SPEED + 1e-9:
            corners += [(SLOW_SPEED, d) for d in (slow, -slow)]

        def rung(change: float) -> list[Case]:
            return [self.case('turn_change', v, round(turn - change, 4), d,
                              dtheta_other=turn) for v, d in corners]

        top = min(2.0 * turn, max(self.caps.turn_change, turn))
        ladder = [turn] + [x for x in TURN_CHANGES if turn + 1e-9 < x < top - 1e-9]
        if top > turn + 1e-9:
            ladder.append(top)
        best = self.ladder(ladder, rung)
        return (turn, False) if best is None else (best, True)

    def _lateral_stop(self, bounds: dict) -> float:
        """How far vl may fall toward rest per step (the change bound when no faster stop
        passes): the ladder of the braking branch's stops from the side step's corners."""
        base = self.envelope(bounds, 'search', '')
        v_lo, v_hi = bounds['v']
        turn, side, slow = bounds['turn'], bounds['side'], max(bounds['slow_side'],
                                                               bounds['side'])
        turns = (turn, -turn) if turn > 0 else ()

        def rung(change: float) -> list[Case]:
            stop = (LipParams.from_envelope(dataclasses.replace(
                base, lateral_stop_change=change)), change)
            starts = [(0.0, 0.0, slow), (0.0, 0.0, -slow), (v_hi, 0.0, side)]
            starts += [(SLOW_SPEED, t, slow) for t in turns] + [(v_hi, t, side) for t in turns]
            if v_lo < 0:
                starts += [(v_lo, t, slow) for t in turns]
            return [self.case('lateral_stop', v, t, d, stop=stop) for v, t, d in starts]

        # up to the first rung that stops the widest side step in one step (the rungs
        # above it brake the same)
        widest = slow / (2 * lateral_gain())
        ladder = []
        for x in STOP_CHANGES:
            if bounds['dvl'] + 1e-9 < x <= self.caps.side_stop + 1e-9:
                ladder.append(x)
                if x >= widest:
                    break
        return self.ladder(ladder, rung) or bounds['dvl']

    def _slow_side(self, side: float, turn: float, v_lo: float, v_hi: float,
                   dvl: float) -> float:
        """The widest side step of slow walking (see the module docstring; ``side`` when
        no wider rung passes)."""
        if not SLOW_SPEED < v_hi:
            return side
        v_mid = round(0.5 * (SLOW_SPEED + v_hi), 2)
        k2 = 2 * lateral_gain()

        def rung(d: float) -> list[Case]:
            cases = [self.case('side', v, 0.0, x) for v in SIDE_SPEEDS for x in (d, -d)]
            turns = (turn, -turn) if turn > 0 else (0.0,)
            d_mid = round(0.5 * (d + side), 4)
            for x in (d, -d):
                cases += [self.case('slow_side', SLOW_SPEED, t, x) for t in turns if t]
                if v_lo < 0:
                    cases += [self.case('slow_side', v_lo, t, x) for t in (0.0,) + turns]
                cases += [self.case('slow_side', v_mid, t, x * d_mid / d) for t in turns]
            if dvl > 0:
                d_other = round(d - k2 * dvl, 4)
                cases += [self.case('side_change', v, t, d, d_other=d_other)
                          for v, t in ((0.0, 0.0),) + tuple((SLOW_SPEED, t) for t in turns)]
            return cases

        return self.ladder([x for x in SIDE_STEPS if x > side + 1e-9], rung) or side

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
        slow = bounds.get('slow_side', 0.0)
        wider = slow > bounds['side'] + 1e-9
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
            lateral_stop_change=float(bounds.get('stop', bounds['dvl'])),
            heading_change_change=float(bounds.get('turn_change', math.inf)),
            lateral_slow_speed=SLOW_SPEED if wider else 0.0,
            lateral_slow_velocity=float(slow / (2 * k)) if wider else 0.0,
            lateral_slow_step=float(slow) if wider else 0.0,
            measured={'steps_per_row': self.steps,
                      'criteria': 'every robot target of the walk test (' + ', '.join(
                          f'{key} {TARGETS[key][0]} {TARGETS[key][1]}'
                          for key in ROBOT_TARGETS) + '; lateral_error_rms and '
                      'spacing_error_max judged as lateral_error_rms_lip and '
                      'spacing_error_max_lip, the LIP with the start velocity turned into '
                      f'the step frame); rows with jumps: v rms and '
                      f'lateral rms also over the {SETTLE_STEPS} touchdowns after each jump '
                      '(lateral_stop rows: over those of the stop at the change bound from '
                      'the same start)',
                      'rows': rows},
            source=source)


def _notch_down(ladder, x: float) -> float:
    lower = [v for v in ladder if v < x - 1e-9]
    return max(lower) if lower else 0.0


__all__ = ['Case', 'HOLD', 'JUMP_AT', 'SLOW_SPEED', 'STEPS', 'Search', 'evaluate']

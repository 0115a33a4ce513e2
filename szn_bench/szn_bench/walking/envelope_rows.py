"""One row of the robot-envelope search (``szn_bench.walking.envelope_search``): a command
schedule (:class:`Case`) walked in-process and judged against the walk test's targets
(:func:`evaluate`).

A row passes when every walk-test target that describes the robot passes (falls, v rms,
heading error, step duration, spacing, lateral error, torque saturation; the tick time and
real-time factor measure the machine, not the robot; the lateral error and the foot
spacing against the LIP with the start velocity turned into the step's frame,
``lateral_error_rms_lip`` and ``spacing_error_max_lip``) and, for
the rows with jumps, the errors over the SETTLE_STEPS touchdowns after each jump (the ones
the settled metrics leave out; the planner's model assumes each step reaches its command)
stay within the same rms targets. Each row keeps the LIP quantities of its commands, dx =
k (v_q + v_{q+1}), u_f = (ch v_q - v_{q+1}) / (omega sh), dy = k (vl_q + vl_{q+1}), and the
measured ones (CoM and feet).
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from szn_bench.walking.walk_test import (RAMP, SETTLE_STEPS, TARGETS, TURN_START, check,
                                         lateral_gain, metrics)
from szn_lowlevel import alip
from szn_lowlevel.controller import StepCommand
from szn_planner.lip import LipParams
from szn_planner.mpc.braking import brake

STEPS = 30                        # steps per row (the ramp to 1.4 m/s takes 7)
JUMP_AT = 10                      # first jump of a *_change row [step]
HOLD = 6                          # steps between jumps [-]
SLOW_SPEED = 0.4                  # |v| up to which the wider slow side step holds [m/s]
# the metrics that describe the robot (not the machine running the simulation)
ROBOT_TARGETS = tuple(k for k in TARGETS if k not in ('tick_median_ms', 'real_time_factor'))
# the lateral displacement and the foot spacing are judged against the LIP with the step's
# start velocity turned into the step's frame: the robot's tracking, not the k v sin(dtheta)
# per step that a step map without that turn leaves out (it alone exceeds 0.03 m above
# 0.65 m/s at 0.26 rad, and alternates the spacing by +-0.032 m at 0.7 m/s)
JUDGED = {'lateral_error_rms': 'lateral_error_rms_lip',
          'spacing_error_max': 'spacing_error_max_lip'}
KEPT = ('falls', 'velocity_rms', 'heading_error_max', 'step_duration_error_max',
        'spacing_error_max', 'spacing_error_max_lip', 'spacing_min', 'lateral_error_rms',
        'lateral_error_rms_lip',
        'lateral_step_mean', 'saturation_fraction')


@dataclass(frozen=True)
class Case:
    """One envelope row: a command schedule (SI units). A stop row (``stop`` given) walks
    its steady command until JUMP_AT, then the stop's (v, vl) per step without turning,
    then stands."""

    name: str
    kind: str
    velocity: float                       # steady (or jump-target) v [m/s]
    heading_change: float = 0.0           # per step from TURN_START [rad]
    lateral_step: float = 0.0             # steady (or jump-target) d per step [m]
    velocity_other: float | None = None   # speed_change: v before / between the jumps
    lateral_other: float | None = None    # side_change: d before / between the jumps
    steps: int = STEPS
    # lateral_stop: the stop's (v, vl) per step from JUMP_AT [m/s], the change of vl
    # toward rest per step it was braked with [m/s], and how many touchdowns from JUMP_AT
    # its jump metrics cover: those of the stop at the change bound from the same start
    # and the SETTLE_STEPS after its last change, so that every rung of the stop ladder is
    # judged on the same touchdowns (the rms over a faster stop's own shorter window
    # weighs its first steps more, and missed the velocity target at 0.7 m/s turning by
    # 1 mm/s with the very sagittal stop that passed at the change bound)
    stop: tuple[tuple[float, float], ...] = ()
    stop_change: float | None = None
    judged_steps: int = 0
    # turn_change: the heading change before / between the jumps to ``heading_change``
    # [rad per step] (from TURN_START on; the jump is a command change like the others)
    heading_other: float | None = None

    @property
    def jumps(self) -> bool:
        """Whether the schedule has step changes after the start."""
        return (self.velocity_other is not None or self.lateral_other is not None
                or self.stop_change is not None or self.heading_other is not None)

    def _jumped(self, k: int) -> bool:
        return k >= JUMP_AT and ((k - JUMP_AT) // HOLD) % 2 == 0

    def command(self, k: int) -> StepCommand:
        """The command of step k: ramps at the start, one-step jumps after JUMP_AT."""
        v, d, dtheta = self.velocity, self.lateral_step, self.heading_change
        if self.stop_change is not None and k >= JUMP_AT:
            j = k - JUMP_AT
            v, vl = self.stop[j] if j < len(self.stop) else (0.0, 0.0)
            return StepCommand(v, 0.0, vl)
        if self.velocity_other is not None and not self._jumped(k):
            v = self.velocity_other
        if self.lateral_other is not None and not self._jumped(k):
            d = self.lateral_other
        if self.heading_other is not None and not self._jumped(k):
            dtheta = self.heading_other
        vl = d / (2.0 * lateral_gain())
        if k < JUMP_AT or not self.jumps:     # the walk test's start ramp
            v = math.copysign(min(abs(v), RAMP * (k + 1)), v)
            vl = math.copysign(min(abs(vl), RAMP * (k + 1)), vl)
        return StepCommand(v, dtheta if k >= TURN_START else 0.0, vl)

    def describe(self) -> dict:
        """The commands of this row, for the YAML."""
        out = {'v': self.velocity, 'dtheta': self.heading_change, 'side_step': self.lateral_step}
        if self.velocity_other is not None:
            out['v_other'] = self.velocity_other
        if self.lateral_other is not None:
            out['side_step_other'] = self.lateral_other
        if self.heading_other is not None:
            out['dtheta_other'] = self.heading_other
        if self.stop_change is not None:
            out['stop_change'] = self.stop_change
            out['stop'] = [list(x) for x in self.stop]
            out['judged_steps'] = self.judged_steps
        return out


def stop_case(lip: LipParams, change: float, kind: str, v: float, dtheta: float, d: float,
              steps: int = STEPS) -> Case:
    """The stop row from the steady (v, dtheta, side step d): the braking branch's stop
    (``szn_planner.mpc.braking.brake``) on the bounds ``lip``, whose lateral stop bound is
    ``change`` [m/s per step]."""
    vl = d / (2.0 * lateral_gain())
    b = brake(lip, [v], [vl])
    n = int(b.steps[0])
    # rounded as the YAML keeps it, so that a resumed search finds the same stop
    seq = tuple((round(float(x), 4), round(float(y), 4)) for x, y in b.velocities[0, 1:n + 1])
    # judged on the touchdowns of the stop at the change bound (Case.judged_steps)
    slowest = brake(dataclasses.replace(lip, lateral_stop_change_bound=0.0), [v], [vl])
    judged = max(n, int(slowest.steps[0])) + SETTLE_STEPS - 1
    name = f'v{v:+.2f}' + (f'_turn{dtheta:+.2f}' if dtheta else '') \
        + f'_side{d:+.2f}_stop{change:.2f}'
    return Case(name, kind, v, dtheta, d, steps=steps, stop=seq, stop_change=change,
                judged_steps=judged)


def _inside(case: Case, b: dict) -> bool:
    """Whether a row's commands lie inside the bounds ``b`` (a search's bounds dict)."""
    eps = 1e-9
    vs = [case.velocity] + ([case.velocity_other] if case.velocity_other is not None else [])
    ds = [case.lateral_step] + ([case.lateral_other] if case.lateral_other is not None else [])
    dv = abs(case.velocity - case.velocity_other) if case.velocity_other is not None else 0
    dvl = (abs(case.lateral_step - case.lateral_other) / (2 * lateral_gain())
           if case.lateral_other is not None else 0)
    if case.stop_change is not None and case.stop_change > b.get('stop', b['dvl']) + eps:
        return False
    if case.heading_other is not None and not (
            abs(case.heading_other) <= b['turn'] + eps
            and abs(case.heading_change - case.heading_other)
            <= b.get('turn_change', math.inf) + eps):
        return False
    return (all(b['v'][0] - eps <= v <= b['v'][1] + eps for v in vs)
            and dv <= b['dv'] + eps and abs(case.heading_change) <= b['turn'] + eps
            and all(abs(d) <= _side_bound(b, v) + eps for d in ds for v in vs)
            and dvl <= b['dvl'] + eps)


def _side_bound(b: dict, v: float) -> float:
    """The side-step bound of the bounds ``b`` at speed v: the slow one up to SLOW_SPEED,
    falling linearly to the box's at the top speed (``RobotEnvelope.lateral_bounds``)."""
    slow, side = b.get('slow_side', 0.0), b['side']
    top = max(abs(b['v'][0]), abs(b['v'][1]))
    if slow <= side or not SLOW_SPEED < top:
        return side
    share = min(max((top - abs(v)) / (top - SLOW_SPEED), 0.0), 1.0)
    return side + share * (slow - side)


def _rms(x: np.ndarray) -> float:
    return float(np.sqrt(np.mean(x ** 2))) if x.size else float('nan')


def _span(x) -> list[float]:
    x = np.asarray(x, float)
    x = x[np.isfinite(x)]
    return [float(np.min(x)), float(np.max(x))] if x.size else [math.nan, math.nan]


def evaluate(case: Case, rec) -> dict:
    """One row: the walk-test metrics, the jump rows' transient errors, and the commanded
    (LIP) and measured dx, u_f and dy of every step."""
    if case.heading_other is not None:
        rec = _with_heading_jumps(rec)
    m = metrics(rec)
    a = rec.arrays()
    row = {'condition': case.name, 'kind': case.kind, 'command': case.describe(),
           'metrics': {k: m[k] for k in KEPT}}
    failed = [k for k in ROBOT_TARGETS if not check(m[JUDGED.get(k, k)], *TARGETS[k])]
    n = len(rec.velocity)
    if case.jumps and n:
        # the touchdowns the walk test's settled metrics leave out after each jump
        k = np.arange(1, n + 1)
        if case.stop_change is not None:
            after = (k > JUMP_AT) & (k <= JUMP_AT + case.judged_steps)
        else:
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


def _with_heading_jumps(rec):
    """A copy of the record whose steps-since-a-change also restart at every change of the
    heading command after the turn began (the walk test's record counts only v and vl: its
    turns start once, and their heading lag is judged on its own), so that a turn jump is
    judged like the other jumps: out of the settled metrics, in the jump metrics."""
    changed, since, last, turning = [], math.inf, None, False
    for was, dtheta in zip(rec.changed, rec.heading_change_cmd):
        if turning and dtheta != last:
            since = 0
        turning |= dtheta != 0.0
        changed.append(min(was, since))
        since += 1
        last = dtheta
    return dataclasses.replace(rec, changed=changed)


def _plain(row: dict, digits: int | None = 4) -> dict:
    """YAML-friendly copy: floats rounded to ``digits`` decimals (None: not rounded), NaN
    as None. A row's ``lip`` ranges keep every digit: the envelope's LIP bounds are their
    extremes, and a search resumed from rounded ones would round those bounds inward and
    clamp the very commands that passed."""
    if isinstance(row, dict):
        return {k: _plain(v, None if k == 'lip' else digits) for k, v in row.items()}
    if isinstance(row, (list, tuple)):
        return [_plain(v, digits) for v in row]
    if isinstance(row, (bool, str, type(None))):
        return row
    if isinstance(row, (int, np.integer)):
        return int(row)
    x = float(row)
    return None if math.isnan(x) else x if digits is None else round(x, digits)


__all__ = ['Case', 'SLOW_SPEED', 'evaluate', 'stop_case']

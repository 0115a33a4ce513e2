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

import math
from dataclasses import dataclass

import numpy as np

from szn_bench.walking.walk_test import (RAMP, SETTLE_STEPS, TARGETS, TURN_START, check,
                                         lateral_gain, metrics)
from szn_lowlevel import alip
from szn_lowlevel.controller import StepCommand

STEPS = 30                        # steps per row (the ramp to 1.4 m/s takes 7)
JUMP_AT = 10                      # first jump of a *_change row [step]
HOLD = 6                          # steps between jumps [-]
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


__all__ = ['Case', 'evaluate']

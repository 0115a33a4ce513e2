"""Non-reactive pedestrian sets: where a person goes if they ignore the robot (ROS-free).

PPN's sets are conditioned on the robot's next step, as if the robot were a pedestrian
that people yield to. People who do not see the robot (looking at a phone, a replayed
crowd) do not yield, and the braking branch (:mod:`szn_planner.mpc.braking`) must stay
clear of them too. Their set at time t after the last observation is a disc around the
constant-velocity extrapolation of the track, grown like a walking person's deviation
from a straight walk:

    center(t) = p + v t,    radius(t) = r0 + e t + a t^2 / 2,

p the last observed position, v its last displacement per step over the step duration, e
the error of that velocity, a the person's acceleration. (r0, e, a) are calibrated on
ETH/UCY like PPN's sets (:mod:`.learning.calibrate`): per horizon step h (t = 0.4 h s, h
= 1..8) the smallest radius that holds the ``coverage`` fraction of the validation
split's true positions, then the profile of least mean radius that is at least that
radius at every h. The shipped constants (:data:`SHIPPED`) are those of the UNIV split at
99 %: the braking branch is a hard condition and a person outside their set can void it
(at 90 and 98 % the robot was still at fault in invisible-crowd trials where 99 % kept it
clear); ``python -m szn_planner.nonreactive`` recomputes them and their coverage on the
held-out test split (a test keeps them equal).


The sets are computed from the track history the planner already receives
(:class:`szn_planner.mpc.scene.Pedestrians`), in one function the node and the benchmark
share, not sent in the prediction message: they are a fixed function of the observed
track, so a second set sequence per pedestrian would double the message for no
information and be one more input to trust.
"""
from __future__ import annotations

import argparse
import json
import sys
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

HORIZON = 8                 # calibrated horizon steps (ETH/UCY futures: t+1 .. t+8)


@dataclass(frozen=True)
class NonReactiveSets:
    """The calibrated disc profile (SI units)."""

    base_radius: float      # r0 [m]
    speed_error: float      # e: error of the velocity estimate [m/s]
    acceleration: float     # a [m/s^2]
    coverage: float         # target fraction of validation positions inside, per step
    step_duration: float = 0.4   # [s] of the history samples

    def __post_init__(self) -> None:
        for name in ('base_radius', 'speed_error', 'acceleration', 'step_duration'):
            value = getattr(self, name)
            if not np.isfinite(value) or value < 0 or (name == 'step_duration' and value == 0):
                raise ValueError(f'NonReactiveSets.{name} must be finite and >= 0 '
                                 f'(step_duration > 0), not {value}')

    def radius(self, t) -> np.ndarray:
        """Set radius [m] at time ``t`` [s] after the last observation (array-like)."""
        t = np.asarray(t, dtype=np.float64)
        return self.base_radius + self.speed_error * t + 0.5 * self.acceleration * t * t

    def motion(self, history: np.ndarray, lead: int = 0) -> tuple[np.ndarray, np.ndarray]:
        """Last observed positions (K, 2) and velocities (K, 2) [m, m/s] of histories
        (K, n, 2) sampled at ``step_duration``; the last ``lead`` rows are predictions
        appended after the observation (:meth:`Pedestrians.advanced`) and not used."""
        history = np.asarray(history, dtype=np.float64)
        if history.ndim != 3 or history.shape[-1] != 2 or history.shape[1] < lead + 2:
            raise ValueError(f'histories must be (K, n >= {lead + 2}, 2), '
                             f'not {history.shape}')
        last = history[:, history.shape[1] - 1 - lead]
        before = history[:, history.shape[1] - 2 - lead]
        return last, (last - before) / self.step_duration

    def discs(self, history: np.ndarray, times, lead: int = 0
              ) -> tuple[np.ndarray, np.ndarray]:
        """Centers (K, P, 2) and radii (P,) of the sets at ``times`` (P,) [s] after the
        plan starts, which is ``lead`` steps after the last observation."""
        p, v = self.motion(history, lead)
        t = np.asarray(times, dtype=np.float64) + lead * self.step_duration
        return p[:, None] + v[:, None] * t[None, :, None], self.radius(t)


def errors(past: np.ndarray, future: np.ndarray, step_duration: float = 0.4) -> np.ndarray:
    """Distances (S, H) of the true positions ``future`` (S, H, 2) from the constant-
    velocity extrapolation of ``past`` (S, n, 2) [m]."""
    model = NonReactiveSets(0.0, 0.0, 0.0, 0.5, step_duration)
    t = step_duration * np.arange(1, future.shape[1] + 1)
    centers, _ = model.discs(past, t)
    return np.linalg.norm(future - centers, axis=-1)


def calibrate(past: np.ndarray, future: np.ndarray, coverage: float,
              step_duration: float = 0.4) -> NonReactiveSets:
    """(r0, e, a) of least mean radius over the horizon with radius(t_h) >= the
    ``coverage`` quantile of the errors at every step h (validation samples): a linear
    programme in the three non-negative coefficients."""
    from scipy.optimize import linprog
    if not 0.0 < coverage < 1.0:
        raise ValueError(f'coverage must be in (0, 1), not {coverage}')
    q = np.quantile(errors(past, future, step_duration), coverage, axis=0)
    t = step_duration * np.arange(1, len(q) + 1)
    basis = np.stack([np.ones_like(t), t, 0.5 * t ** 2], 1)          # (H, 3)
    res = linprog(basis.mean(0), A_ub=-basis, b_ub=-q, bounds=[(0, None)] * 3,
                  method='highs')
    if not res.success:
        raise RuntimeError(f'non-reactive calibration failed: {res.message}')
    # rounded up to 1e-4: the shipped constants are written with four decimals
    r0, e, a = (float(np.ceil(x * 1e4 - 1e-6) / 1e4) for x in res.x)
    return NonReactiveSets(r0, e, a, coverage, step_duration)


def evaluate(model: NonReactiveSets, past: np.ndarray, future: np.ndarray) -> dict:
    """Coverage per horizon step and the mean radius of ``model`` on samples."""
    err = errors(past, future, model.step_duration)
    t = model.step_duration * np.arange(1, err.shape[1] + 1)
    r = model.radius(t)
    inside = err <= r[None]
    return {'coverage_per_step': [round(float(c), 4) for c in inside.mean(0)],
            'coverage': round(float(inside.mean()), 4),
            'radius_per_step_m': [round(float(x), 3) for x in r],
            'mean_radius_m': round(float(r.mean()), 4), 'samples': int(len(err))}


# python -m szn_planner.nonreactive (UNIV split, data/eth_ucy)
SHIPPED = NonReactiveSets(base_radius=0.0807, speed_error=0.4139, acceleration=0.334,
                          coverage=0.99)


def main(argv: list[str] | None = None) -> int:
    """Calibrate on a split's validation data, report the held-out test coverage."""
    from .data.eth_ucy import load_split
    from .cli.common import default_data_dir
    parser = argparse.ArgumentParser(prog='python -m szn_planner.nonreactive',
                                     description=__doc__.split('\n\n')[0])
    parser.add_argument('--coverage', type=float, default=SHIPPED.coverage)
    parser.add_argument('--split', default='univ', help='leave-one-out split (held out)')
    parser.add_argument('--data-dir', type=Path, default=None)
    args = parser.parse_args(argv)
    folder = args.data_dir or default_data_dir()
    val, _ = load_split(folder, args.split, 'val')
    test, _ = load_split(folder, args.split, 'test')
    model = calibrate(val.past, val.future, args.coverage)
    out = {'split': args.split, 'model': asdict(model),
           'val': evaluate(model, val.past, val.future),
           'test': evaluate(model, test.past, test.future),
           'shipped_equal': model == SHIPPED}
    json.dump(out, sys.stdout, indent=1)
    print()
    return 0


if __name__ == '__main__':
    sys.exit(main())

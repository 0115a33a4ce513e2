"""Online calibration of the predicted pedestrian sets (adaptive conformal inflation).

PPN's zonotopes are calibrated offline on ETH/UCY validation data (its weight card's
``calibration``); a crowd that moves differently (a simulator, another site, a real
robot's tracker) is covered less often. This keeps, per horizon step h, the distances
by which the pedestrians' observed positions fell outside the sets predicted h steps
earlier, and inflates the new sets by the ``coverage`` quantile of the recent ones:
Z(c, [G, octagon(r_h)]), which contains every point within r_h of Z(c, G). With no
misses (or too few samples yet) r_h is 0 and the sets are PPN's own.

Only the first ``steps`` sets are calibrated (default 2: the executed step and the next,
where a miss becomes a collision). Far-horizon misses of a crowd that changes its goals
are large (90 % radii 0.27 and 0.47 m at steps 3 and 4 in the social-force crowd,
``tools/prediction_coverage.py``) and inflating them made most solves infeasible; those
sets keep PPN's own size.

Predictions and observations are matched by track id and time (one walking step apart,
within a quarter step), so the caller passes the time of every snapshot.
"""
from __future__ import annotations

from collections import deque

import numpy as np

from .geometry.zonotope import disc_generators, margin
from .zonotope_vertices import vertices


def distance_to_zonotope(c: np.ndarray, G: np.ndarray, p: np.ndarray) -> float:
    """Euclidean distance from point p to Z(c, G) (0 inside) [m]."""
    c, G, p = (np.asarray(a, dtype=np.float64) for a in (c, G, p))
    if margin(c, G, p) <= 0.0:
        return 0.0
    ring = vertices(c, G)
    if len(ring) == 1:
        return float(np.linalg.norm(p - ring[0]))
    a, b = ring, np.roll(ring, -1, axis=0)
    ab = b - a
    t = np.clip(np.einsum('ij,ij->i', p - a, ab) / np.maximum(np.einsum('ij,ij->i', ab, ab),
                                                              1e-18), 0.0, 1.0)
    return float(np.min(np.linalg.norm(a + t[:, None] * ab - p, axis=1)))


class OnlineSetCalibration:
    """Inflation radii r_h (h = 1..steps) from the recent misses of the predicted sets."""

    def __init__(self, coverage: float = 0.9, steps: int = 2, step_duration: float = 0.4,
                 window: int = 300, min_samples: int = 30, max_inflation: float = 1.0):
        if not 0.0 < coverage < 1.0:
            raise ValueError(f'coverage must be in (0, 1), not {coverage}')
        if not 1 <= steps <= 7 or step_duration <= 0 or window < 1 or min_samples < 1 \
                or not max_inflation >= 0:
            raise ValueError('need 1 <= steps <= 7, step_duration > 0, window >= 1, '
                             'min_samples >= 1 and max_inflation >= 0')
        self.coverage, self.steps, self.step = coverage, steps, step_duration
        self.min_samples, self.max_inflation = min_samples, max_inflation
        self._scores = [deque(maxlen=window) for _ in range(steps)]
        # (time, {track id: (centers (H, 2), generators (H, 2, n))}, horizons scored)
        self._records: list[tuple[float, dict, set]] = []

    def observe(self, time: float, positions: dict[int, np.ndarray]) -> None:
        """Score the earlier predictions against the positions observed at ``time`` [s]."""
        keep = []
        for t0, preds, done in self._records:
            h = int(round((time - t0) / self.step))
            if 1 <= h <= self.steps and h not in done \
                    and abs(time - t0 - h * self.step) <= 0.25 * self.step:
                done.add(h)
                for tid, (centers, gens) in preds.items():
                    p = positions.get(tid)
                    if p is not None and np.all(np.isfinite(p)):
                        self._scores[h - 1].append(
                            distance_to_zonotope(centers[h - 1], gens[h - 1], p))
            if time - t0 < (self.steps + 0.5) * self.step:
                keep.append((t0, preds, done))
        self._records = keep

    def record(self, time: float, predictions: dict[int, tuple[np.ndarray, np.ndarray]]):
        """Remember the (uninflated) sets predicted at ``time`` [s] for later scoring."""
        self._records.append((time, {k: (np.array(c), np.array(g))
                                     for k, (c, g) in predictions.items()}, set()))

    def inflation(self) -> np.ndarray:
        """r_h [m] of the calibrated steps, (steps,): non-decreasing in h, capped at
        ``max_inflation``."""
        r = np.array([np.quantile(s, self.coverage) if len(s) >= self.min_samples else 0.0
                      for s in self._scores])
        return np.minimum(np.maximum.accumulate(r), self.max_inflation)

    def sample_counts(self) -> list[int]:
        """How many scored observations each horizon step's radius rests on."""
        return [len(s) for s in self._scores]

    def inflate(self, generators: np.ndarray, radii: np.ndarray | None = None) -> np.ndarray:
        """Sets (H, 2, n) -> (H, 2, n + 4) with the octagon of radius r_h appended (zero
        generators beyond the calibrated steps); ``radii``: :meth:`inflation`, when the
        caller already has it."""
        r = np.zeros(len(generators))
        n = min(len(r), self.steps)
        r[:n] = (self.inflation() if radii is None else radii)[:n]
        extra = np.stack([disc_generators(float(x)) for x in r])
        return np.concatenate([generators, extra], axis=-1)

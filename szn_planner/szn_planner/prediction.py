"""Pedestrian reachable-set prediction with PPN, ROS-free (the core of szn_prediction).

Takes world-frame pedestrian histories sampled at the step period, the ego position and
the ego's planned next step, and returns each pedestrian's 7 predicted zonotopes in the
world frame. Pedestrians outside the sensory radius are left out; histories that are
too short, not finite or mostly unobserved are skipped with the reason.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .networks import szn
from .networks.backends import NUMPY
from .networks.weights import load_weights
from .set_calibration import OnlineSetCalibration


@dataclass
class TrackInput:
    """One pedestrian as the predictor needs it (world frame, metres, oldest first)."""

    track_id: int
    history: np.ndarray        # (n, 2), n >= 8; the last row is the current position
    valid: np.ndarray          # (n,) bool: observed (True) or filled by the tracker


@dataclass
class Prediction:
    track_id: int
    centers: np.ndarray        # (7, 2) world [m]
    generators: np.ndarray     # (7, 2, 4) [m]; (7, 2, 8) with online calibration
    endpoint: np.ndarray       # (2,) world [m], predicted position at t+8


@dataclass
class PredictionResult:
    predictions: list[Prediction] = field(default_factory=list)
    skipped: dict[int, str] = field(default_factory=dict)   # track id -> reason
    inflation: np.ndarray | None = None   # online-calibration radii of the first sets [m]


class PedestrianPredictor:
    """PPN from a weight file, applied to a snapshot of tracks.

    With a ``calibration``, every prediction made with a ``time`` is scored later against
    the positions the tracks reach, and the sets are inflated by its radii
    (:class:`OnlineSetCalibration`).
    """

    def __init__(self, weights: Path, sensory_radius: float = 4.0, max_pedestrians: int = 30,
                 z_mode: str = 'zero', seed: int = 0, min_valid_history: int = 4,
                 calibration: OnlineSetCalibration | None = None):
        model, self.params, self.card = load_weights(weights)
        if model != 'ppn':
            raise ValueError(f'{weights} holds an {model!r} network, not a PPN')
        if z_mode not in ('zero', 'sampled'):
            raise ValueError(f"z_mode must be 'zero' or 'sampled', not {z_mode!r}")
        if sensory_radius <= 0 or max_pedestrians < 0:
            raise ValueError('sensory_radius must be > 0 and max_pedestrians >= 0')
        self.sensory_radius = sensory_radius
        self.max_pedestrians = max_pedestrians
        self.z_mode = z_mode
        self.min_valid_history = min_valid_history
        self._rng = np.random.default_rng(seed)
        self.calibration = calibration

    def predict(self, ego_xy, ego_next, tracks: list[TrackInput],
                time: float | None = None) -> PredictionResult:
        """Predict every usable pedestrian within the sensory radius, nearest first.

        ``time`` [s] (of the snapshot, one walking step after the previous one) feeds the
        online calibration; without it the sets are not inflated."""
        result = PredictionResult()
        ego_xy = np.asarray(ego_xy, dtype=np.float64)
        ego_next = np.asarray(ego_next, dtype=np.float64)
        if not (np.all(np.isfinite(ego_xy)) and np.all(np.isfinite(ego_next))):
            raise ValueError('ego position and next step must be finite')
        usable = []
        observed: dict[int, np.ndarray] = {}    # current positions, for the calibration
        for tr in tracks:
            hist = np.asarray(tr.history, dtype=np.float64)
            valid = np.asarray(tr.valid, dtype=bool)
            if hist.ndim != 2 or hist.shape[1] != 2 or len(hist) < szn.N_ZONO + 1:
                result.skipped[tr.track_id] = 'history shorter than 8 steps'
                continue
            if valid.shape != (len(hist),):
                valid = np.ones(len(hist), bool)  # no flags: treat every sample as observed
            hist, valid = hist[-8:], valid[-8:]
            if not np.all(np.isfinite(hist)):
                result.skipped[tr.track_id] = 'history not finite'
                continue
            if valid[-1]:
                observed[tr.track_id] = hist[-1]
            if valid.sum() < self.min_valid_history:
                result.skipped[tr.track_id] = f'only {int(valid.sum())} observed samples'
                continue
            dist = float(np.linalg.norm(hist[-1] - ego_xy))
            if dist <= self.sensory_radius:
                usable.append((dist, tr.track_id, hist - ego_xy))
        calibrate = self.calibration is not None and time is not None
        if calibrate:
            self.calibration.observe(float(time), observed)
            result.inflation = self.calibration.inflation()
        usable.sort(key=lambda u: u[0])
        for _, tid, _ in usable[self.max_pedestrians:]:
            result.skipped[tid] = 'beyond max_pedestrians'
        usable = usable[:self.max_pedestrians]
        if not usable:
            return result
        past = np.stack([u[2].reshape(16) for u in usable])
        nxt = np.broadcast_to(ego_next, (len(usable), 2))
        if self.z_mode == 'zero':
            endpoint, out = szn.ppn_mean(self.params, NUMPY, past, nxt)
        else:
            endpoint, out = szn.ppn_decode(self.params, NUMPY, past, nxt,
                                           self._rng.standard_normal((len(usable), szn.N_Z)))
        centers, gens = szn.decode_numpy(out)
        for i, (_, tid, _) in enumerate(usable):
            result.predictions.append(Prediction(tid, centers[i] + ego_xy, gens[i].copy(),
                                                 endpoint[i] + ego_xy))
        if calibrate:
            self.calibration.record(float(time), {p.track_id: (p.centers, p.generators)
                                                  for p in result.predictions})
            for p in result.predictions:
                p.generators = self.calibration.inflate(p.generators, result.inflation)
        return result

"""Pedestrian reachable-set prediction with PPN, ROS-free (the core of szn_prediction).

Takes world-frame pedestrian histories sampled at the step period, the ego position and
the ego's planned next step, and returns each pedestrian's 7 predicted zonotopes in the
world frame. Pedestrians outside the sensory radius are left out; histories that are
too short or not finite are skipped with the reason.

A track with fewer than ``min_valid_history`` observed samples (a person just detected)
is too young for PPN, whose input is the walked past. Within ``young_track_radius`` of
the robot it gets a conservative prediction instead (:func:`conservative_sets`): the
person stands where last seen and may walk off at ``young_track_speed`` in any direction,
so set i is the disc of the positions reachable by the end of step i + 2 (set i spans
steps i + 1 and i + 2, see :func:`szn_planner.networks.szn.touchdown_centers`) grown by
``young_track_margin``. A person detected next to the robot is avoided from the first
sample, where skipping the track left the robot blind to them for about 2 s; farther
young tracks are skipped (reason given) until PPN can predict them.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .geometry.zonotope import disc_generators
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
    conservative: bool = False  # a young track's reachable discs, not PPN's sets


def conservative_sets(position, speed: float, margin: float, step_duration: float,
                      n_gen: int = szn.N_GEN) -> tuple[np.ndarray, np.ndarray]:
    """Centers (7, 2) and generators (7, 2, n_gen) of a person at ``position`` [m] who may
    walk off at up to ``speed`` [m/s] any time: set i contains the disc of radius
    ``margin + speed * (i + 2) * step_duration`` [m] (octagons; n_gen beyond 4 are zero,
    for a message whose other sets carry more)."""
    position = np.asarray(position, dtype=np.float64)
    radii = margin + speed * step_duration * (np.arange(szn.N_ZONO) + 2.0)
    gens = np.zeros((szn.N_ZONO, 2, max(n_gen, szn.N_GEN)))
    gens[:, :, :szn.N_GEN] = np.stack([disc_generators(float(r)) for r in radii])
    return np.repeat(position[None], szn.N_ZONO, axis=0), gens


@dataclass(frozen=True)
class YoungTracks:
    """How tracks too young for PPN are predicted (:func:`conservative_sets`)."""

    radius: float = 1.5        # within this of the robot: conservative sets; else skipped [m]
    speed: float = 1.4         # walking speed the sets grow at [m/s]
    margin: float = 0.1        # added to every set's radius: the track's position error [m]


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
                 calibration: OnlineSetCalibration | None = None,
                 young: YoungTracks | None = None, step_duration: float = 0.4):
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
        self.young = young or YoungTracks()
        self.step_duration = step_duration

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
            dist = float(np.linalg.norm(hist[-1] - ego_xy))
            young = valid.sum() < self.min_valid_history
            if young and dist > self.young.radius:
                result.skipped[tr.track_id] = f'only {int(valid.sum())} observed samples'
                continue
            if dist <= self.sensory_radius:
                usable.append((dist, tr.track_id, hist - ego_xy, young))
        calibrate = self.calibration is not None and time is not None
        if calibrate:
            self.calibration.observe(float(time), observed)
            result.inflation = self.calibration.inflation()
        usable.sort(key=lambda u: u[0])
        for _, tid, _, _ in usable[self.max_pedestrians:]:
            result.skipped[tid] = 'beyond max_pedestrians'
        usable = usable[:self.max_pedestrians]
        if not usable:
            return result
        ppn = self._ppn(ego_xy, ego_next, [u for u in usable if not u[3]])
        if calibrate:
            self.calibration.record(float(time), {p.track_id: (p.centers, p.generators)
                                                  for p in ppn.values()})
            for p in ppn.values():
                p.generators = self.calibration.inflate(p.generators, result.inflation)
        n_gen = next(iter(ppn.values())).generators.shape[-1] if ppn else \
            szn.N_GEN + (4 if calibrate else 0)
        for _, tid, rel, young in usable:        # nearest first
            if young:
                centers, gens = conservative_sets(rel[-1] + ego_xy, self.young.speed,
                                                  self.young.margin, self.step_duration,
                                                  n_gen)
                ppn[tid] = Prediction(tid, centers, gens, centers[-1].copy(), True)
            result.predictions.append(ppn[tid])
        return result

    def _ppn(self, ego_xy: np.ndarray, ego_next: np.ndarray, usable: list
             ) -> dict[int, Prediction]:
        """PPN's world-frame predictions of ``usable`` (distance, id, ego-relative
        history, young) entries, by track id."""
        if not usable:
            return {}
        past = np.stack([u[2].reshape(16) for u in usable])
        nxt = np.broadcast_to(ego_next, (len(usable), 2))
        if self.z_mode == 'zero':
            endpoint, out = szn.ppn_mean(self.params, NUMPY, past, nxt)
        else:
            endpoint, out = szn.ppn_decode(self.params, NUMPY, past, nxt,
                                           self._rng.standard_normal((len(usable), szn.N_Z)))
        centers, gens = szn.decode_numpy(out)
        return {tid: Prediction(tid, centers[i] + ego_xy, gens[i].copy(), endpoint[i] + ego_xy)
                for i, (_, tid, _, _) in enumerate(usable)}

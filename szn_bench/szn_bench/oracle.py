"""The oracle predictor of ``szn bench --predictor oracle``: the pedestrians' true future as
their sets, ROS-free.

It stands where PPN's predictor stands in the onboard pipeline
(``szn_planner.onboard.OnboardPipeline``: same ``predict`` call, same
:class:`~szn_planner.prediction.PredictionResult`), so the planner, its step loop and the
robot run exactly as with PPN; only the sets differ. At each touchdown (time t, step T) it
deep-copies the crowd and steps the copy 8 steps ahead; for a crowd that does not react to
the robot (invisible social force or ORCA, replay, kinematic) the copy walks exactly the
path the crowd will walk (its random generator is copied with it, and the real crowd's is
left untouched). Set i of a pedestrian is then what PPN's set i is trained to be
(:func:`szn_planner.networks.szn.touchdown_centers`): its straight walk from its position
at t + (i+1) T to that at t + (i+2) T (the crowd moves linearly between the bench's
frames), centered at the midpoint, grown by a disc of ``ORACLE_SIGMAS`` times the
tracker's measurement noise (``szn_perception`` ``measurement_noise``), the error a
tracked position would have. A pedestrian who leaves the copy's scene (a replay's track
ends) stays where last seen.

A reactive (visible) crowd's future depends on the plan being made, so it has no true
future to give: the oracle refuses it (:func:`check_oracle`), as it refuses the coupled
planner (PPN runs inside its NLP, so oracle sets would not be what it avoids) and a robot
model whose touchdowns fall between the crowd's sub-steps (the MuJoCo robot).
"""
from __future__ import annotations

import copy
import math
from typing import Callable, Sequence

import numpy as np

from szn_planner.geometry.zonotope import disc_generators
from szn_planner.networks import szn
from szn_planner.prediction import Prediction, PredictionResult, TrackInput

ORACLE_SIGMAS = 3.0       # the sets' margin in standard deviations of the tracker's noise
# planners whose constraint sets the predictor's sets are (coupled runs PPN in its NLP)
ORACLE_PLANNERS = ('decoupled', 'dcbf', 'decoupled_nosocial', 'decoupled_nostl')


def tracker_noise() -> float:
    """The tracker's measurement noise, std of a detection's x and y [m] (its default)."""
    from szn_perception.tracker_config import TrackerConfig
    return float(TrackerConfig().measurement_noise)


def check_oracle(planner: str, visible: bool, crowd: str) -> None:
    """ValueError (one line) unless the oracle can give ``planner`` a true future of this
    crowd."""
    from szn_sim.crowd import NON_REACTIVE
    if planner not in ORACLE_PLANNERS:
        raise ValueError(f'--predictor oracle: planner {planner!r} does not avoid the '
                         f'predictor\'s sets (it runs with {", ".join(ORACLE_PLANNERS)})')
    if visible and crowd not in NON_REACTIVE:
        raise ValueError(f'--predictor oracle: a {crowd} crowd that sees the robot has no '
                         'true future before the plan is made; use --invisible, replay or '
                         'kinematic')


def true_futures(crowd, steps: int, step_duration: float) -> list[dict[int, np.ndarray]]:
    """The positions {id: (2,)} of a non-reactive crowd after 1 .. ``steps`` steps, from a
    deep copy (the crowd itself does not move)."""
    future = copy.deepcopy(crowd)
    out = []
    for _ in range(steps):
        future.step(step_duration)            # no robot pose: it is ignored anyway
        out.append(dict(zip(future.ids.tolist(), future.positions)))
    return out


def oracle_sets(now: np.ndarray, future: list[np.ndarray], margin: float
                ) -> tuple[np.ndarray, np.ndarray]:
    """Centers (7, 2) and generators (7, 2, 5) of one pedestrian at ``now`` (2,) whose
    positions after 1 .. 8 steps are ``future`` (8 of (2,)): set i is the segment from
    step i + 1 to step i + 2 plus an octagon around the disc of radius ``margin`` [m]."""
    p = np.stack([np.asarray(now, float)] + [np.asarray(f, float) for f in future])
    ends0, ends1 = p[1:szn.N_ZONO + 1], p[2:szn.N_ZONO + 2]
    centers = 0.5 * (ends0 + ends1)
    segment = 0.5 * (ends1 - ends0)                              # (7, 2)
    disc = np.broadcast_to(disc_generators(margin), (szn.N_ZONO, 2, szn.N_GEN))
    return centers, np.concatenate([segment[:, :, None], disc], axis=2)


class OraclePredictor:
    """The true future of the crowd ``crowd()`` returns at each prediction (the crowd at
    the touchdown the prediction is for), in PPN's predictor's place. ``sensory_radius``
    and ``max_pedestrians``: the same perception limits as PPN's predictor."""

    def __init__(self, crowd: Callable[[], object], step_duration: float,
                 sensory_radius: float, max_pedestrians: int,
                 margin: float | None = None) -> None:
        self.crowd = crowd
        self.step_duration = step_duration
        self.sensory_radius = sensory_radius
        self.max_pedestrians = max_pedestrians
        self.margin = ORACLE_SIGMAS * tracker_noise() if margin is None else margin

    def predict(self, ego_xy, ego_next, tracks: Sequence[TrackInput],
                time: float | None = None) -> PredictionResult:
        """The true-future sets of ``tracks`` within the sensory radius, nearest first.
        ``ego_next`` is unused (the crowd does not react to the robot); ``time`` [s] must
        be the crowd's own clock: the future starts where the crowd is."""
        crowd = self.crowd()
        if time is not None and not math.isclose(crowd.time, time, abs_tol=1e-6):
            raise ValueError(f'oracle: the crowd is at t = {crowd.time:.3f} s, the touchdown '
                             f'at {time:.3f} s (a robot model with crowd sub-steps)')
        ego_xy = np.asarray(ego_xy, float)
        result = PredictionResult()
        near = sorted((float(np.linalg.norm(t.history[-1] - ego_xy)), t.track_id, t)
                      for t in tracks)
        near = [n for n in near if n[0] <= self.sensory_radius]
        for _, tid, _ in near[self.max_pedestrians:]:
            result.skipped[tid] = 'beyond max_pedestrians'
        if not near:
            return result
        futures = true_futures(crowd, szn.N_ZONO + 1, self.step_duration)
        for _, tid, track in near[:self.max_pedestrians]:
            last, path = np.asarray(track.history[-1], float), []
            for frame in futures:           # one who left stays where last seen
                last = frame.get(tid, last)
                path.append(last)
            centers, gens = oracle_sets(track.history[-1], path, self.margin)
            result.predictions.append(Prediction(tid, centers, gens, path[-1].copy()))
        return result

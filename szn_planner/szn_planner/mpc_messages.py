"""The szn_mpc node's message checks and conversions (no node): a touchdown it refuses,
a prediction message to the planner core's :class:`~szn_planner.mpc.scene.Pedestrians`
and to a perception report, a plan to a FootstepPlan."""
from __future__ import annotations

import math

import numpy as np
from builtin_interfaces.msg import Duration
from geometry_msgs.msg import Point

from szn_msgs.msg import Footstep, FootstepPlan, LipState, PedestrianPredictionArray, \
    PedestrianTrackArray
from szn_util.stamps import to_ns
from szn_util.stance import other

from .lip import foot_positions
from .mpc.scene import Pedestrians, Plan
from .networks import szn
from .perception_health import PerceptionReport


def latched_of(lip: LipState) -> tuple[float, float, float] | None:
    """What the low level reports it latched for the step that starts at ``lip``: (v, vl,
    dtheta) [m/s, rad], or None when it does not say (``LATCHED_UNKNOWN``, or a source
    this planner does not know)."""
    if lip.latched_source not in (LipState.LATCHED_COMMAND, LipState.LATCHED_BRAKING,
                                  LipState.LATCHED_REST):
        return None
    return (lip.latched_sagittal_velocity, lip.latched_lateral_velocity,
            lip.latched_heading_change)


def touchdown_problem(lip: LipState, now_ns: int, max_lead: float) -> str:
    """Why a touchdown cannot be planned from ('' it can): a non-finite state, or a stamp
    more than ``max_lead`` [s] ahead of the node's clock ``now_ns`` (0: no clock yet, not
    checked). Such a state answered with a step would have the low level walk on it."""
    bad = [name for name in ('x', 'y', 'sagittal_velocity', 'lateral_velocity', 'heading')
           if not math.isfinite(getattr(lip, name))]
    if bad:
        return f'non-finite {", ".join(bad)}'
    lead = (to_ns(lip.header.stamp) - now_ns) * 1e-9
    if now_ns > 0 and lead > max_lead:
        return f'stamped {lead:.3g} s ahead of this node\'s clock (limit {max_lead:g} s)'
    return ''


def nearest_predictions(msg: PedestrianPredictionArray, position, limit: int
                        ) -> tuple[list, int]:
    """The ``limit`` predicted pedestrians whose first set is nearest ``position`` (x, y)
    [m], in the message's order, and how many were left out: a message the size of a
    crowd (thousands) would take seconds to solve among; a non-finite center counts as
    far."""
    seqs = list(msg.predictions)
    if len(seqs) <= limit:
        return seqs, 0
    px, py = float(position[0]), float(position[1])

    def distance(seq) -> float:
        if not seq.zonotopes:
            return math.inf
        c = seq.zonotopes[0].center
        d = math.hypot(c[0] - px, c[1] - py)
        return d if math.isfinite(d) else math.inf
    keep = sorted(sorted(range(len(seqs)), key=lambda i: distance(seqs[i]))[:limit])
    return [seqs[i] for i in keep], len(seqs) - limit


def pedestrians_of(msg: PedestrianPredictionArray | None,
                   tracks_by_stamp: dict[int, PedestrianTrackArray],
                   predictions: list | None = None) -> Pedestrians:
    """A prediction message as the planner core's input, with the histories of its
    tracks (``tracks_by_stamp``: the tracker's snapshots by stamp [ns], empty without
    them); ``predictions``: the message's pedestrians to take (default: all); raises
    ValueError on malformed zonotopes."""
    if msg is None or not msg.predictions:
        return Pedestrians.empty()
    hist_by_id: dict[int, np.ndarray] = {}
    tracks = tracks_by_stamp.get(to_ns(msg.tracks_stamp))
    if tracks is not None:
        for t in tracks.tracks:
            h = np.array([[q.x, q.y] for q in t.history]).reshape(-1, 2)
            if len(h) >= 8:
                hist_by_id[t.id] = h[-8:]
    ids, hist, centers, gens = [], [], [], []
    n_gen = None          # PPN's 4, or 8 after the prediction node's online calibration
    for seq in msg.predictions if predictions is None else predictions:
        if len(seq.zonotopes) < szn.N_ZONO:
            raise ValueError(f'pedestrian {seq.agent_id}: {len(seq.zonotopes)} zonotopes, '
                             f'expected {szn.N_ZONO}')
        c = np.array([z.center for z in seq.zonotopes[:szn.N_ZONO]], dtype=float)
        g = [np.asarray(z.generators, dtype=float) for z in seq.zonotopes[:szn.N_ZONO]]
        n_gen = len(g[0]) // 2 if n_gen is None else n_gen
        if n_gen < szn.N_GEN or any(len(x) != 2 * n_gen for x in g):
            raise ValueError(f'pedestrian {seq.agent_id}: expected {n_gen} generators '
                             f'(at least {szn.N_GEN}) in every zonotope of the message')
        ids.append(seq.agent_id)
        centers.append(c)
        gens.append(np.stack([x.reshape(n_gen, 2).T for x in g]))
        # without the track (decoupled, DCBF) the first center stands in for "now"
        hist.append(hist_by_id.get(seq.agent_id, np.repeat(c[:1], 8, axis=0)))
    centers = np.stack(centers)
    return Pedestrians(np.array(ids, np.int64), np.stack(hist), centers, np.stack(gens),
                       centers[:, -1].copy())


def perception_report(prediction: PedestrianPredictionArray, touchdown: int,
                      tracker_note: str = '') -> PerceptionReport | None:
    """How fresh the detections behind ``prediction`` are at the touchdown stamped
    ``touchdown`` [ns] it is solved for (at the prediction's own stamp when that is
    later: a snapshot of the tracker's timer); ``tracker_note``: the tracker's
    diagnostics when not OK. Message stamps, not the node clock at the solve, so that the
    same messages give the same verdict however late the solve runs: a lockstep
    simulation moves on while the planning nodes work, by an amount of simulated time
    that depends on the machine (in real time the two differ by the ~30 ms from a
    touchdown to its solve). None for stamps of 0 (no clock yet)."""
    now = max(touchdown, to_ns(prediction.header.stamp))
    if now == 0:
        return None
    latest = to_ns(prediction.latest_detection_stamp)
    age = (now - latest) * 1e-9 if latest else math.inf
    return PerceptionReport(now * 1e-9, age, len(prediction.predictions),
                            tracker_note=tracker_note,
                            dropped_detections=int(prediction.dropped_detections),
                            nearest_dropped=prediction.nearest_dropped_distance)


def footstep_plan(lip: LipState, plan: Plan, step_index: int, stance: int,
                  step_width: float, T: float, frame_id: str) -> FootstepPlan:
    """``plan``, solved from touchdown ``lip`` for step ``step_index`` on the ``stance``
    foot, as a FootstepPlan: the feet ``step_width`` [m] apart, steps of ``T`` [s]."""
    fp = FootstepPlan(first_step_index=step_index, step_duration=T)
    fp.header.stamp, fp.header.frame_id = lip.header.stamp, frame_id
    side = stance                               # Footstep.SIDE_* = szn_util.stance
    ahead = step_index - lip.step_index         # steps between the stamp and the plan
    feet = foot_positions(plan.states, plan.controls, step_width, stance)
    for q, (state, foot) in enumerate(zip(plan.states[:-1], feet)):
        th = state[3]
        pos = Point(x=float(foot[0]), y=float(foot[1]))
        t_s = (q + ahead) * T
        t = Duration(sec=int(t_s), nanosec=int(round((t_s % 1.0) * 1e9)))
        fp.footsteps.append(Footstep(step_index=step_index + q, position=pos,
                                     yaw=float(th), side=side, time_from_start=t))
        side = other(side)
    fp.com_waypoints = [Point(x=float(s[0]), y=float(s[1])) for s in plan.states]
    fp.com_headings = [float(s[3]) for s in plan.states]
    fp.com_sagittal_velocities = [float(s[2]) for s in plan.states]
    return fp

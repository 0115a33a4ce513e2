"""Multi-target pedestrian tracker for anonymous, noisy 2-D detections, ROS-free.

The core of the ``pedestrian_tracker`` node. Each pedestrian is a constant-velocity Kalman
filter (white-acceleration process noise, isotropic position measurements, so x and y
share one 2x2 covariance). Detections are assigned to tracks with the Hungarian algorithm
(scipy's ``linear_sum_assignment``) inside a Mahalanobis gate that is also capped in
metres; confirmed tracks are served before tentative ones. A track is born tentative on an
unassigned detection, confirmed (and only then given its public id) after
``confirm_hits`` associated detections, and dies after ``max_missing_time`` without one.

Every filter update is kept as a record (time, posterior position and velocity), so that
:meth:`PedestrianTracker.snapshot` at a time ``t`` is a function of the detections stamped
up to ``t`` only, whatever arrived later: replaying the same input gives the same output.
The history is the record track resampled at the walking-step period, oldest first, with
a flag that says whether each sample was observed or filled.

Bad input is dropped or contained and counted: non-finite or absurd rows (a message with
no valid row is dropped whole: it is no detection), out-of-order and duplicate stamps,
stamps in the future of the caller's clock, single stamps far in the past (a reset needs
``reset_confirmations`` consistent ones: a replay restarting), teleports, silence. A
message with more than ``max_detections`` rows (a crowd, or clutter) is tracked in its
``max_detections`` rows nearest the robot; the rest are counted, and every snapshot says
how many were left out in the step before it and how near the nearest of them was, so
that the planner can tell a complete view of its surroundings from a partial one. Times
are in seconds, positions in metres in one fixed frame (``world``).
"""
from __future__ import annotations

import math
from bisect import bisect_left, bisect_right

import numpy as np
from scipy.optimize import linear_sum_assignment

from .tracker_config import COUNTERS, TrackerConfig
from .tracker_types import TrackState, DroppedDetections, IngestResult, Snapshot, TrackSnapshot

__all__ = ['COUNTERS', 'DroppedDetections', 'IngestResult', 'PedestrianTracker', 'Snapshot',
           'TrackerConfig', 'TrackSnapshot']

# Cost of a pair outside the gate; feasible costs (chi^2 + 2 ln S) are far below.
_INFEASIBLE = 1e6


class PedestrianTracker:
    """Tracks pedestrians from detection messages; answers per-step snapshots."""

    def __init__(self, config: TrackerConfig | None = None) -> None:
        self.config = config or TrackerConfig()
        self.counters = dict.fromkeys(COUNTERS, 0)
        self._events: dict[str, int] = {}  # counters raised by the call in progress
        self._tracks: list[TrackState] = []
        self._stamps: list[float] = []     # accepted message stamps still kept [s]
        # (stamp, rows left out) of the accepted messages over max_detections, oldest first
        self._left_out: list[tuple[float, DroppedDetections]] = []
        self._restart: list[float] = []    # consecutive far-back stamps: a restart? [s]
        self._next_id = 1
        self._keep = self._record_span(self.config)

    @staticmethod
    def _record_span(c: TrackerConfig) -> float:
        """Records older than this behind the newest stamp are never needed again [s]."""
        return (c.history_length - 1) * c.step_duration + c.max_missing_time + c.record_margin

    def reconfigure(self, config: TrackerConfig) -> None:
        """Track on with ``config`` from the next message; the tracks are kept, so the
        history's shape (``step_duration``, ``history_length``) cannot change."""
        old = self.config
        shape = (config.step_duration, config.history_length)
        if shape != (old.step_duration, old.history_length):
            raise ValueError('step_duration and history_length are fixed once tracking runs')
        self.config = config
        self._keep = self._record_span(config)

    @property
    def newest_stamp(self) -> float:
        """Stamp of the newest accepted detection message (-inf before the first) [s]."""
        return self._stamps[-1] if self._stamps else -math.inf

    # ------------------------------------------------------------------ input
    def add_detections(self, stamp: float, positions, now: float | None = None,
                       robot_xy=None) -> IngestResult:
        """Ingest one detection message: ``positions`` is (n, 2) world x, y [m];
        ``now`` the receiver's clock on the stamps' time base [s] (None: unknown);
        ``robot_xy`` the robot's position at the stamp [m] (None: unknown), which
        decides the rows kept of a message over ``max_detections``."""
        c = self.config
        self._events = {}
        self._count('messages')
        newest = self.newest_stamp
        if not math.isfinite(stamp):
            return self._dropped('bad_stamps')
        # a stamp from the future is not adopted as the newest: it would make every
        # good message after it look out of order
        if now is not None and stamp > now + c.future_tolerance:
            return self._dropped('future_stamps')
        z = np.asarray(positions, dtype=np.float64)
        if z.size == 0:
            z = np.zeros((0, 2))
        elif z.ndim != 2 or z.shape[1] != 2:
            raise ValueError(f'positions must have shape (n, 2), not {z.shape}')
        if stamp < newest - c.time_reset_threshold:
            if not self._restarted(stamp):
                return self._dropped('stamp_outliers')
            self._count('time_resets')
            self.reset()
        elif stamp < newest:
            return self._dropped('out_of_order')
        elif stamp == newest:
            return self._dropped('duplicate_stamps')
        self._restart = []
        self._count('detections', len(z))
        with np.errstate(invalid='ignore'):
            ok = np.all(np.isfinite(z) & (np.abs(z) <= c.max_abs_coordinate), axis=1)
        if not ok.all():
            self._count('invalid_detections', int((~ok).sum()))
            if not ok.any():
                # rows but not one detection: the stamp says nothing about pedestrians
                return self._dropped('invalid_messages')
            z = z[ok]
        self._stamps.append(stamp)
        if len(z) > c.max_detections:
            z = self._nearest_rows(stamp, z, robot_xy)
        self._step(stamp, z)
        return IngestResult(True, self._events)

    def _nearest_rows(self, stamp: float, z: np.ndarray, robot_xy) -> np.ndarray:
        """The ``max_detections`` rows of ``z`` nearest the robot (the first ones while
        its position is unknown); the others are counted and remembered for the
        snapshots. The people near the robot are the ones it can walk into: dropping the
        whole message instead left a large crowd's nearest people untracked."""
        n = self.config.max_detections
        robot = None if robot_xy is None else np.asarray(robot_xy, dtype=np.float64)
        if robot is None or robot.shape != (2,) or not np.all(np.isfinite(robot)):
            order, dist = np.arange(len(z)), None
        else:
            dist = np.hypot(*(z - robot).T)
            order = np.argsort(dist, kind='stable')     # stable: ties keep message order
        kept, left = order[:n], order[n:]
        # unknown robot position: the rows left out may be anyone, the nearest included
        nearest = 0.0 if dist is None else float(dist[left[0]])
        self._count('bursts')
        self._count('burst_detections_dropped', len(left))
        self._left_out.append((stamp, DroppedDetections(len(left), nearest)))
        return z[np.sort(kept)]

    def _restarted(self, stamp: float) -> bool:
        """Whether a stamp far before the newest completes ``reset_confirmations``
        consecutive, increasing, mutually close ones (a replay restarting) rather than
        being a lone outlier (a stamp of 0, a glitch)."""
        run = self._restart
        if run and run[-1] < stamp <= run[-1] + self.config.time_reset_threshold:
            run.append(stamp)
        else:
            self._restart = run = [stamp]
        return len(run) >= self.config.reset_confirmations

    def reset(self) -> None:
        """Forget every track (ids keep counting up, so none is reused)."""
        self._tracks = []
        self._stamps = []
        self._left_out = []
        self._restart = []

    def _dropped(self, reason: str) -> IngestResult:
        self._count(reason)
        return IngestResult(False, self._events)

    # ------------------------------------------------------------- processing
    def _step(self, t: float, z: np.ndarray) -> None:
        """One message at time ``t``: retire, associate, update, give birth, forget."""
        self._retire(t)
        live = [tr for tr in self._tracks if tr.dead_time == math.inf]
        confirmed = [tr for tr in live if tr.public_id]
        tentative = [tr for tr in live if not tr.public_id]
        free = np.arange(len(z))
        # confirmed tracks choose first, so tentative ones (often clutter) cannot steal
        n_missed = len(confirmed)
        for group in (confirmed, tentative):
            pairs = self._associate(group, t, z[free]) if group and len(free) else []
            if group is confirmed:
                n_missed -= len(pairs)
            free = np.delete(free, [j for _, j in pairs])
        z = self._clear_of_tracks(t, z[free], live)
        if n_missed and len(z):
            self._count('possible_teleports', min(n_missed, len(z)))
        if len(z):
            self._births(t, z, live)
        horizon = t - self._keep
        for tr in self._tracks:
            tr.prune(horizon)
        del self._stamps[:max(0, bisect_right(self._stamps, horizon) - 1)]
        while self._left_out and self._left_out[0][0] < horizon:
            self._left_out.pop(0)

    def _retire(self, t: float) -> None:
        """Mark tracks dead at ``t``; forget dead tentative ones at once (no snapshot lists
        them) and dead confirmed ones once no late snapshot can reach back to them."""
        c = self.config
        kept = []
        for tr in self._tracks:
            if tr.dead_time == math.inf:
                limit = c.max_missing_time if tr.public_id else c.tentative_missing_time
                if t - tr.last_seen > limit:
                    tr.dead_time = tr.last_seen + limit
                    if not tr.public_id:
                        continue
                    self._count('deaths')
            if t - tr.dead_time <= self._keep:
                kept.append(tr)
        self._tracks = kept

    def _predicted(self, group: list[TrackState], t: float):
        """Predicted states (m, 4) and per-axis covariances (m, 3) of ``group`` at ``t``."""
        X = np.array([tr.x for tr in group])
        P = np.array([tr.P for tr in group])
        dt = t - np.array([tr.rec_t[-1] for tr in group])
        q = self.config.acceleration_noise ** 2
        # F P F^T + Q for F = [[1, dt], [0, 1]] and white acceleration of density q
        cov = np.stack([P[:, 0] + 2 * dt * P[:, 1] + dt * dt * P[:, 2] + q * dt ** 3 / 3,
                        P[:, 1] + dt * P[:, 2] + q * dt * dt / 2,
                        P[:, 2] + q * dt], axis=1)
        X[:, :2] += X[:, 2:] * dt[:, None]
        return X, cov

    def _associate(self, group: list[TrackState], t: float, z: np.ndarray
                   ) -> list[tuple[int, int]]:
        """Gated Hungarian assignment of detections ``z`` to ``group``, then the updates.

        Returns the (track, detection) index pairs that were assigned.
        """
        c = self.config
        X, cov = self._predicted(group, t)
        S = cov[:, 0] + c.measurement_noise ** 2                 # innovation variance
        d = z[None, :, :] - X[:, None, :2]
        e2 = np.einsum('ijk,ijk->ij', d, d)                       # squared distance [m^2]
        m2 = e2 / S[:, None]                                      # squared Mahalanobis
        feasible = (m2 <= c.gate_chi2) & (e2 <= c.max_gate_distance ** 2)
        rows = np.flatnonzero(feasible.any(axis=1))
        cols = np.flatnonzero(feasible.any(axis=0))
        if not len(rows) or not len(cols):
            return []
        # negative log-likelihood of a Gaussian innovation: an uncertain track does not
        # win a detection merely because its gate is wide
        cost = m2 + 2.0 * np.log(S)[:, None]
        cost = np.where(feasible, cost, _INFEASIBLE)[np.ix_(rows, cols)]
        r, k = linear_sum_assignment(cost)
        keep = cost[r, k] < _INFEASIBLE
        ti, dj = rows[r[keep]], cols[k[keep]]
        self._update(group, t, ti, z[dj], X[ti], cov[ti], S[ti])
        return list(zip(ti.tolist(), dj.tolist()))

    def _update(self, group: list[TrackState], t: float, idx: np.ndarray, z: np.ndarray,
                X: np.ndarray, cov: np.ndarray, S: np.ndarray) -> None:
        """Kalman updates of ``group[idx]`` with detections ``z`` (predicted X, cov, S)."""
        k0, k1 = cov[:, 0] / S, cov[:, 1] / S                   # gains, position / velocity
        y = z - X[:, :2]
        X[:, :2] += k0[:, None] * y
        X[:, 2:] += k1[:, None] * y
        P = np.stack([(1 - k0) * cov[:, 0], (1 - k0) * cov[:, 1], cov[:, 2] - k1 * cov[:, 1]],
                     axis=1)
        confirm_hits = self.config.confirm_hits
        for i, x, p in zip(idx.tolist(), X, P):
            tr = group[i]
            tr.x, tr.P, tr.last_seen = x, p, t
            tr.rec_t.append(t)
            tr.rec_x.append(x)
            tr.hits += 1
            if not tr.public_id and tr.hits >= confirm_hits:
                self._confirm(tr, t)

    def _clear_of_tracks(self, t: float, z: np.ndarray, live: list[TrackState]) -> np.ndarray:
        """Unassigned detections ``z`` not within birth_min_distance of a live track.

        The others are a track's own detection that fell just outside its gate, or a
        double detection: a new track there would be a duplicate.
        """
        c = self.config
        if not len(z) or not live or c.birth_min_distance <= 0:
            return z
        X, _ = self._predicted(live, t)
        d2 = ((z[:, None, :] - X[None, :, :2]) ** 2).sum(axis=2).min(axis=1)
        near = d2 < c.birth_min_distance ** 2
        if near.any():
            self._count('births_suppressed', int(near.sum()))
        return z[~near]

    def _births(self, t: float, z: np.ndarray, live: list[TrackState]) -> None:
        """Start tentative tracks on unassigned detections ``z`` (already clear of others)."""
        c = self.config
        room = max(0, c.max_tracks - len(live))
        if len(z) > room:
            self._count('births_refused', len(z) - room)
            z = z[:room]
        for row in z:
            tr = TrackState(t, row, c.measurement_noise ** 2, c.initial_velocity_std ** 2)
            self._tracks.append(tr)
            self._count('births')
            if c.confirm_hits <= 1:
                self._confirm(tr, t)

    def _confirm(self, tr: TrackState, t: float) -> None:
        tr.public_id = self._next_id
        tr.confirm_time = t
        self._next_id += 1
        self._count('confirmed')

    # ----------------------------------------------------------------- output
    def snapshot(self, stamp: float, robot_xy) -> Snapshot:
        """Confirmed tracks alive at ``stamp`` within the sensory radius of ``robot_xy``.

        Uses only detections stamped up to ``stamp``; sorted by id.
        """
        c = self.config
        robot = np.asarray(robot_xy, dtype=np.float64).reshape(2)
        if not (math.isfinite(stamp) and np.all(np.isfinite(robot))):
            raise ValueError('snapshot stamp and robot position must be finite')
        self._events = {}
        latest = self._latest_before(stamp)
        if stamp - latest > c.silence_timeout:
            self._count('silences')
        if self.newest_stamp - stamp > c.record_margin:
            self._count('late_snapshots')
        out = Snapshot(stamp, latest if math.isfinite(latest) else math.nan,
                       events=self._events, dropped=self._dropped_before(stamp))
        sample_t = stamp - c.step_duration * np.arange(c.history_length - 1, -1, -1)
        for tr in self._tracks:
            if tr.confirm_time > stamp:
                continue
            k = bisect_right(tr.rec_t, stamp)
            if k == 0:
                continue
            t_last = tr.rec_t[k - 1]
            if stamp - t_last > c.max_missing_time:
                continue
            x_last = tr.rec_x[k - 1]
            position = x_last[:2] + x_last[2:] * (stamp - t_last)
            if np.linalg.norm(position - robot) > c.sensory_radius:
                continue
            # the records from the one before the oldest sample on are all it takes
            j = max(0, bisect_left(tr.rec_t, sample_t[0], 0, k) - 1)
            hist, valid = self._resample(np.array(tr.rec_t[j:k]), np.array(tr.rec_x[j:k]),
                                         sample_t)
            hist[-1] = position
            out.tracks.append(TrackSnapshot(tr.public_id, position, x_last[2:].copy(),
                                            hist, valid, t_last))
        out.tracks.sort(key=lambda s: s.track_id)
        return out

    def _resample(self, rt: np.ndarray, rx: np.ndarray, ts: np.ndarray):
        """Record positions at times ``ts``: interpolated inside, extrapolated outside."""
        gap = self.config.max_interp_gap
        hist = np.stack([np.interp(ts, rt, rx[:, 0]), np.interp(ts, rt, rx[:, 1])], axis=1)
        hi = np.minimum(np.searchsorted(rt, ts, side='left'), len(rt) - 1)  # record >= ts
        lo = np.maximum(hi - 1, 0)
        # observed where the bracketing records are at most one gap apart (or exact)
        valid = (rt[hi] == ts) | (rt[hi] - rt[lo] <= gap)
        # after the newest record (coasting): extrapolate with its velocity; observed
        # only while the gap is short (the next mocap frame is merely not there yet)
        late = ts > rt[-1]
        hist[late] = rx[-1, :2] + rx[-1, 2:] * (ts[late] - rt[-1])[:, None]
        valid[late] = ts[late] - rt[-1] <= gap
        # before the track existed: walk back from its first record at its newest velocity
        early = ts < rt[0]
        hist[early] = rx[0, :2] + rx[-1, 2:] * (ts[early] - rt[0])[:, None]
        valid[early] = False
        return hist, valid

    def _dropped_before(self, stamp: float) -> DroppedDetections:
        """Rows left out of the messages stamped in (stamp - step_duration, stamp]: a
        function of the stamps, so that replays agree whenever the snapshots come."""
        total = DroppedDetections()
        for t, dropped in self._left_out:
            if stamp - self.config.step_duration < t <= stamp:
                total = total.merged(dropped)
        return total

    def _latest_before(self, stamp: float) -> float:
        """Newest accepted message stamp at or before ``stamp`` (-inf if none kept)."""
        k = bisect_right(self._stamps, stamp)
        return self._stamps[k - 1] if k else -math.inf

    def _count(self, name: str, n: int = 1) -> None:
        """Raise a counter, in the totals and in the current call's events."""
        self.counters[name] += n
        self._events[name] = self._events.get(name, 0) + n

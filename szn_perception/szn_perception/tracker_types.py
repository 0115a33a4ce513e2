"""What the tracker answers and what it keeps per track (ROS-free): the snapshot of one
walking step (:class:`Snapshot`, :class:`TrackSnapshot`, :class:`DroppedDetections`),
the fate of one detection message (:class:`IngestResult`) and a track's filter state and
update records (:class:`TrackState`, internal to :mod:`szn_perception.tracker`). Times in
seconds, positions in metres in the tracking frame."""
from __future__ import annotations

import math
from bisect import bisect_right
from dataclasses import dataclass, field

import numpy as np


@dataclass
class TrackSnapshot:
    """One confirmed pedestrian at a snapshot time (world frame)."""

    track_id: int               # stable public id, from 1, never reused [-]
    position: np.ndarray        # (2,) filtered position at the snapshot time [m]
    velocity: np.ndarray        # (2,) filtered velocity [m/s]
    history: np.ndarray         # (n, 2) positions one step apart, oldest first, last = position
    history_valid: np.ndarray   # (n,) bool: observed (True) or filled (False)
    last_seen: float            # time of the last detection associated with it [s]


@dataclass(frozen=True)
class DroppedDetections:
    """Detection rows left untracked beyond ``max_detections``, over some messages."""

    count: int = 0                          # rows left out [-]
    # the nearest of them to the robot (inf: none; 0: the robot's position was unknown,
    # so the rows were not chosen by distance) [m]
    nearest: float = math.inf

    def merged(self, other: DroppedDetections) -> DroppedDetections:
        return DroppedDetections(self.count + other.count, min(self.nearest, other.nearest))


@dataclass
class Snapshot:
    """The tracker's answer for one walking step."""

    stamp: float                            # the snapshot time [s]
    latest_detection_stamp: float           # newest detection message used, NaN if none [s]
    tracks: list[TrackSnapshot] = field(default_factory=list)   # sorted by id
    events: dict[str, int] = field(default_factory=dict)        # counters raised by this call
    # rows left out of the messages stamped in the step_duration up to ``stamp``
    dropped: DroppedDetections = field(default_factory=DroppedDetections)


@dataclass
class IngestResult:
    """What happened to one detection message."""

    accepted: bool                          # False: dropped whole (stamp problems)
    events: dict[str, int] = field(default_factory=dict)        # counters raised by it


class TrackState:
    """Filter state and update records of one track (internal to the tracker)."""

    __slots__ = ('public_id', 'hits', 'confirm_time', 'x', 'P', 'last_seen', 'dead_time',
                 'rec_t', 'rec_x')

    def __init__(self, t: float, z: np.ndarray, r: float, v_var: float) -> None:
        self.public_id = 0                          # 0 until confirmed
        self.hits = 1
        self.confirm_time = math.inf
        self.x = np.array([z[0], z[1], 0.0, 0.0])   # px, py, vx, vy
        self.P = np.array([r, 0.0, v_var])          # per-axis cov. (pp, pv, vv)
        self.last_seen = t
        self.dead_time = math.inf
        self.rec_t = [t]                            # update times [s]
        self.rec_x = [self.x.copy()]                # posterior states at those times

    def prune(self, before: float) -> None:
        """Forget records older than ``before`` but always keep the newest."""
        k = min(bisect_right(self.rec_t, before), len(self.rec_t) - 1)
        if k > 0:
            del self.rec_t[:k]
            del self.rec_x[:k]

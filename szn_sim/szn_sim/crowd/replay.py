"""Replay of the real UNIV test trajectories (ETH/UCY), non-reactive.

The recording (``univ/test`` of the leave-one-out splits: students001, students003) is
translated so that its bounding box is centred on the scene and cropped to the scene's
area: a pedestrian outside the area is not reported (ids stay stable when it comes
back). A window of ``duration`` seconds is chosen whose mean number of pedestrians in
the area is closest to ``n_pedestrians`` (ties broken at random); UNIV is dense (13 to
75 people at once), so when even the sparsest window has more, a random subset of its
tracks is kept so that the mean is about ``n_pedestrians``. ``start`` [s] fixes the
window's start instead (with several recordings, the best-matching one that long).
Positions between the 0.4 s annotations are linearly interpolated; velocities are those
of the current segment.

The robot is always invisible to a replay: recorded people cannot react to it.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from szn_planner.data.eth_ucy import DataError, FRAME_STEP, LoadReport, read_tracks, \
    split_files, STEP_DURATION, Track

from .base import check_positive, Crowd
from .scene import Scene

HELD_OUT = 'univ'
SPLIT = 'test'


def default_data_dir() -> Path:
    """The ETH/UCY folder ``szn doctor`` checks: $SZN_DATA_DIR, else the workspace's
    data/eth_ucy (the current folder where env.sh was not sourced, as szn eval)."""
    from szn_util.workspace import default_data_dir as doctor_default, workspace_root
    return doctor_default(workspace_root() or Path.cwd())


class ReplayCrowd(Crowd):
    """Recorded pedestrians played back in the scene."""

    kind = 'replay'

    def __init__(self, n_pedestrians: int, rng: np.random.Generator, scene: Scene,
                 robot_visible: bool = False, data_dir: str | Path | None = None,
                 files: list[str | Path] | None = None, duration: float = 40.0,
                 start: float | None = None) -> None:
        if robot_visible:
            raise ValueError('replay is non-reactive: the robot is always invisible to '
                             'recorded pedestrians; pass robot_visible=False')
        if scene.scripted:
            raise ValueError(f'scene {scene.name!r} scripts its pedestrians; a replay takes '
                             'them from the recording')
        super().__init__(scene, False)
        n = int(check_positive('n_pedestrians', n_pedestrians, integer=True))
        duration = check_positive('duration', duration)
        if start is not None and (not np.isfinite(start) or start < 0):
            raise ValueError(f'start: expected a time >= 0 into the recording [s], got {start}')
        paths = [Path(f) for f in files] if files else self._test_files(data_dir)
        window = max(1, round(duration / STEP_DURATION))
        best: list[tuple[float, int, int]] = []   # (score, file index, start frame index)
        recordings = []
        for k, path in enumerate(paths):
            tracks = read_tracks(path, LoadReport())
            if not tracks:
                raise ValueError(f'{path}: no pedestrian tracks')
            recordings.append(self._place(tracks))
            counts = recordings[-1][2].sum(axis=0)
            w = min(window, len(counts))
            means = np.convolve(counts, np.ones(w) / w, mode='valid')
            best += [(abs(m - n), k, s) for s, m in enumerate(means)
                     if start is None or s == round(start / STEP_DURATION)]
        if not best:
            raise ValueError(f'start {start} s is past the end of every recording')
        top = min(b[0] for b in best)
        near = [b for b in best if b[0] <= top + 0.5]
        _, k, start = near[int(rng.integers(len(near)))]
        tracks, frames, inside = recordings[k]
        w = min(window, len(frames) - start)
        keep = self._thin(inside[:, start:start + w], n, rng)
        self.source = str(paths[k])
        self._tracks = [tracks[i] for i in keep]
        self._frame0 = float(frames[start])
        self._update(0.0)

    @staticmethod
    def _test_files(data_dir) -> list[Path]:
        root = Path(data_dir) if data_dir else default_data_dir()
        try:
            return split_files(root, HELD_OUT, SPLIT)
        except DataError as exc:
            raise ValueError(f'replay: {exc}') from None

    def _place(self, tracks: list[Track]):
        """Translate the recording onto the scene; presence in the area per frame."""
        xy = np.concatenate([t.xy for t in tracks])
        lo, hi = self.scene.bounds
        shift = 0.5 * (lo + hi) - 0.5 * (xy.min(axis=0) + xy.max(axis=0))
        placed = [Track(t.scene, t.ped_id, t.first_frame, t.xy + shift) for t in tracks]
        first = min(t.first_frame for t in placed)
        last = max(t.frame_at(len(t.xy) - 1) for t in placed)
        frames = np.arange(first, last + 1, FRAME_STEP)
        inside = np.zeros((len(placed), len(frames)), dtype=bool)
        for i, t in enumerate(placed):
            j = (t.first_frame - first) // FRAME_STEP
            inside[i, j:j + len(t.xy)] = self.scene.contains(t.xy)
        return placed, frames, inside

    @staticmethod
    def _thin(inside: np.ndarray, n: int, rng: np.random.Generator) -> np.ndarray:
        """Tracks seen in the window; a random subset whose mean count is nearest n."""
        seen = np.flatnonzero(inside.any(axis=1))
        order = rng.permutation(seen)
        means = np.cumsum(inside[order].mean(axis=1))
        k = int(np.argmin(np.abs(means - n))) + 1
        return np.sort(order[:k])

    def _update(self, time: float) -> None:
        """Positions, velocities and ids of the pedestrians in the area at ``time`` [s]."""
        frame = self._frame0 + time / STEP_DURATION * FRAME_STEP
        pos, vel, ids = [], [], []
        for t in self._tracks:
            u = (frame - t.first_frame) / FRAME_STEP  # fractional index into the track
            if u < 0 or u > len(t.xy) - 1:
                continue
            i = min(int(u), len(t.xy) - 2) if len(t.xy) > 1 else 0
            a, b = t.xy[i], t.xy[min(i + 1, len(t.xy) - 1)]
            p = a + (u - i) * (b - a)
            if not self.scene.contains(p):
                continue
            pos.append(p)
            vel.append((b - a) / STEP_DURATION)
            ids.append(t.ped_id)
        self._pos = np.array(pos, dtype=float).reshape(-1, 2)
        self._vel = np.array(vel, dtype=float).reshape(-1, 2)
        self._ids = np.array(ids, dtype=np.int64)

    def _advance(self, dt: float, robot) -> None:
        self._update(self.time + dt)  # robot is None: replays never see it

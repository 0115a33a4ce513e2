"""ETH/UCY trajectories as SZN samples (paper Sec. IX-A, issue "SZN learning").

File format (see the dataset README): tab-separated ``frame_id ped_id x y``, one row per
pedestrian and annotated frame, consecutive frames of a pedestrian 10 frame ids apart,
one step = 0.4 s. Caveat: ``biwi_eth`` was resampled so that one of its steps is about
0.67 s of real time (its pedestrians look ~1.7x too fast); like published results we use
the files unchanged.

A sample is one pedestrian taken as the ego agent at step t:

- ``past``: its positions at t-7 .. t (8 points, oldest first; the last one is t);
- ``future``: its positions at t+1 .. t+8 (8 points);
- ``goal``: the last point of its whole track (the paper's "final destination");
- ``neighbours``: every other pedestrian present over the whole window t-7 .. t+8 and
  within ``radius`` (4 m) of the ego at t, with their past and future;

all relative to the ego position at t (translation only, no scaling or rotation).
"""
from __future__ import annotations

import hashlib
import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

FRAME_STEP = 10        # frame ids between consecutive annotations of a pedestrian
STEP_DURATION = 0.4    # [s] per annotation step
N_PAST = 8             # observed points t-7 .. t
N_FUTURE = 8           # predicted points t+1 .. t+8
SENSORY_RADIUS = 4.0   # [m]


class DataError(RuntimeError):
    """The data folder or a split is missing or unusable; the message says which."""


@dataclass
class LoadReport:
    """What was read, and the bad data that was counted and skipped instead of crashing."""

    files: dict[str, str] = field(default_factory=dict)   # path -> sha256
    rows: int = 0
    malformed_rows: int = 0      # not 4 numeric fields
    non_finite_rows: int = 0     # NaN or inf coordinates
    duplicate_rows: int = 0      # same pedestrian and frame twice
    track_gaps: int = 0          # a pedestrian's frames not FRAME_STEP apart (track split)
    short_tracks: int = 0        # tracks shorter than one sample window
    samples: int = 0

    def as_dict(self) -> dict:
        """Plain-JSON form, for training cards and eval reports."""
        return dict(self.__dict__)


@dataclass
class Track:
    """One pedestrian's contiguous track in one scene file."""

    scene: str
    ped_id: int
    first_frame: int
    xy: np.ndarray  # (n, 2) [m]

    def frame_at(self, index: int) -> int:
        return self.first_frame + FRAME_STEP * index


def sha256_file(path: Path) -> str:
    """SHA-256 of a file, recorded in training cards so results trace to exact data."""
    return hashlib.sha256(path.read_bytes()).hexdigest()


def split_files(data_dir: Path, heldout: str, split: str) -> list[Path]:
    """The files of ``split`` (train/val/test) for the leave-one-out split ``heldout``."""
    data_dir = Path(data_dir)
    meta = data_dir / 'splits.json'
    if not meta.is_file():
        raise DataError(f'{meta} not found: pass --data-dir pointing at the eth_ucy folder '
                        f'(the one with splits.json), or set SZN_DATA_DIR')
    splits = json.loads(meta.read_text())['splits']
    if heldout not in splits:
        raise DataError(f'unknown held-out scene {heldout!r}; choose one of {sorted(splits)}')
    if split not in splits[heldout]:
        raise DataError(f'split {split!r} not in {sorted(splits[heldout])}')
    files = [data_dir / rel for rel in splits[heldout][split]]
    missing = [str(f) for f in files if not f.is_file()]
    if missing:
        raise DataError(f'missing data files: {missing}')
    return files


def read_tracks(path: Path, report: LoadReport) -> list[Track]:
    """Parse one scene file into contiguous tracks, counting bad rows in ``report``."""
    rows: dict[int, dict[int, tuple[float, float]]] = {}
    text = Path(path).read_text(encoding='utf-8', errors='replace')
    report.files[str(path)] = hashlib.sha256(text.encode('utf-8')).hexdigest()
    for line in text.splitlines():
        if not line.strip():
            continue
        report.rows += 1
        parts = line.split()
        try:
            if len(parts) != 4:
                raise ValueError
            frame_f, ped_f, x, y = (float(p) for p in parts)
            frame, ped = int(frame_f), int(ped_f)
            if frame != frame_f or ped != ped_f:
                raise ValueError
        except ValueError:
            report.malformed_rows += 1
            continue
        if not (math.isfinite(x) and math.isfinite(y)):
            report.non_finite_rows += 1
            continue
        per_ped = rows.setdefault(ped, {})
        if frame in per_ped:
            report.duplicate_rows += 1
            continue
        per_ped[frame] = (x, y)
    scene = Path(path).stem
    tracks = []
    for ped, frames in rows.items():
        ordered = sorted(frames)
        start = 0
        for i in range(1, len(ordered) + 1):
            if i == len(ordered) or ordered[i] - ordered[i - 1] != FRAME_STEP:
                if i < len(ordered):
                    report.track_gaps += 1
                seg = ordered[start:i]
                tracks.append(Track(scene, ped, seg[0],
                                    np.array([frames[f] for f in seg], dtype=np.float64)))
                start = i
    return tracks


@dataclass
class SampleSet:
    """Stacked samples of one split, ego-relative. Arrays are float64 [m].

    ``nbr_*`` are flat over all (sample, neighbour) pairs; ``nbr_owner[j]`` is the
    sample that neighbour j belongs to.
    """

    past: np.ndarray          # (S, 8, 2)
    future: np.ndarray        # (S, 8, 2)
    goal: np.ndarray          # (S, 2)
    nbr_past: np.ndarray      # (P, 8, 2)
    nbr_future: np.ndarray    # (P, 8, 2)
    nbr_owner: np.ndarray     # (P,) int64
    scene: np.ndarray         # (S,) str
    frame: np.ndarray         # (S,) int64, frame id at t
    ped_id: np.ndarray        # (S,) int64
    nbr_ped_id: np.ndarray    # (P,) int64

    def __len__(self) -> int:
        return len(self.past)

    @property
    def n_neighbours(self) -> np.ndarray:
        return np.bincount(self.nbr_owner, minlength=len(self))


def build_samples(tracks: list[Track], report: LoadReport,
                  radius: float = SENSORY_RADIUS) -> SampleSet:
    """Every window of N_PAST + N_FUTURE steps of every track, with its neighbours."""
    window = N_PAST + N_FUTURE
    # frame -> [(track, index in track)] for the neighbour search, per scene
    by_frame: dict[tuple[str, int], list[tuple[int, int]]] = {}
    for k, tr in enumerate(tracks):
        for i in range(len(tr.xy)):
            by_frame.setdefault((tr.scene, tr.frame_at(i)), []).append((k, i))
    out: dict[str, list] = {key: [] for key in (
        'past', 'future', 'goal', 'nbr_past', 'nbr_future', 'nbr_owner', 'scene', 'frame',
        'ped_id', 'nbr_ped_id')}
    for k, tr in enumerate(tracks):
        if len(tr.xy) < window:
            report.short_tracks += 1
            continue
        for i in range(N_PAST - 1, len(tr.xy) - N_FUTURE):
            s = len(out['past'])
            origin = tr.xy[i]
            out['past'].append(tr.xy[i - N_PAST + 1:i + 1] - origin)
            out['future'].append(tr.xy[i + 1:i + 1 + N_FUTURE] - origin)
            out['goal'].append(tr.xy[-1] - origin)
            out['scene'].append(tr.scene)
            out['frame'].append(tr.frame_at(i))
            out['ped_id'].append(tr.ped_id)
            for k2, j in by_frame[(tr.scene, tr.frame_at(i))]:
                if k2 == k:
                    continue
                other = tracks[k2]
                if j - N_PAST + 1 < 0 or j + N_FUTURE >= len(other.xy):
                    continue  # not present over the whole window
                if np.linalg.norm(other.xy[j] - origin) > radius:
                    continue
                out['nbr_past'].append(other.xy[j - N_PAST + 1:j + 1] - origin)
                out['nbr_future'].append(other.xy[j + 1:j + 1 + N_FUTURE] - origin)
                out['nbr_owner'].append(s)
                out['nbr_ped_id'].append(other.ped_id)
    report.samples += len(out['past'])

    def arr(key, shape, dtype=np.float64):
        return np.asarray(out[key], dtype=dtype).reshape(shape)

    return SampleSet(
        past=arr('past', (-1, N_PAST, 2)), future=arr('future', (-1, N_FUTURE, 2)),
        goal=arr('goal', (-1, 2)), nbr_past=arr('nbr_past', (-1, N_PAST, 2)),
        nbr_future=arr('nbr_future', (-1, N_FUTURE, 2)),
        nbr_owner=arr('nbr_owner', (-1,), np.int64), scene=np.asarray(out['scene'], dtype=str),
        frame=arr('frame', (-1,), np.int64), ped_id=arr('ped_id', (-1,), np.int64),
        nbr_ped_id=arr('nbr_ped_id', (-1,), np.int64))


def load_split(data_dir: Path, heldout: str, split: str,
               radius: float = SENSORY_RADIUS) -> tuple[SampleSet, LoadReport]:
    """Read every file of a split and build its samples; the report counts bad data."""
    report = LoadReport()
    tracks: list[Track] = []
    for path in split_files(data_dir, heldout, split):
        tracks += read_tracks(path, report)
    return build_samples(tracks, report, radius), report

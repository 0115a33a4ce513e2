"""The tracker's parameters (the config and the node's parameter table) and the names of its
diagnostic counters (ROS-free)."""
from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace

from szn_util.parameters import Param

# Names of the diagnostic counters, in the order they are reported.
COUNTERS = (
    'messages',              # detection messages received
    'detections',            # detection rows received
    'invalid_detections',    # rows dropped: NaN/inf or beyond max_abs_coordinate
    'bad_stamps',            # messages dropped: non-finite stamp
    'out_of_order',          # messages dropped: stamp older than the newest seen
    'future_stamps',         # messages dropped: stamp beyond the clock + future_tolerance
    'stamp_outliers',        # messages dropped: stamp far before the newest, not (yet)
                             # confirmed as a restart by reset_confirmations messages
    'invalid_messages',      # messages dropped: rows, but none valid (all NaN, say)
    'duplicate_stamps',      # messages dropped: stamp equal to the newest seen
    'time_resets',           # stamps jumped back by more than time_reset_threshold
    'bursts',                # messages with more than max_detections rows (no births)
    'possible_teleports',    # a confirmed track missed while a detection fell outside
                             # every gate (a jump, or a birth during an occlusion)
    'births_suppressed',     # unassigned detections next to a live track (gate misses,
                             # double detections): no birth there
    'births_refused',        # births refused because max_tracks tracks exist
    'births',                # tentative tracks started
    'confirmed',             # tracks confirmed (given a public id)
    'deaths',                # confirmed tracks that died
    'silences',              # snapshots with no detection for silence_timeout
    'late_snapshots',        # snapshots older than the kept records (history truncated)
)


@dataclass(frozen=True)
class TrackerConfig:
    """Tracker parameters (SI units); the node's YAML mirrors these names."""

    step_duration: float = 0.4          # history sample period (the walking step) [s]
    history_length: int = 8             # samples per history, the last at the snapshot [-]
    sensory_radius: float = 4.0         # only tracks this close to the robot are output [m]
    measurement_noise: float = 0.02     # std of a detection's x and y [m]
    acceleration_noise: float = 1.0     # std of the white acceleration noise [m/s^2/sqrt(Hz)]
    initial_velocity_std: float = 1.5   # prior std of a new track's velocity [m/s]
    gate_chi2: float = 13.8             # Mahalanobis gate, chi^2 2 dof (99.9 %) [-]
    max_gate_distance: float = 2.0      # hard cap on the gate whatever the covariance [m]
    confirm_hits: int = 3               # associated detections to confirm a track [-]
    tentative_missing_time: float = 0.25  # a tentative track dies after this unseen [s]
    max_missing_time: float = 1.0       # a confirmed track dies after this unseen [s]
    max_interp_gap: float = 0.2         # history samples in larger gaps are not valid [s]
    max_detections: int = 100           # more rows than this in one message: a burst [-]
    max_tracks: int = 200               # live tracks (tentative included) at most [-]
    birth_min_distance: float = 0.2     # no birth this close to a live track [m]
    max_abs_coordinate: float = 1.0e4   # rows farther than this from the origin are junk [m]
    silence_timeout: float = 0.5        # no detection for this long at a snapshot: silence [s]
    time_reset_threshold: float = 2.0   # stamps going back more than this reset the tracks [s]
    reset_confirmations: int = 3        # ... once this many in a row agree (else dropped) [-]
    future_tolerance: float = 0.5       # stamps beyond the clock + this are dropped [s]
    record_margin: float = 1.0          # records kept beyond what the history needs [s]

    def __post_init__(self) -> None:
        positive = ('step_duration', 'sensory_radius', 'measurement_noise',
                    'acceleration_noise', 'initial_velocity_std', 'gate_chi2',
                    'max_gate_distance', 'tentative_missing_time', 'max_missing_time',
                    'max_interp_gap', 'max_abs_coordinate', 'silence_timeout',
                    'time_reset_threshold', 'future_tolerance')
        for name in positive:
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f'{name} must be finite and > 0, not {value!r}')
        for name in ('history_length', 'confirm_hits', 'max_detections', 'max_tracks',
                     'reset_confirmations'):
            if int(getattr(self, name)) < 1:
                raise ValueError(f'{name} must be >= 1, not {getattr(self, name)!r}')
        if not (self.birth_min_distance >= 0 and self.record_margin >= 0):
            raise ValueError('birth_min_distance and record_margin must be >= 0')

    @classmethod
    def names(cls) -> tuple[str, ...]:
        """The parameter names, in declaration order."""
        return tuple(f.name for f in fields(cls))


# The node's parameters that configure the tracker core: TrackerConfig's fields, in order,
# with units and ranges. The history's shape (step_duration, history_length) is fixed
# once tracks exist; every other field may change while the node runs.
_D = TrackerConfig()
INF = math.inf
TRACKER_PARAMETERS = (
    Param('step_duration', _D.step_duration, 'history sample period, the walking step [s]',
          (0.05, 5.0)),
    Param('history_length', _D.history_length, 'samples per track history, oldest first, '
          'the last at the snapshot', (2, 100)),
    Param('sensory_radius', _D.sensory_radius, 'only pedestrians this close to the robot '
          'are published [m]', (0.1, 1e3), live=True),
    Param('measurement_noise', _D.measurement_noise, 'std of a detection x and y [m]',
          (1e-4, 10.0), live=True),
    Param('acceleration_noise', _D.acceleration_noise, 'std of the white acceleration '
          'driving the constant-velocity model [m/s^2/sqrt(Hz)]', (1e-3, 100.0), live=True),
    Param('initial_velocity_std', _D.initial_velocity_std, 'prior std of a new track '
          'velocity [m/s]', (1e-3, 100.0), live=True),
    Param('gate_chi2', _D.gate_chi2, 'Mahalanobis gate (chi^2, 2 dof) of a detection to a '
          'track', (0.1, 1e3), live=True),
    Param('max_gate_distance', _D.max_gate_distance, 'hard cap of the gate whatever the '
          'covariance [m]', (0.01, 100.0), live=True),
    Param('confirm_hits', _D.confirm_hits, 'associated detections before a track is '
          'confirmed and published', (1, 1000), live=True),
    Param('tentative_missing_time', _D.tentative_missing_time, 'an unconfirmed track dies '
          'after this long unseen [s]', (1e-3, 60.0), live=True),
    Param('max_missing_time', _D.max_missing_time, 'a confirmed track dies after this long '
          'unseen [s]', (1e-3, 600.0), live=True),
    Param('max_interp_gap', _D.max_interp_gap, 'history samples in a gap between detections '
          'longer than this are flagged not observed [s]', (1e-3, 60.0), live=True),
    Param('max_detections', _D.max_detections, 'a message with more rows is a burst: it '
          'updates tracks, no births', (1, 100000), live=True),
    Param('max_tracks', _D.max_tracks, 'live tracks (tentative included) at most',
          (1, 100000), live=True),
    Param('birth_min_distance', _D.birth_min_distance, 'no new track this close to a live '
          'one [m]', (0.0, 10.0), live=True),
    Param('max_abs_coordinate', _D.max_abs_coordinate, 'detections farther than this from '
          'the origin are dropped [m]', (1.0, 1e9), live=True),
    Param('silence_timeout', _D.silence_timeout, 'no detection for this long at a snapshot '
          'is reported as silence [s]', (1e-3, 600.0), live=True),
    Param('time_reset_threshold', _D.time_reset_threshold, 'detection stamps going back '
          'more than this reset the tracker [s]', (1e-3, 1e6), live=True),
    Param('reset_confirmations', _D.reset_confirmations, '... once this many consecutive '
          'messages agree on the new time; fewer are dropped as outliers (a stamp of 0, '
          'say)', (1, 1000), live=True),
    Param('future_tolerance', _D.future_tolerance, 'detections stamped later than the node '
          'clock plus this are dropped (not adopted as the newest stamp) [s]', (1e-3, 1e6),
          live=True),
    Param('record_margin', _D.record_margin, 'how late a snapshot may come after newer '
          'detections [s]', (0.0, 600.0), live=True),
)


def tracker_config(values: dict) -> TrackerConfig:
    """The TrackerConfig of parameter values (other keys ignored); ValueError when they
    break its rules."""
    return replace(TrackerConfig(), **{k: values[k] for k in TrackerConfig.names()
                                       if k in values})

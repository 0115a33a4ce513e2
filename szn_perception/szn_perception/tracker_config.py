"""The tracker's parameters (the config, the node's own settings and their parameter
table) and the names of its diagnostic counters (ROS-free)."""
from __future__ import annotations

from dataclasses import dataclass, fields

from szn_util.parameters import from_values, param, table, validate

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
    'bursts',                # messages with more than max_detections rows
    'burst_detections_dropped',  # rows of those beyond the max_detections nearest the
                             # robot: left untracked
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
    """Tracker parameters (SI units): each field is the ``pedestrian_tracker`` parameter of
    its name, declared here (:func:`szn_util.parameters.param`) and checked against its
    range. The history's shape (step_duration, history_length) is fixed once tracks
    exist; every other field may change while the node runs."""

    step_duration: float = param(0.4, 'history sample period, the walking step [s]',
                                 (0.05, 5.0))
    history_length: int = param(8, 'samples per track history, oldest first, the last at '
                                'the snapshot', (2, 100))
    sensory_radius: float = param(4.0, 'only pedestrians this close to the robot are '
                                  'published [m]', (0.1, 1e3), live=True)
    measurement_noise: float = param(0.02, 'std of a detection x and y [m]', (1e-4, 10.0),
                                     live=True)
    acceleration_noise: float = param(1.0, 'std of the white acceleration driving the '
                                      'constant-velocity model [m/s^2/sqrt(Hz)]',
                                      (1e-3, 100.0), live=True)
    initial_velocity_std: float = param(1.5, 'prior std of a new track velocity [m/s]',
                                        (1e-3, 100.0), live=True)
    # 13.8: 99.9 % of chi^2 with 2 dof
    gate_chi2: float = param(13.8, 'Mahalanobis gate (chi^2, 2 dof) of a detection to a '
                             'track', (0.1, 1e3), live=True)
    max_gate_distance: float = param(2.0, 'hard cap of the gate whatever the covariance [m]',
                                     (0.01, 100.0), live=True)
    confirm_hits: int = param(3, 'associated detections before a track is confirmed and '
                              'published', (1, 1000), live=True)
    tentative_missing_time: float = param(0.25, 'an unconfirmed track dies after this long '
                                          'unseen [s]', (1e-3, 60.0), live=True)
    max_missing_time: float = param(1.0, 'a confirmed track dies after this long unseen [s]',
                                    (1e-3, 600.0), live=True)
    max_interp_gap: float = param(0.2, 'history samples in a gap between detections longer '
                                  'than this are flagged not observed [s]', (1e-3, 60.0),
                                  live=True)
    max_detections: int = param(100, 'of a message with more rows only this many nearest '
                                'the robot are tracked; the rest are counted and reported '
                                'in every track array', (1, 100000), live=True)
    max_tracks: int = param(200, 'live tracks (tentative included) at most', (1, 100000),
                            live=True)
    birth_min_distance: float = param(0.2, 'no new track this close to a live one [m]',
                                      (0.0, 10.0), live=True)
    max_abs_coordinate: float = param(1.0e4, 'detections farther than this from the origin '
                                      'are dropped [m]', (1.0, 1e9), live=True)
    silence_timeout: float = param(0.5, 'no detection for this long at a snapshot is '
                                   'reported as silence [s]', (1e-3, 600.0), live=True)
    time_reset_threshold: float = param(2.0, 'detection stamps going back more than this '
                                        'reset the tracker [s]', (1e-3, 1e6), live=True)
    reset_confirmations: int = param(3, '... once this many consecutive messages agree on '
                                     'the new time; fewer are dropped as outliers (a stamp '
                                     'of 0, say)', (1, 1000), live=True)
    future_tolerance: float = param(0.5, 'detections stamped later than the node clock plus '
                                    'this are dropped (not adopted as the newest stamp) [s]',
                                    (1e-3, 1e6), live=True)
    record_margin: float = param(1.0, 'how late a snapshot may come after newer detections '
                                 '[s]', (0.0, 600.0), live=True)

    def __post_init__(self) -> None:
        validate(self)

    @classmethod
    def names(cls) -> tuple[str, ...]:
        """The parameter names, in declaration order."""
        return tuple(f.name for f in fields(cls))


# The node's parameters that configure the tracker core: TrackerConfig's fields, in order.
TRACKER_PARAMETERS = table(TrackerConfig)


@dataclass(frozen=True)
class TrackerNodeSettings:
    """The ``pedestrian_tracker`` parameters the node reads itself."""

    frame_id: str = param('world', 'frame of the detections and the tracks')
    fallback_period: float = param(0.4, 'take snapshots on this timer while no LipState '
                                   'arrives; 0 disables [s]', (0.0, 60.0))
    fallback_timeout: float = param(1.0, 'the timer takes over after this long without a '
                                    'LipState [s]', (0.0, 600.0), live=True)
    snapshot_wait: float = param(0.02, 'after a touchdown, wait at most this long (steady '
                                 'clock) for a detection stamped at or after it, so that all '
                                 'detections up to it are in [s]', (0.0, 600.0))
    warn_period: float = param(5.0, 'throttle of each kind of warning [s]', (0.0, 3600.0),
                               live=True)
    diagnostics_period: float = param(1.0, 'period of /diagnostics; 0 disables [s]',
                                      (0.0, 3600.0))
    # raw: the detections are read straight from the CDR buffer (see cdr.py); best
    # effort like any sensor. A deeper queue did not lose fewer frames of a 4x replay
    # on a loaded machine (the node's CPU is the limit there) and lets an overloaded
    # node lag ever more behind, so the default is the sensor-data profile's 5
    mocap_queue_depth: int = param(5, 'detection messages queued while the node is busy '
                                   '(best effort: older ones are lost beyond this)',
                                   (1, 10000))

    def __post_init__(self) -> None:
        validate(self)


# The node's own parameters, and its whole table (the core's first).
NODE_PARAMETERS = table(TrackerNodeSettings)
PEDESTRIAN_TRACKER_PARAMETERS = TRACKER_PARAMETERS + NODE_PARAMETERS


def tracker_config(values: dict) -> TrackerConfig:
    """The TrackerConfig of parameter values (other keys ignored); ValueError when they
    break its rules."""
    return from_values(TrackerConfig, values)

"""The tracker core: identities, birth and death, gating, bad input, resampling, radius."""
import time

import numpy as np
import pytest

from szn_perception.tracker import COUNTERS, DroppedDetections, PedestrianTracker, \
    TrackerConfig

RATE = 100.0            # mocap rate of the scenarios [Hz]


def _run(tracker, walkers, duration, t0=0.0, noise=0.0, seed=0, drop=None):
    """Feed ``walkers(t) -> (n, 2)`` at RATE for ``duration`` seconds from ``t0``."""
    rng = np.random.default_rng(seed)
    for k in range(int(round(duration * RATE))):
        t = t0 + k / RATE
        z = np.asarray(walkers(t), dtype=float).reshape(-1, 2)
        if drop is not None:
            z = z[rng.random(len(z)) >= drop]
        tracker.add_detections(t, z + rng.normal(0.0, noise, z.shape))
    return t0 + duration


def _by_id(snap):
    return {tr.track_id: tr for tr in snap.tracks}


def test_two_crossing_pedestrians_keep_their_ids() -> None:
    tracker = PedestrianTracker()

    # A walks +x, B walks +y; they pass the origin 0.05 s apart (0.09 m at closest), with
    # 2 cm noise and a fifth of the detections missing: only the velocities tell them apart
    def walkers(t):
        return [(-3.0 + 1.3 * t, 0.0), (0.0, -3.0 + 1.3 * (t - 0.05))]
    _run(tracker, walkers, 1.5, noise=0.02, seed=1, drop=0.2)
    ids = _by_id(tracker.snapshot(1.49, (0.0, 0.0)))
    a = next(i for i, tr in ids.items() if abs(tr.position[1]) < 0.2)
    b = next(i for i, tr in ids.items() if i != a)
    t_end = _run(tracker, walkers, 3.5, t0=1.5, noise=0.02, seed=2, drop=0.2)
    after = _by_id(tracker.snapshot(t_end - 0.01, (0.0, 0.0)))
    assert set(after) == {a, b}
    assert after[a].position[0] > 2.0 and abs(after[a].position[1]) < 0.2
    assert after[b].position[1] > 2.0 and abs(after[b].position[0]) < 0.2
    assert after[a].velocity == pytest.approx([1.3, 0.0], abs=0.2)
    assert tracker.counters['births'] == 2 and tracker.counters['deaths'] == 0


def test_birth_needs_confirm_hits_and_death_after_missing_time() -> None:
    cfg = TrackerConfig(confirm_hits=3, max_missing_time=1.0)
    tracker = PedestrianTracker(cfg)
    tracker.add_detections(0.00, [[1.0, 1.0]])
    tracker.add_detections(0.01, [[1.0, 1.0]])
    assert tracker.snapshot(0.01, (0, 0)).tracks == []          # two hits: still tentative
    tracker.add_detections(0.02, [[1.0, 1.0]])
    (tr,) = tracker.snapshot(0.02, (0, 0)).tracks
    assert tr.track_id == 1 and tr.last_seen == 0.02
    for k in range(3, 100):                                     # seen until 0.99 s
        tracker.add_detections(k / 100, [[1.0, 1.0]])
    tracker.add_detections(1.5, np.zeros((0, 2)))               # empty frames: coasting
    assert [t.track_id for t in tracker.snapshot(1.5, (0, 0)).tracks] == [1]
    assert not tracker.snapshot(1.5, (0, 0)).tracks[0].history_valid[-1]
    tracker.add_detections(2.0, np.zeros((0, 2)))
    assert tracker.snapshot(2.0, (0, 0)).tracks == []           # unseen > 1 s: dead
    assert tracker.counters['deaths'] == 1
    # a one-off false detection never becomes a track, and ids are not reused
    tracker.add_detections(2.01, [[3.0, 0.0]])
    _run(tracker, lambda t: [(-1.0, 0.0)], 0.1, t0=2.5)
    assert [t.track_id for t in tracker.snapshot(2.59, (0, 0)).tracks] == [2]


def test_gating_turns_a_teleport_into_a_new_track() -> None:
    tracker = PedestrianTracker()

    def walker(t):
        return [(0.5 * t, 0.0)] if t < 1.0 else [(0.5 * t, 3.0)]   # jumps 3 m at 1 s
    _run(tracker, walker, 1.0, noise=0.01)
    (before,) = tracker.snapshot(0.99, (0, 0)).tracks
    _run(tracker, walker, 0.3, t0=1.0, noise=0.01)
    snap = _by_id(tracker.snapshot(1.29, (0, 0)))
    assert set(snap) == {before.track_id, before.track_id + 1}
    old, new = snap[before.track_id], snap[before.track_id + 1]
    assert abs(old.position[1]) < 0.1 and old.last_seen == pytest.approx(0.99)  # coasting
    assert new.position[1] == pytest.approx(3.0, abs=0.05)
    assert tracker.counters['possible_teleports'] >= 1
    _run(tracker, walker, 1.0, t0=1.3, noise=0.01)
    assert list(_by_id(tracker.snapshot(2.29, (0, 0)))) == [new.track_id]


def test_non_finite_and_absurd_rows_are_dropped_and_counted() -> None:
    tracker = PedestrianTracker()
    for k in range(20):
        rows = [[1.0, 2.0], [np.nan, 0.0], [np.inf, 1.0], [0.0, -np.inf], [1e9, 0.0]]
        res = tracker.add_detections(k / 100, rows)
        assert res.accepted and res.events['invalid_detections'] == 4
    assert tracker.counters['invalid_detections'] == 80
    (tr,) = tracker.snapshot(0.19, (0, 0)).tracks
    assert np.all(np.isfinite(tr.history)) and tr.position == pytest.approx([1.0, 2.0])
    assert not tracker.add_detections(np.nan, [[1.0, 2.0]]).accepted
    assert tracker.counters['bad_stamps'] == 1


def test_out_of_order_and_duplicate_stamps_are_dropped_and_counted() -> None:
    tracker = PedestrianTracker()
    _run(tracker, lambda t: [(t, 0.0)], 0.5)
    before = tracker.snapshot(0.49, (0, 0))
    late = tracker.add_detections(0.30, [[5.0, 5.0]])          # older than the newest
    dup = tracker.add_detections(0.49, [[5.0, 5.0]])           # same as the newest
    assert not late.accepted and late.events == {'messages': 1, 'out_of_order': 1}
    assert not dup.accepted and dup.events == {'messages': 1, 'duplicate_stamps': 1}
    after = tracker.snapshot(0.49, (0, 0))
    assert [t.track_id for t in after.tracks] == [t.track_id for t in before.tracks]
    np.testing.assert_array_equal(after.tracks[0].history, before.tracks[0].history)
    # a big jump back (a replay restarting) resets instead of dropping forever, once
    # reset_confirmations (3) consecutive messages agree on the new time
    res = [tracker.add_detections(-5.0 + 0.01 * k, [[0.0, 0.0]]) for k in range(3)]
    assert [r.accepted for r in res] == [False, False, True]
    assert res[0].events == {'messages': 1, 'stamp_outliers': 1}
    assert res[2].events['time_resets'] == 1
    assert tracker.snapshot(-4.98, (0, 0)).tracks == []


@pytest.mark.parametrize('outlier', [1.5, 1000.0, 'zero'])
def test_a_single_outlier_stamp_is_dropped_and_tracking_goes_on(outlier) -> None:
    # issue 13 item 4: one PoseArray stamped +1.5 s, +1000 s or 0 among 100 Hz mocap
    # made the next messages "out of order" or reset the tracker (blind steps)
    t0 = 1000.0
    walker = lambda t: [(0.5 * (t - t0), 1.0)]           # noqa: E731
    tracker = PedestrianTracker()
    for k in range(100):
        t = t0 + k / RATE
        assert tracker.add_detections(t, walker(t), now=t + 0.005).accepted
    t = t0 + 1.0
    stamp = 0.0 if outlier == 'zero' else t + outlier
    bad = tracker.add_detections(stamp, [[9.0, 9.0]], now=t + 0.005)
    assert not bad.accepted
    assert bad.events == {'messages': 1, ('stamp_outliers' if outlier == 'zero'
                                          else 'future_stamps'): 1}
    # every good message after it is taken: no out-of-order run, no reset
    for k in range(1, 201):
        t = t0 + 1.0 + k / RATE
        assert tracker.add_detections(t, walker(t), now=t + 0.005).accepted, k
    for step in range(1, 6):                  # snapshots one step apart: none blind
        snap = tracker.snapshot(t0 + 1.0 + 0.4 * step, (0.0, 0.0))
        assert [tr.track_id for tr in snap.tracks] == [1]
        assert snap.latest_detection_stamp >= t0 + 1.0 + 0.4 * step - 0.011
    assert tracker.counters['time_resets'] == tracker.counters['out_of_order'] == 0


def test_a_message_without_a_valid_row_is_no_detection() -> None:
    tracker = PedestrianTracker()
    _run(tracker, lambda t: [(1.0, 0.0)], 0.5)
    res = tracker.add_detections(0.6, [[np.nan, 0.0], [np.inf, 1.0]])
    assert not res.accepted
    assert res.events == {'messages': 1, 'detections': 2, 'invalid_detections': 2,
                          'invalid_messages': 1}
    # the newest detection stays the last real one: its age grows while only NaN comes
    assert tracker.snapshot(0.6, (0, 0)).latest_detection_stamp == pytest.approx(0.49)
    assert tracker.add_detections(0.61, [[np.nan, 0.0], [1.0, 0.0]]).accepted


def test_a_burst_of_200_detections_is_handled_fast_and_its_nearest_rows_tracked() -> None:
    rng = np.random.default_rng(3)
    start = rng.uniform(-6, 6, (30, 2))
    vel = rng.normal(0, 0.7, (30, 2))
    tracker = PedestrianTracker()
    _run(tracker, lambda t: start + vel * t, 1.0, noise=0.01)
    ids = {tr.track_id for tr in tracker.snapshot(0.99, (0, 0)).tracks
           if np.linalg.norm(tr.position) <= 4.0}
    junk = np.vstack([start + vel * 1.0, rng.uniform(-8, 8, (170, 2))])
    t0 = time.perf_counter()
    res = tracker.add_detections(1.0, junk, robot_xy=(0.0, 0.0))
    elapsed = time.perf_counter() - t0
    assert elapsed < 0.25, f'a 200-row burst took {elapsed * 1e3:.0f} ms'
    assert res.events['bursts'] == 1 and res.events['burst_detections_dropped'] == 100
    # the 100 nearest rows were tracked: no row nearer than the nearest one left out
    d = np.sort(np.hypot(*junk.T))
    assert tracker.snapshot(1.0, (0, 0)).dropped == DroppedDetections(100, d[100])
    _run(tracker, lambda t: start + vel * t, 0.5, t0=1.01, noise=0.01)
    snap = tracker.snapshot(1.5, (0, 0))
    assert ids <= {tr.track_id for tr in snap.tracks}
    # the junk was born tentative, never confirmed: only the 30 walkers have ids
    assert tracker.counters['confirmed'] == 30 and snap.dropped == DroppedDetections()


def test_a_large_crowd_far_away_does_not_blind_the_tracker_to_the_people_near() -> None:
    # issue 23: 200 detections in every message, an oncoming pair and 198 people standing
    # 16 m away; every message is over max_detections (100)
    far = np.stack([16.0 + 0.5 * (np.arange(198) % 18), 0.5 * (np.arange(198) // 18) - 2.5],
                   axis=1)

    def crowd(t):
        pair = np.array([[4.0 - 1.2 * t, 0.35], [4.0 - 1.2 * t, -0.35]])
        return np.vstack([far, pair])

    tracker = PedestrianTracker()
    for k in range(100):                                      # 1 s at 100 Hz
        t = k / RATE
        tracker.add_detections(t, crowd(t), robot_xy=(0.0, 0.0))
    snap = tracker.snapshot(0.99, (0.0, 0.0))
    assert len(snap.tracks) == 2, snap.tracks                 # the pair, within 4 m
    np.testing.assert_allclose(sorted(tr.position[1] for tr in snap.tracks), [-0.35, 0.35],
                               atol=0.05)
    # what was left out: the 100 farthest rows of each message in the last step (40
    # messages, stamped 0.60 .. 0.99), the nearest of them farther than the sensory radius
    assert snap.dropped.count == 100 * 40
    assert 16.0 < snap.dropped.nearest < 30.0
    assert tracker.counters['bursts'] == 100
    assert tracker.counters['burst_detections_dropped'] == 10000


def test_without_a_robot_position_the_rows_left_out_may_be_near() -> None:
    tracker = PedestrianTracker(TrackerConfig(max_detections=2))
    res = tracker.add_detections(0.0, [[5.0, 0.0], [6.0, 0.0], [0.1, 0.0]])
    assert res.events['burst_detections_dropped'] == 1
    # the first rows (message order) are kept; how near the others are is unknown: 0
    assert tracker.snapshot(0.0, (0.0, 0.0)).dropped == DroppedDetections(1, 0.0)
    assert tracker.snapshot(0.5, (0.0, 0.0)).dropped == DroppedDetections()   # a step on


def test_history_is_exact_for_a_straight_constant_velocity_walker() -> None:
    cfg = TrackerConfig(measurement_noise=1e-4)
    tracker = PedestrianTracker(cfg)
    v = np.array([1.1, -0.4])
    p0 = np.array([-2.0, 1.0])
    _run(tracker, lambda t: p0 + v * t, 3.5)             # t = 0 .. 3.49
    stamp = 3.2                                          # mid-frame, not on a detection
    (tr,) = tracker.snapshot(stamp, (0, 0)).tracks
    times = stamp - 0.4 * np.arange(7, -1, -1)
    np.testing.assert_allclose(tr.history, p0 + v * times[:, None], atol=1e-6)
    np.testing.assert_allclose(tr.position, tr.history[-1])
    np.testing.assert_allclose(tr.velocity, v, atol=1e-4)
    assert tr.history_valid.all() and tr.history.shape == (8, 2)
    assert tr.last_seen == pytest.approx(3.2)
    # a track younger than the history: the samples before its first detection are
    # filled (walked back at its velocity) and flagged not observed
    (young,) = tracker.snapshot(1.0, (0, 0)).tracks
    assert young.history_valid.tolist() == [False] * 5 + [True] * 3
    np.testing.assert_allclose(young.history, p0 + v * (1.0 - 0.4 * np.arange(7, -1, -1))
                               [:, None], atol=1e-4)


def test_history_flags_a_long_dropout_as_not_observed() -> None:
    tracker = PedestrianTracker()
    walker = lambda t: [(0.5 * t, 0.0)]                  # noqa: E731
    _run(tracker, walker, 2.0)
    _run(tracker, walker, 1.0, t0=2.7)                   # nothing from 1.99 to 2.7 s
    (tr,) = tracker.snapshot(3.6, (0, 0)).tracks
    # samples at 0.8, 1.2, 1.6 | 2.0, 2.4 (in the gap) | 2.8, 3.2, 3.6 s
    assert tr.history_valid.tolist() == [True] * 3 + [False] * 2 + [True] * 3
    np.testing.assert_allclose(tr.history[:, 0], 0.5 * (0.8 + 0.4 * np.arange(8)), atol=1e-3)


def test_only_tracks_within_the_sensory_radius_are_output() -> None:
    tracker = PedestrianTracker(TrackerConfig(sensory_radius=4.0))
    people = np.array([[3.9, 0.0], [0.0, -4.2], [10.0, 10.0], [-1.0, 1.0]])
    _run(tracker, lambda t: people, 0.2)
    near = tracker.snapshot(0.19, (0.0, 0.0)).tracks
    np.testing.assert_allclose(sorted(tr.position[0] for tr in near), [-1.0, 3.9], atol=1e-3)
    moved = tracker.snapshot(0.19, (10.0, 9.0)).tracks
    assert len(moved) == 1 and moved[0].position == pytest.approx([10.0, 10.0], abs=1e-3)
    with pytest.raises(ValueError):
        tracker.snapshot(0.19, (np.nan, 0.0))


def test_snapshot_ignores_detections_after_its_stamp() -> None:
    def feed(tracker, until):
        _run(tracker, lambda t: [(t, 0.0)], until)
        _run(tracker, lambda t: [(t, 0.0), (2.0, 2.0)], 0.5, t0=until)
    early, late = PedestrianTracker(), PedestrianTracker()
    _run(early, lambda t: [(t, 0.0)], 1.0)
    a = early.snapshot(0.995, (0, 0))
    feed(late, 1.0)                                      # someone appears after the stamp
    b = late.snapshot(0.995, (0, 0))
    assert [t.track_id for t in a.tracks] == [t.track_id for t in b.tracks] == [1]
    np.testing.assert_array_equal(a.tracks[0].history, b.tracks[0].history)
    assert a.latest_detection_stamp == b.latest_detection_stamp == pytest.approx(0.99)


def test_silence_is_counted() -> None:
    tracker = PedestrianTracker()
    assert tracker.snapshot(0.0, (0, 0)).events == {'silences': 1}   # nothing yet
    _run(tracker, lambda t: [(1.0, 0.0)], 0.5)
    assert tracker.snapshot(0.6, (0, 0)).events == {}
    assert tracker.snapshot(1.2, (0, 0)).events == {'silences': 1}
    assert tracker.counters['silences'] == 2


def test_same_input_gives_identical_output() -> None:
    def replay():
        rng = np.random.default_rng(7)
        start = rng.uniform(-5, 5, (12, 2))
        vel = rng.normal(0, 0.8, (12, 2))
        tracker = PedestrianTracker()
        out = []
        for step in range(6):
            _run(tracker, lambda t: start + vel * t, 0.4, t0=0.4 * step, noise=0.03,
                 seed=step, drop=0.1)
            snap = tracker.snapshot(0.4 * step + 0.395, (0.0, 0.0))
            out.append([(tr.track_id, tr.position.tobytes(), tr.velocity.tobytes(),
                         tr.history.tobytes(), tr.history_valid.tobytes(), tr.last_seen)
                        for tr in snap.tracks])
        return out, dict(tracker.counters)
    first, second = replay(), replay()
    assert first == second
    assert len(first[0][-1]) > 0 and first[1]['births'] >= 12


def test_config_is_validated_and_counters_are_complete() -> None:
    with pytest.raises(ValueError, match='step_duration'):
        TrackerConfig(step_duration=0.0)
    with pytest.raises(ValueError, match='confirm_hits'):
        TrackerConfig(confirm_hits=0)
    assert set(PedestrianTracker().counters) == set(COUNTERS)


def test_garbage_never_raises_and_outputs_stay_finite() -> None:
    rng = np.random.default_rng(11)
    tracker = PedestrianTracker(TrackerConfig(max_tracks=50))
    t = 0.0
    for k in range(600):
        kind = rng.integers(6)
        t += rng.choice([0.01, 0.0, -0.05, 0.3, -10.0]) if kind == 0 else 0.01
        n = int(rng.choice([0, 1, 5, 30, 200]))
        z = rng.normal(0, 3, (n, 2))
        if kind == 1 and n:
            z[rng.random(n) < 0.3] = rng.choice([np.nan, np.inf, -np.inf, 1e12])
        stamp = np.nan if kind == 2 else t
        tracker.add_detections(stamp, z)
        if k % 10 == 0:
            for tr in tracker.snapshot(t + rng.normal(0, 0.2), rng.normal(0, 2, 2)).tracks:
                assert np.all(np.isfinite(tr.history)) and np.all(np.isfinite(tr.velocity))
                assert tr.history.shape == (8, 2) and tr.history_valid.shape == (8,)
    c = tracker.counters
    assert min(c['invalid_detections'], c['bad_stamps'], c['out_of_order'],
               c['duplicate_stamps'], c['time_resets'], c['bursts']) > 0
    assert c['births_refused'] > 0                 # max_tracks held
    assert len(tracker._tracks) <= 50 + c['deaths']   # live capped, only confirmed dead kept

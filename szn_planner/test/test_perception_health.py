"""Stale perception (issue 13, item 3) and goal validation (item 6) in the ROS-free step
loop: old detections or tracks that vanish all at once slow the robot within its speed
change per step and then stop it; fresh perception plans exactly as without the monitor;
non-physical goals are refused, far ones accepted with a warning."""
import math

import numpy as np
import pytest

from szn_planner import pipeline
from szn_planner.mpc.scene import EgoState, Pedestrians, STATUS_OK
from szn_planner.perception_health import PerceptionLimits, PerceptionMonitor, \
    PerceptionReport, STATUS_PERCEPTION_STALE
from szn_planner.step_loop import Touchdown

T = 0.4


@pytest.fixture(scope='module')
def planner():
    # the shipped envelope (speed change 0.2 m/s per step), a generous time budget
    return pipeline.load_planner({'time_budget': 10.0})


def loop(planner, **values):
    planner.reset()
    out = pipeline.step_loop(planner, values)
    out.set_goal((20.0, 0.0))
    return out


def standing(*xys) -> Pedestrians:
    """People standing at ``xys``, predicted as 0.3 m boxes."""
    xy = np.asarray(xys, float).reshape(-1, 2)
    k = len(xy)
    gens = np.zeros((k, 7, 2, 4))
    gens[..., 0, 0] = gens[..., 1, 1] = 0.3
    return Pedestrians(np.arange(3, 3 + k), np.repeat(xy[:, None], 8, 1),
                       np.repeat(xy[:, None], 7, 1), gens, xy.copy())


def walk(lp, steps, perception, peds=lambda q: Pedestrians.empty(), v0=0.6):
    """Run ``steps`` touchdowns, the robot executing each command exactly (no delay
    compensation); ``perception(q)`` -> (detection age, pedestrians in the prediction)."""
    ego, out = EgoState(0.0, 0.0, v0, 0.0), []
    for q in range(steps):
        age, n = perception(q)
        report = PerceptionReport(q * T, age, n)
        res = lp.on_touchdown(Touchdown(ego, q, q % 2), peds(q), perception=report)
        out.append(res)
        s = res.plan.states[1]
        ego = EgoState(*(float(c) for c in s))
    return out


def test_monitor_flags_old_detections_and_vanished_tracks() -> None:
    m = PerceptionMonitor(PerceptionLimits(max_age=0.5, stop_age=2.0, vanish_min_tracks=3))
    assert not m.assess(PerceptionReport(0.0, 0.01, 5)).stale
    h = m.assess(PerceptionReport(0.4, 0.8, 5))
    assert h.stale and not h.stop and '0.80 s old' in h.message
    assert m.assess(PerceptionReport(0.8, 2.5, 5)).stop
    assert m.assess(PerceptionReport(1.2, math.inf, 5)).message.startswith(
        'perception stale: no detection received')
    # fresh again, then 5 tracks -> 0 in one step with fresh stamps (an empty stream)
    assert not m.assess(PerceptionReport(1.6, 0.01, 5)).stale
    h = m.assess(PerceptionReport(2.0, 0.01, 0))
    assert h.stale and not h.stop and '5 tracks near the robot' in h.message
    assert m.assess(PerceptionReport(2.4, 0.01, 0)).stale           # still unknown
    assert m.assess(PerceptionReport(3.6, 0.01, 0)).stop            # 1.6 s + 0.5 s > 2 s
    assert not m.assess(PerceptionReport(4.0, 0.01, 1)).stale       # someone again: fresh
    # a gradual thinning out is an emptying room, not a failure
    for t, n in ((4.4, 2), (4.8, 1), (5.2, 0), (5.6, 0)):
        assert not m.assess(PerceptionReport(t, 0.01, n)).stale
    # two tracks dropping to none is below vanish_min_tracks
    m.assess(PerceptionReport(6.0, 0.01, 2))
    assert not m.assess(PerceptionReport(6.4, 0.01, 0)).stale
    # a group of four at the edge of the sensory radius walking out of it together
    m.assess(PerceptionReport(6.8, 0.01, 4, near=0))
    assert not m.assess(PerceptionReport(7.2, 0.01, 0)).stale
    with pytest.raises(ValueError, match='perception'):
        PerceptionLimits(max_age=2.0, stop_age=1.0)


def test_detections_the_tracker_left_out_near_the_robot_make_perception_stale() -> None:
    # issue 23 item 1: a crowd beyond the tracker's max_detections; fresh stamps all along
    m = PerceptionMonitor(PerceptionLimits(dropped_detection_radius=5.0))
    far = m.assess(PerceptionReport(0.0, 0.01, 2, dropped_detections=4000,
                                    nearest_dropped=16.0))
    assert not far.stale                    # everyone within 5 m is tracked
    h = m.assess(PerceptionReport(0.4, 0.01, 2, dropped_detections=40, nearest_dropped=3.2,
                                  tracker_note='bad input since last report: bursts'))
    assert h.stale and not h.stop
    assert 'the tracker left 40 detections untracked, the nearest 3.2 m from the robot' \
        in h.message and 'tracker: bad input since last report: bursts' in h.message
    # the robot's position was unknown to the tracker (0), or the distance is not finite
    for nearest in (0.0, math.nan):
        h = m.assess(PerceptionReport(0.8, 0.01, 2, dropped_detections=1,
                                      nearest_dropped=nearest))
        assert h.stale and 'the tracker had no robot position' in h.message, h.message
    assert not m.assess(PerceptionReport(1.2, 0.01, 2)).stale       # nothing dropped


def test_detections_left_out_near_the_robot_cap_its_speed(planner) -> None:
    lp = loop(planner, delay_compensation=False)
    ego, v = EgoState(0.0, 0.0, 0.6, 0.0), []
    for q in range(4):
        report = PerceptionReport(q * T, 0.02, 1, dropped_detections=50, nearest_dropped=2.0)
        res = lp.on_touchdown(Touchdown(ego, q, q % 2), standing((3.0, 2.0)),
                              perception=report)
        assert res.plan.status == STATUS_PERCEPTION_STALE, res.plan.message
        v.append(res.command.sagittal_velocity)
        ego = EgoState(*(float(c) for c in res.plan.states[1]))
    assert v[-1] <= 0.2 + 1e-9, v


def test_fresh_perception_plans_as_without_the_monitor(planner) -> None:
    fresh = walk(loop(planner), 4, lambda q: (0.02, 1), lambda q: standing((3.0, 0.4)))
    plain = loop(planner)
    ego = EgoState(0.0, 0.0, 0.6, 0.0)
    for q, res in enumerate(fresh):
        ref = plain.on_touchdown(Touchdown(ego, q, q % 2), standing((3.0, 0.4)))
        assert res.plan.status == ref.plan.status
        np.testing.assert_allclose(res.plan.states, ref.plan.states, atol=1e-9)
        ego = EgoState(*(float(c) for c in ref.plan.states[1]))


def test_old_detections_slow_the_robot_within_the_envelope_then_stop_it(planner) -> None:
    lp = loop(planner, delay_compensation=False)
    dv = planner.cfg.lip.velocity_change_bound
    clean = walk(loop(planner, delay_compensation=False), 8, lambda q: (0.02, 0))
    # the last detection just before touchdown 1: 0.42 s old at 2, 0.82 s at 3, ...
    res = walk(lp, 8, lambda q: (0.02 if q < 2 else 0.02 + (q - 1) * T, 0))
    v = [r.command.sagittal_velocity for r in res]
    status = [r.plan.status for r in res]
    assert status[:3] == [STATUS_OK] * 3 and v[:3] == pytest.approx(
        [c.command.sagittal_velocity for c in clean[:3]])
    assert all(s == STATUS_PERCEPTION_STALE for s in status[3:]), status
    assert 'speed capped at 0.2 m/s' in res[3].plan.message
    assert 'stopping' not in res[5].plan.message       # 1.62 s
    assert 'stopping' in res[6].plan.message           # 2.02 s
    # never faster than the clean walk, down by at most the envelope's speed change
    clean_v = [c.command.sagittal_velocity for c in clean]
    assert all(a <= b + 1e-9 for a, b in zip(v, clean_v))
    starts = [0.6] + v[:-1]
    assert all(abs(b - a) <= dv + 1e-6 for a, b in zip(starts, v)), v
    assert v[5] <= 0.2 + 1e-9 and abs(v[-1]) < 0.05, v


def test_vanished_tracks_keep_the_last_prediction_in_the_problem(planner) -> None:
    lp = loop(planner, delay_compensation=False)
    # one right on the line to the goal, two beside it
    group = standing((2.2, 0.0), (2.0, 1.5), (2.0, -1.5))
    # predicted at touchdowns 0-2, then nobody (the tracks died together)
    res = walk(lp, 5, lambda q: (0.02, 3 if q < 3 else 0),
               lambda q: group if q < 3 else Pedestrians.empty(), v0=0.3)
    assert [r.plan.status for r in res[:3]] == [STATUS_OK] * 3
    assert res[3].plan.status == STATUS_PERCEPTION_STALE
    assert '3 tracks near the robot and all others vanished at once' in res[3].plan.message
    # the remembered people are still in the problem and avoided
    for r in res[3:]:
        assert r.plan.pedestrians_considered == 3
        d = np.linalg.norm(r.plan.states[1:, :2] - [2.2, 0.0], axis=1)
        assert d.min() > 0.5, d


def test_people_leaving_the_sensory_radius_together_are_no_vanish(planner) -> None:
    lp = loop(planner, delay_compensation=False)
    edge = standing((-3.6, 1.0), (-3.7, 0.0), (-3.6, -1.0))     # behind, 3.6-3.7 m away
    res = walk(lp, 4, lambda q: (0.02, 3 if q < 2 else 0),
               lambda q: edge if q < 2 else Pedestrians.empty())
    assert all(r.plan.status != STATUS_PERCEPTION_STALE for r in res), \
        [r.plan.message for r in res]


def test_goals_are_validated(planner) -> None:
    lp = pipeline.step_loop(planner, {'workspace_radius': 50.0})
    assert lp.set_goal((6.0, 12.0)) == ''
    warning = lp.set_goal((100.0, -100.0))
    assert 'beyond workspace_radius 50 m' in warning and lp.goal[0] == 100.0
    for bad in ((1e300, 0.0), (0.0, -2e4), (math.nan, 1.0), (math.inf, 0.0)):
        with pytest.raises(ValueError) as err:
            lp.set_goal(bad)
        assert '\n' not in str(err.value)
    assert tuple(lp.goal) == (100.0, -100.0)             # a refused goal changes nothing

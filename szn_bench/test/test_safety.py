"""szn_bench.safety: continuous distance, at-fault vs passive intrusions, freezing, fallbacks."""
import math

import numpy as np
import pytest

from szn_bench.robot_model import CrowdFrame
from szn_bench.rom_robots import LipRobot
from szn_bench.safety import closest_approach, fallback_rate, freezing_steps, interval_safety, \
    pairs_by_id, pairs_by_nearest, SafetyLog, SafetyStream, unseen_rows
from szn_planner.lip import LipParams


def test_closest_approach_of_two_crossing_points_is_between_the_samples() -> None:
    # robot (0, 0) -> (2, 0), pedestrian (1.5, -1) -> (1.5, 1), both in 2 s: the relative
    # position (1.5 - t, t - 1) is shortest at t = 1.25 s, 0.25 sqrt(2) m; the two sample
    # instants alone see 1.80 and 1.12 m
    r = interval_safety((0, 0), (2, 0), [[1.5, -1.0]], [[1.5, 1.0]], 2.0)
    assert r.min_distance == pytest.approx(0.25 * math.sqrt(2), abs=1e-12)
    d, t = closest_approach([[1.5, -1.0]], [[-1.0, 1.0]], 2.0)
    assert t[0] == pytest.approx(1.25) and d[0] == pytest.approx(0.25 * math.sqrt(2))
    # the time of closest approach is clamped into the interval: moving apart -> t = 0
    d, t = closest_approach([[1.0, 0.0], [1.0, 0.0]], [[1.0, 0.0], [-1.0, 0.0]], 0.5)
    assert t.tolist() == [0.0, 0.5] and d.tolist() == pytest.approx([1.0, 0.5])
    # the robot passes 0.35 m from the pedestrian while walking toward it: at fault
    assert r.at_fault.tolist() == [True] and r.passive.tolist() == [False]


def test_robot_walking_into_a_standing_person_is_at_fault() -> None:
    # 0.5 m/s toward a person standing 1 m ahead: within 0.5 m from t = 1 s on
    r = interval_safety((0, 0), (0.6, 0), [[1.0, 0.0]], [[1.0, 0.0]], 1.2)
    assert r.min_distance == pytest.approx(0.4)
    assert r.at_fault.tolist() == [True] and r.passive.tolist() == [False]
    # stopping 0.6 m short is no intrusion at all
    r = interval_safety((0, 0), (0.4, 0), [[1.0, 0.0]], [[1.0, 0.0]], 1.2)
    assert not r.at_fault.any() and not r.passive.any()


def test_person_walking_into_a_standing_robot_is_passive() -> None:
    r = interval_safety((0, 0), (0, 0), [[1.0, 0.0]], [[0.4, 0.0]], 1.2)
    assert r.min_distance == pytest.approx(0.4)
    assert r.at_fault.tolist() == [False] and r.passive.tolist() == [True]
    # a faster person catching up from behind a robot walking away: still passive
    r = interval_safety((0, 0), (0.12, 0), [[-0.8, 0.0]], [[-0.32, 0.0]], 0.4)
    assert r.passive.tolist() == [True]
    # a robot creeping toward the person below 0.1 m/s is not at fault either
    r = interval_safety((0, 0), (0.02, 0), [[0.45, 0.0]], [[0.45, 0.0]], 0.4)
    assert r.passive.tolist() == [True]


def test_fault_is_exact_against_dense_sampling() -> None:
    # random intervals: the closed form agrees with 20001 sampled instants wherever the
    # sampled maximum is not within 1e-4 of the 0.1 m/s threshold
    rng = np.random.default_rng(0)
    checked = faults = 0
    for _ in range(400):
        r0, p0 = rng.uniform(-1, 1, 2), rng.uniform(-1, 1, (1, 2))
        vr, vp = rng.uniform(-1, 1, 2), rng.uniform(-1.5, 1.5, (1, 2))
        T = 0.4
        res = interval_safety(r0, r0 + vr * T, p0, p0 + vp * T, T)
        t = np.linspace(0, T, 20001)[:, None]
        rel = p0 + vp * t - (r0 + vr * t)
        dist = np.linalg.norm(rel, axis=1)
        assert res.min_distance == pytest.approx(dist.min(), abs=1e-6)
        inside = dist <= 0.5
        if not inside.any():
            assert not res.at_fault[0] and not res.passive[0]
            continue
        f = (rel @ vr - 0.1 * dist)[inside]
        if abs(f.max()) < 1e-4:
            continue
        checked += 1
        faults += bool(f.max() > 0)
        assert res.at_fault[0] == (f.max() > 0)
        assert res.passive[0] == (f.max() <= 0)
    assert checked > 50 and 0 < faults < checked


def test_freezing_steps_and_fallback_rate() -> None:
    assert freezing_steps([0.0, 0.04, 0.3, 0.06, 0.049]) == 3
    assert freezing_steps([]) == 0
    assert fallback_rate([0, 4, 0, 1]) == pytest.approx(0.5)
    assert fallback_rate([]) is None


def test_safety_log_counts_each_step_once() -> None:
    log = SafetyLog()
    # step 0: the robot walks into a standing person (another one is far)
    log.add(0, (0, 0), (0.2, 0), [[3.0, 3.0], [0.6, 0.0]], [[3.0, 2.5], [0.6, 0.0]], 0.4)
    # step 1: that person steps toward the now standing robot: passive; step 2: nobody
    log.add(1, (0.2, 0), (0.2, 0), [[0.6, 0.0]], [[0.5, 0.0]], 0.4)
    log.add(2, (0.2, 0), (0.2, 0), [[3.0, 0.0]], [[3.0, 0.0]], 0.4)
    assert log.at_fault_steps == {0} and log.intrusion_steps == {0, 1}
    assert log.at_fault_intrusions == 1 and log.passive_intrusions == 1
    assert log.min_distance == pytest.approx(0.3, abs=0.01)


def test_walking_toward_someone_unseen_at_the_touchdown_before_is_not_at_fault() -> None:
    # the robot walks 0.5 m/s at two people standing 0.6 m ahead; id 5 was in the scene at
    # the touchdown before the step, id 9 came into it since (a recorded track beginning
    # next to the robot): only 5 makes the step at fault
    log = SafetyLog()
    ahead = [[0.6, 0.0]]
    log.add(0, (0, 0), (0.2, 0), ahead, ahead, 0.4, unseen=unseen_rows([5], [5], [5, 2]))
    log.add(1, (0, 0), (0.2, 0), ahead, ahead, 0.4, unseen=unseen_rows([9], [9], [5, 2]))
    assert log.at_fault_steps == {0} and log.unseen_steps == {1}
    assert log.at_fault_intrusions == 1 and log.unseen_intrusions == 1
    assert log.passive_intrusions == 1          # still an intrusion: the step is not safe
    # one seen and one unseen in the same step: at fault, not counted as unseen
    log.add(2, (0, 0), (0.2, 0), ahead * 2, ahead * 2, 0.4,
            unseen=unseen_rows([5, 9], [5, 9], [5]))
    assert 2 in log.at_fault_steps and log.unseen_intrusions == 1
    # someone who appears in the step's second frame only is judged at that instant, unseen
    log.add(3, (0, 0), (0.2, 0), np.zeros((0, 2)), [[0.5, 0.0]], 0.4,
            pairs=pairs_by_id([], [9]), unseen=unseen_rows([], [9], [5]))
    assert 3 not in log.at_fault_steps and 3 in log.unseen_steps


def test_the_rom_judge_takes_the_crowd_at_the_touchdown_before_each_step() -> None:
    robot = LipRobot(LipParams(), (0.0, 0.0))
    # the CoM at touchdowns 0..4, walking 0.5 m/s along x at a person standing at (0.65,
    # -0.1) who comes into the scene at touchdown 2: the robot walks toward them in steps
    # 1 (their first instant), 2 and 3, but only in step 3 did the scene hold them at the
    # touchdown before the step
    robot.samples = [np.array([0.2 * q, 0.0]) for q in range(5)]
    frames = [CrowdFrame(q, np.array([2] if q >= 2 else [], dtype=np.int64),
                         np.array([[0.65, -0.1]] if q >= 2 else np.zeros((0, 2))))
              for q in range(5)]
    log = robot.judge(frames)
    assert log.unseen_steps == {1, 2} and log.at_fault_steps == {3}
    assert log.unseen_intrusions == 2
    # there from the start, the same person makes every step at fault (step 0 ends 0.46 m
    # from them)
    frames = [CrowdFrame(q, np.array([2]), np.array([[0.65, -0.1]])) for q in range(5)]
    assert robot.judge(frames).at_fault_steps == {0, 1, 2, 3}


def test_pedestrians_are_paired_by_id_or_nearest_detection() -> None:
    i0, i1 = pairs_by_id([4, 7, 9], [9, 4, 12])
    assert sorted(zip(i0.tolist(), i1.tolist())) == [(0, 1), (2, 0)]
    i0, i1 = pairs_by_nearest([[0, 0], [2, 0], [5, 5]], [[2.05, 0], [0.02, 0.01]], 0.5)
    assert sorted(zip(i0.tolist(), i1.tolist())) == [(0, 1), (1, 0)]
    log = SafetyLog()    # a pedestrian that appears in the second frame only: its instant
    log.add(0, (0, 0), (0, 0), np.zeros((0, 2)), [[0.3, 0.0]], 0.4, pairs=pairs_by_id([], [3]))
    assert log.min_distance == pytest.approx(0.3) and log.passive_intrusions == 1


def _stream(robot, peds, t_end: float = 4.0, **kw) -> SafetyStream:
    """Odometry at 200 Hz of robot(t), shuffled detections at 20 Hz of peds(t), a
    touchdown every 0.4 s."""
    s, rng = SafetyStream(**kw), np.random.default_rng(1)
    for k in range(int(t_end * 200) + 1):
        t = k / 200
        s.robot(t, *robot(t))
        if k % 10 == 0:
            s.pedestrians(t, rng.permutation(peds(t)))
        if k % 80 == 0:
            s.touchdown(t)
    s.flush()
    return s


def test_stream_counts_fault_from_the_gait_averaged_velocity() -> None:
    # a robot stepping in place sways 5 cm sideways (0.4 m/s peak, one cycle per 0.8 s)
    # next to a person standing 0.42 m to its left: passive in all 10 steps, not at fault
    def robot(t):
        return 0.0, 0.05 * math.sin(2 * math.pi * t / 0.8)

    def peds(t):
        return np.array([[0.0, 0.47], [3.0, 3.0]])
    sway = _stream(robot, peds)
    assert sway.log.at_fault_intrusions == 0 and sway.log.passive_intrusions == 10
    assert sway.log.min_distance == pytest.approx(0.42, abs=1e-3)
    # the instantaneous velocity (a window of one odometry sample) would blame the sway
    assert _stream(robot, peds, gait_window=0.005).log.at_fault_intrusions >= 5
    # walking at 0.5 m/s into a person standing at (1.5, 0): at fault, 0.4 m closest
    walk = _stream(lambda t: (min(0.5 * t, 1.1), 0.0), lambda t: np.array([[1.5, 0.0]]))
    assert walk.log.at_fault_intrusions >= 1 and walk.log.min_distance == pytest.approx(0.4)
    # the same person walking at 1 m/s into the standing robot: passive only
    into = _stream(lambda t: (0.0, 0.0), lambda t: np.array([[max(3.0 - t, 0.4), 0.0]]))
    assert into.log.at_fault_intrusions == 0 and into.log.passive_intrusions >= 1
    assert into.frames == 81

"""The fault decomposition: the oracle predictor's sets, the escape search and the report's
classes (szn_bench.oracle, fault_search, fault_report)."""
import dataclasses
import json

import numpy as np
import pytest

from szn_bench.episode import run_trial
from szn_bench.fault_report import decompose
from szn_bench.fault_search import at_fault_steps, find_escape, replay_escape, \
    sample_escape
from szn_bench.oracle import check_oracle, OraclePredictor, tracker_noise
from szn_bench.trial import CrowdSnapshot, TrialSpec
from szn_planner import pipeline
from szn_planner.geometry.zonotope import contains
from szn_planner.lip import control_ranges, foot_for_velocity, step
from szn_planner.prediction import TrackInput

HEAD_ON = ('size: [8.0, 3.0]\norigin: [-1.0, -1.5]\nrobot_start: [0.0, 0.0]\n'
           'robot_goal: [6.0, 0.0]\non_arrival: stop\ncrowd: kinematic\n'
           'pedestrians:\n  - {start: [5.3, 0.0], waypoints: [[-5.0, 0.0]], speed: 1.0}\n')


def test_oracle_sets_hold_the_true_future_and_leave_the_crowd_alone() -> None:
    from szn_sim.crowd import make_crowd
    crowd = make_crowd('social_force', 12, np.random.default_rng(4), robot_visible=False)
    for _ in range(3):
        crowd.step(0.4)
    ids, now = crowd.ids, crowd.positions
    tracks = [TrackInput(int(i), np.repeat(p[None], 8, 0), np.ones(8, bool))
              for i, p in zip(ids, now)]
    oracle = OraclePredictor(lambda: crowd, 0.4, sensory_radius=100.0, max_pedestrians=50)
    res = oracle.predict(now[0], now[0], tracks, time=crowd.time)
    np.testing.assert_array_equal(crowd.positions, now)   # predicting did not move it
    assert oracle.margin == pytest.approx(3 * tracker_noise())
    future = []
    for _ in range(8):
        crowd.step(0.4)
        future.append(dict(zip(crowd.ids.tolist(), crowd.positions)))
    assert len(res.predictions) == len(ids)
    for p in res.predictions:
        for i in range(7):        # set i: the walk from t + (i+1) T to t + (i+2) T
            for end in (future[i][p.track_id], future[i + 1][p.track_id]):
                assert contains(p.centers[i], p.generators[i], end, tol=1e-9)
            # and not the set of the step before: the timing is what PPN is trained on
            moved = np.linalg.norm(future[i + 1][p.track_id] - future[i][p.track_id])
            if i and moved > 0.2:
                assert not contains(p.centers[i - 1], p.generators[i - 1],
                                    future[i + 1][p.track_id], tol=1e-9)
    with pytest.raises(ValueError, match='t = '):      # not the crowd at the touchdown
        oracle.predict(now[0], now[0], tracks, time=0.0)


def test_the_oracle_refuses_what_has_no_true_future() -> None:
    with pytest.raises(ValueError, match='sees the robot'):
        check_oracle('decoupled', True, 'social_force')
    with pytest.raises(ValueError, match='coupled'):
        check_oracle('coupled', False, 'replay')
    check_oracle('dcbf', True, 'replay')           # a replay never reacts
    with pytest.raises(ValueError, match='predictor'):
        TrialSpec('decoupled', predictor='prophet')


def _rails(gap: float, speed: float, steps: int) -> list[CrowdSnapshot]:
    """One person on rails walking at -x toward the origin from ``gap`` m."""
    return [CrowdSnapshot([7], [[gap - speed * 0.4 * j, 0.0]]) for j in range(steps + 1)]


def test_a_robot_that_cannot_stop_in_time_is_unavoidably_at_fault() -> None:
    # the envelope robot at its top speed, slowing only 0.2 m/s a step (the shipped one
    # slows 0.4), 0.1 m side steps, with a person 1.3 m ahead walking at it at 1.3 m/s:
    # from one touchdown before, no two steps avoid walking toward them within 0.5 m
    lip = dataclasses.replace(pipeline.robot_lip('envelope'), velocity_change_bound=0.2)
    x0 = np.array([0.0, 0.0, lip.v_bounds[1], 0.0, 0.0])
    crowd = _rails(1.3, 1.3, 2)
    res = find_escape(lip, x0, crowd)
    assert not res.avoidable and not res.escape and res.candidates > 0
    assert not sample_escape(lip, x0, crowd, n=2000).avoidable
    # random sequences inside the bounds agree: every one is at fault in some step
    rng = np.random.default_rng(0)
    for _ in range(300):
        x, fault = x0, False
        for j in range(2):
            (f_lo, f_hi), (l_lo, l_hi) = control_ranges(lip, x[2], x[4])
            u = [rng.uniform(f_lo, f_hi), rng.uniform(-1, 1) * lip.heading_change_bound,
                 rng.uniform(l_lo, l_hi)]
            xn = np.array(step(lip, x, u))
            fault |= bool(at_fault_steps(x[None, :2], xn[None, :2], crowd[j], crowd[j + 1],
                                         0.4)[0])
            x = xn
        assert fault


@pytest.mark.parametrize('robot, gap', [('envelope', 2.6), ('paper', 1.3)])
def test_an_escape_is_found_and_replays_without_fault(robot, gap) -> None:
    # farther away the envelope robot slows in time; the paper's robot (no speed-change
    # bound) stops from the same 1.3 m
    lip = pipeline.robot_lip(robot)
    x0 = np.array([0.0, 0.0, lip.v_bounds[1], 0.0, 0.0])
    crowd = _rails(gap, 1.3, 3)
    # walking on at full speed is at fault: the escape is not the robot doing nothing
    v = lip.v_bounds[1]
    keep = [[float(foot_for_velocity(lip, v, v)), 0.0, 0.0]] * 3
    assert replay_escape(lip, x0, keep, crowd).any()
    res = find_escape(lip, x0, crowd)
    assert res.avoidable and len(res.escape) == 3
    assert not replay_escape(lip, x0, res.escape, crowd).any()
    sampled = sample_escape(lip, x0, crowd, n=2000)      # the grid's check finds one too
    assert sampled.avoidable and not replay_escape(lip, x0, sampled.escape, crowd).any()


def test_the_report_classifies_the_head_on_scene(tmp_path) -> None:
    scene = tmp_path / 'head_on.yaml'
    scene.write_text(HEAD_ON)
    specs = [TrialSpec(p, 'kinematic', pedestrians=1, visible=False, max_steps=30,
                       scenario=str(scene), robot='envelope', time_budget=10.0,
                       fault_windows=True) for p in ('straight', 'decoupled')]
    results = [run_trial(s) for s in specs]
    walker = results[0]
    assert walker.at_fault_intrusions == len(walker.fault_windows) >= 1
    w = walker.fault_windows[0]
    assert w.pedestrians == [0] and w.first == max(0, w.step - 3)
    assert len(w.states) == len(w.crowd) == w.step - w.first + 2
    report = decompose(specs, results, 'head on')
    s = report.planners['straight']
    assert s.trials == 1 and s.events == walker.at_fault_intrusions
    assert s.unavoidable + s.oracle_avoids + s.rest == s.events
    assert s.oracle_avoids == 0           # the blind walker has no predictor: same walk
    lip = pipeline.robot_lip('envelope')
    for e in report.events:
        win = next(v for v in results[specs.index(next(
            sp for sp in specs if sp.planner == e.planner))].fault_windows
            if v.step == e.step)
        assert (e.category == 'unavoidable') == all(e.unavoidable_from.values())
        for k, unavoidable in e.unavoidable_from.items():
            j = e.step - k - win.first
            if not unavoidable:       # every escape found replays without fault
                crowd = win.crowd[j:e.step - win.first + 2]
                assert not replay_escape(lip, win.states[j], e.escapes[k], crowd).any()
    # the blind walker walks into the person from 3 steps before: avoidable from there
    assert any(not e.unavoidable_from.get(3, True) for e in report.events
               if e.planner == 'straight')
    assert json.loads(json.dumps(report.to_json()))['planners']['straight']['events'] == \
        s.events


def test_bench_fault_report_cli(tmp_path, capsys) -> None:
    from command_line import main
    scene = tmp_path / 'head_on.yaml'
    scene.write_text(HEAD_ON)
    out = tmp_path / 'faults.json'
    assert main(['bench', '--scenario', str(scene), '--trials', '1', '--max-steps', '20',
                 '--planners', 'straight', '--fault-report', str(out),
                 '--plots', str(tmp_path / 'plots')]) == 0
    data = json.loads(out.read_text())
    assert data['planners']['straight']['events'] >= 1 and data['events']
    assert '(a) unavoid.' in capsys.readouterr().out
    assert (tmp_path / 'plots' / 'fault_decomposition.png').stat().st_size > 5_000
    # refused in one line, exit 2: a crowd that sees the robot, the MuJoCo robot, both flags
    assert main(['bench', '--predictor', 'oracle', '--planners', 'decoupled']) == 2
    assert 'sees the robot' in capsys.readouterr().err
    assert main(['bench', '--invisible', '--fault-report', str(out), '--robot-model',
                 'mujoco', '--planners', 'decoupled']) == 2
    assert main(['bench', '--invisible', '--fault-report', str(out), '--predictor',
                 'oracle']) == 2

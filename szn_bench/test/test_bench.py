"""szn bench: trials run every planner deterministically; metrics and figures come out."""
import json
import math

import numpy as np
import pytest

from szn_bench.episode import run_trial
from szn_bench.trial import PLANNERS, TrialResult, TrialSpec
from szn_bench.summary import summarize


@pytest.mark.parametrize('planner', PLANNERS)
def test_every_planner_walks_a_short_trial(planner) -> None:
    res = run_trial(TrialSpec(planner, 'orca', pedestrians=5, seed=3, max_steps=6,
                              robot='paper'))
    assert res.steps == 6 and not res.reached
    assert len(res.speeds) == 6 and all(0.0 <= s <= 1.2 for s in res.speeds)
    assert res.path_length > 0.3                       # it left the start
    assert math.isfinite(res.min_distance)
    if planner in ('straight', 'orca'):
        assert not res.solve_times
    else:
        assert len(res.solve_times) == 6 and all(t > 0 for t in res.solve_times)


def test_trials_are_deterministic() -> None:
    # (the largest time budget szn_mpc allows, which a loaded machine does not hit: a
    # timeout would change the plan)
    spec = TrialSpec('decoupled', 'social_force', pedestrians=8, seed=5, max_steps=5,
                     time_budget=10.0)
    a, b = run_trial(spec), run_trial(spec)
    assert a.speeds == b.speeds and a.min_distance == b.min_distance
    assert a.statuses == b.statuses


def test_summary_counts_what_happened() -> None:
    def trial(reached, steps, dmin, fault=0, passive=0, freeze=0, fallbacks=0):
        return TrialResult(spec={}, reached=reached, steps=steps, start=[0, 0], goal=[6, 8],
                           speeds=[0.5] * steps, solve_times=[0.01] * steps,
                           statuses=[0] * steps,
                           fallbacks=[4] * fallbacks + [0] * (steps - fallbacks),
                           min_distance=dmin, touchdown_min_distance=dmin + 0.1,
                           at_fault_intrusions=fault, passive_intrusions=passive,
                           freezing_steps=freeze, path_length=0.2 * steps)
    s = summarize([trial(True, 40, 0.7, freeze=2), trial(True, 60, 0.3, 1, 2, 4, 20),
                   trial(False, 100, 0.45, 0, 3, 30, 80)])
    assert s['success_rate'] == pytest.approx(2 / 3)
    assert s['steps_to_goal']['median'] == 50
    assert s['safe_rate'] == pytest.approx(1 / 3)
    assert s['at_fault_rate'] == pytest.approx(1 / 3)
    assert s['passive_rate'] == pytest.approx(2 / 3)
    assert s['freezing_steps_per_trial']['median'] == 4
    assert s['freezing_steps_per_trial']['mean'] == pytest.approx(12.0)
    assert s['fallback_rate'] == pytest.approx(100 / 200)
    assert s['touchdown_min_distance_m']['min'] == pytest.approx(0.4)
    assert s['frequency_hz'] == pytest.approx(100.0)
    assert s['path_length_ratio']['n'] == 2
    floor = trial(True, 10, 0.6)
    floor.fallbacks = []                     # a planner-less floor has no solves
    assert summarize([floor])['fallback_rate'] is None


def test_trial_safety_is_continuous_and_blames_the_walker(tmp_path) -> None:
    # the blind walker heads for (6, 0); a person walks head-on at it on rails from
    # (5.3, 0) at 1 m/s, through it between two touchdowns (0.23 m at the nearest one)
    scene = tmp_path / 'head_on.yaml'
    scene.write_text('size: [8.0, 3.0]\norigin: [-1.0, -1.5]\nrobot_start: [0.0, 0.0]\n'
                     'robot_goal: [6.0, 0.0]\non_arrival: stop\ncrowd: kinematic\n'
                     'pedestrians:\n  - {start: [5.3, 0.0], waypoints: [[-5.0, 0.0]], '
                     'speed: 1.0}\n')
    res = run_trial(TrialSpec('straight', 'kinematic', pedestrians=1, visible=False,
                              max_steps=30, scenario=str(scene), robot='paper'))
    assert res.min_distance < res.touchdown_min_distance
    assert res.min_distance < 0.1 and not res.safe
    # the blind walker keeps walking into the person: at fault
    assert res.at_fault_intrusions >= 1
    assert res.freezing_steps == 0 and res.fallback_rate is None
    d = res.to_json()
    assert d['at_fault'] and d['safe'] is False and d['fallback_rate'] is None


def test_bench_cli_writes_json_and_figures(tmp_path, capsys) -> None:
    from command_line import main
    rc = main(['bench', '--trials', '1', '--pedestrians', '5', '--max-steps', '3',
               '--crowd', 'orca', '--planners', 'decoupled,straight',
               '--json', str(tmp_path / 'b.json'), '--plots', str(tmp_path / 'plots')])
    assert rc == 0
    data = json.loads((tmp_path / 'b.json').read_text())
    assert set(data['summary']) == {'decoupled', 'straight'}
    assert (tmp_path / 'plots' / 'benchmark.png').stat().st_size > 10_000
    assert (tmp_path / 'plots' / 'storyboard_decoupled.png').stat().st_size > 10_000
    assert 'decoupled' in capsys.readouterr().out
    assert main(['bench', '--planners', 'teleport']) == 2


def test_bench_runs_a_scenario(tmp_path, capsys) -> None:
    from command_line import main
    rc = main(['bench', '--scenario', 'hw_oncoming_pair', '--trials', '2', '--max-steps', '4',
               '--planners', 'straight,decoupled', '--json', str(tmp_path / 'b.json')])
    assert rc == 0
    out = capsys.readouterr().out
    assert 'scenario hw_oncoming_pair, kinematic, 2 pedestrians, invisible robot' in out
    assert all(c in out for c in ('at-fault', 'freeze', 'fallb'))
    data = json.loads((tmp_path / 'b.json').read_text())
    for p in ('straight', 'decoupled'):
        s = data['summary'][p]
        assert {'at_fault_rate', 'passive_rate', 'freezing_steps_per_trial',
                'fallback_rate', 'touchdown_min_distance_m'} <= set(s)
        starts = [t['start'] for t in data['trials'][p]]
        assert all(x == 0.0 and -0.25 <= y <= 0.25 for x, y in starts)
        assert starts[0] != starts[1]          # the scene leaves the start's y random
    assert data['summary']['straight']['fallback_rate'] is None
    assert 0.0 <= data['summary']['decoupled']['fallback_rate'] <= 1.0
    assert main(['bench', '--scenario', 'no_such_scene']) == 2
    assert main(['bench', '--scenario', 'hw_oncoming_pair', '--crowd', 'replay']) == 2


def test_planners_meet_the_same_trial() -> None:
    # a seed fixes the start and the crowd, whatever the planner
    a = run_trial(TrialSpec('straight', 'orca', pedestrians=5, seed=9, max_steps=1,
                            keep_frames=True))
    b = run_trial(TrialSpec('dcbf', 'orca', pedestrians=5, seed=9, max_steps=1,
                            keep_frames=True))
    np.testing.assert_allclose(a.frames[0]['pedestrians'], b.frames[0]['pedestrians'])
    assert a.start == b.start


def test_storyboard_frames_show_robot_and_crowd_at_the_same_instant() -> None:
    from szn_sim.crowd import make_crowd
    from szn_sim.crowd.scene import Scene
    run = run_trial(TrialSpec('straight', 'orca', pedestrians=5, seed=4, max_steps=3,
                              keep_frames=True))
    rng = np.random.default_rng(4)            # the trial's own draws, in its order
    scene = Scene.paper().with_robot_start(rng)
    crowd = make_crowd('orca', 5, rng, scene, robot_visible=True)
    np.testing.assert_allclose(run.frames[0]['robot'][:2], run.start)
    np.testing.assert_allclose(run.frames[0]['pedestrians'], crowd.positions)
    start = np.asarray(run.start)
    crowd.step(0.4, start, (np.asarray(run.frames[1]['robot'][:2]) - start) / 0.4)
    np.testing.assert_allclose(run.frames[1]['pedestrians'], crowd.positions, atol=1e-9)


def test_orca_robot_speed_cap_is_honoured(capsys) -> None:
    slow = run_trial(TrialSpec('orca', 'orca', pedestrians=5, seed=2, max_steps=8,
                               orca_max_speed=0.5))
    fast = run_trial(TrialSpec('orca', 'orca', pedestrians=5, seed=2, max_steps=8,
                               orca_max_speed=1.2))
    assert max(slow.speeds) <= 0.5 + 1e-6 and max(fast.speeds) <= 1.2 + 1e-6
    assert fast.path_length > 1.8 * slow.path_length      # it walked faster, not farther off
    from command_line import main
    assert main(['bench', '--planners', 'orca', '--orca-max-speed', '0']) == 2
    assert 'orca-max-speed' in capsys.readouterr().err
    assert main(['bench', '--planners', 'orca', '--orca-radius', '0']) == 2
    assert 'orca-radius' in capsys.readouterr().err


@pytest.mark.parametrize('planner', ['straight', 'decoupled'])
def test_step_length_bounds_the_robot(planner) -> None:
    runs = {s: run_trial(TrialSpec(planner, 'orca', pedestrians=5, seed=5, max_steps=6,
                                   step_length=s, robot='paper')) for s in (0.2, 0.35)}
    for s, run in runs.items():
        assert max(run.speeds) * 0.4 <= s + 1e-6
    assert runs[0.35].path_length > 1.3 * runs[0.2].path_length


def test_the_bench_runs_the_robots_step_loop() -> None:
    # the command solved at touchdown k is executed in step k + 1 (the low level latches
    # it at the next touchdown) and planned from the LIP prediction of x_{k+1}: each plan
    # starts where the robot then is; with no command yet, step 0 is stepped in place
    run = run_trial(TrialSpec('decoupled', 'orca', pedestrians=5, seed=3, max_steps=5,
                              robot='paper', keep_frames=True))
    assert run.speeds[0] == pytest.approx(0.0, abs=1e-9)
    for k in range(4):
        np.testing.assert_allclose(run.frames[k]['plan'][0], run.frames[k + 1]['robot'],
                                   atol=1e-9)
    assert max(run.speeds[1:]) > 0.1


def test_social_violins_draw_the_social_metric_per_planner(tmp_path) -> None:
    """szn bench --plots: social_metric.png (the paper's Experiment 1 c); planners without
    a social metric (the floors) are left out, nothing at all draws nothing."""
    from types import SimpleNamespace

    from szn_bench.summary import social_violins
    results = {'decoupled': [SimpleNamespace(social_metric=[0.1, 0.3, 9.0])],
               'decoupled_nostl': [SimpleNamespace(social_metric=[0.2, 0.4])],
               'straight': [SimpleNamespace(social_metric=[])]}
    social_violins(results, tmp_path / 'social.png', 'a title')
    assert (tmp_path / 'social.png').stat().st_size > 1000
    social_violins({'straight': results['straight']}, tmp_path / 'none.png', 'x')
    assert not (tmp_path / 'none.png').exists()


def _bench_args(argv: list[str]):
    import argparse

    from szn_bench import bench_cmd
    parser = argparse.ArgumentParser()
    bench_cmd.add_arguments(parser)
    return parser.parse_args(argv)


def test_planner_parameters_are_checked_by_the_nodes_tables() -> None:
    from szn_bench.bench_cmd import planner_parameters
    mpc, prediction, lip = planner_parameters(_bench_args([
        '--set', 'szn_mpc.horizon=5', '--set', 'szn_mpc.w_goal=2', '--set',
        'szn_prediction.z_mode=sampled', '--set', 'szn_mpc.restart_violation=.inf',
        '--safety-distance', '2.5', '--robot', 'paper', '--set-coverage', '0']))
    # the flags are short forms of --set; their ranges are the tables' ([0, 3] m here)
    assert mpc == {'horizon': 5, 'w_goal': 2.0, 'restart_violation': math.inf,
                   'safety_distance': 2.5, 'robot': 'paper'}
    assert isinstance(mpc['w_goal'], float)
    assert prediction == {'z_mode': 'sampled', 'calibration_coverage': 0.0}
    assert lip.dx_bounds == (-0.2, 0.2)
    assert planner_parameters(_bench_args([])) == ({}, {}, planner_parameters(
        _bench_args(['--robot', 'envelope']))[2])


@pytest.mark.parametrize('argv, error', [
    (['--set', 'szn_mpc.horizon'], 'expected NODE.NAME=VALUE'),
    (['--set', 'crowd_sim.seed=3'], 'runs the parameters of szn_mpc and szn_prediction'),
    (['--set', 'lowlevel_controller.step_width=0.3'], 'not of'),
    (['--set', 'szn_mpc.no_such=1'], 'szn_mpc has no parameter'),
    (['--set', 'szn_mpc.mode=dcbf'], 'not taken by the bench (the planner follows'),
    (['--set', 'szn_prediction.frame_id=map'], 'not taken by the bench'),
    (['--set', 'szn_mpc.horizon=9'], 'parameter horizon: 9 is outside [1, 7]'),
    (['--set', 'szn_mpc.horizon=4.5'], 'parameter horizon: expected int'),
    (['--set', 'szn_mpc.on_infeasible=run'], "'run' is not one of"),
    (['--set', 'szn_mpc.w_goal=[1'], 'not valid YAML'),
    (['--set', 'szn_mpc.min_velocity=1.5'], "min_velocity must be finite and <= the robot's"),
    (['--set', 'szn_mpc.perception_stop_age=0.2'], 'perception_max_age must be below'),
    (['--set', 'szn_prediction.calibration_coverage=0.9995'], 'outside [0, 0.999]'),
    (['--safety-distance', '3.5'], '--safety-distance: parameter safety_distance: 3.5'),
    (['--set-coverage', '1.0'], '--set-coverage: parameter calibration_coverage'),
    (['--on-infeasible', 'run'], '--on-infeasible: parameter on_infeasible'),
    (['--robot', '/nonexistent/envelope.yaml'], '--robot: '),
    (['--safety-distance', '0.4', '--set', 'szn_mpc.safety_distance=0.3'], 'give one'),
])
def test_a_bad_planner_parameter_is_one_line_and_exit_2(argv, error, capsys) -> None:
    from command_line import main
    # (should one pass, it runs one short trial)
    assert main(['bench', '--planners', 'decoupled', '--trials', '1', '--max-steps', '1',
                 '--pedestrians', '5'] + argv) == 2
    err = capsys.readouterr().err
    assert error in err and err.count('\n') == 1, err


def test_set_values_reach_the_trials(tmp_path) -> None:
    from command_line import main
    out = tmp_path / 'b.json'
    assert main(['bench', '--trials', '1', '--pedestrians', '5', '--max-steps', '2',
                 '--crowd', 'orca', '--planners', 'decoupled', '--robot', 'paper',
                 '--set', 'szn_mpc.horizon=3', '--set', 'szn_mpc.time_budget=5.0',
                 '--set', 'szn_prediction.sensory_radius=3.0', '--json', str(out)]) == 0
    data = json.loads(out.read_text())
    spec = data['trials']['decoupled'][0]['spec']
    assert spec['mpc'] == {'safety_distance': 0.5, 'horizon': 3}
    assert spec['time_budget'] == 5.0 and spec['robot'] == 'paper'
    assert spec['prediction'] == {'sensory_radius': 3.0}
    assert 'szn_mpc.horizon=3' in data['condition']
    # a trial without szn_prediction values records its spec without the key
    assert 'prediction' not in TrialSpec('decoupled').record()
    from szn_bench.episode import robot_lip, step_loop_for
    spec = TrialSpec('decoupled', robot='paper', mpc={'horizon': 3, 'w_goal': 2.0},
                     prediction={'sensory_radius': 3.0})
    loop = step_loop_for(spec, robot_lip(spec))
    assert loop.planner.cfg.horizon == 3 and loop.planner.cfg.w_goal == 2.0

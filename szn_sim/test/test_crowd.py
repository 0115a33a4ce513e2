"""The benchmark crowds (szn_sim.crowd): motion, reproducibility, reactions, replay, errors."""
import json
import os
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

import szn_sim
from szn_sim.crowd import crowd_params, load_scenario, make_crowd, PedestrianSpec, Scene, \
    scenario_names
from szn_sim.crowd.replay import default_data_dir
from szn_sim.crowd.scene import scene_from_dict

SIMULATED = ('social_force', 'orca')
HW_START, HW_GOAL = (0.0, 0.0), (5.72, 1.18)


def _rng(seed: int = 0) -> np.random.Generator:
    return np.random.default_rng(seed)


def _run(crowd, steps: int, dt: float = 0.4, robot=None):
    """Positions after every step, (steps, n, 2), with a standing robot (or none)."""
    out = []
    for _ in range(steps):
        crowd.step(dt, robot, None if robot is None else (0.0, 0.0))
        out.append(crowd.positions)
    return np.array(out)


@pytest.mark.parametrize('kind', SIMULATED)
def test_pedestrians_walk_to_their_goals_at_human_speeds(kind) -> None:
    crowd = make_crowd(kind, 12, _rng(), Scene.paper(), robot_visible=False)
    p0, goals = crowd.positions, crowd.goals
    assert np.all(np.linalg.norm(p0 - crowd.scene.robot_start, axis=1) >= 1.0)
    track = _run(crowd, 5)
    assert np.all(np.isfinite(track)) and np.all(np.isfinite(crowd.velocities))
    progress = np.linalg.norm(goals - p0, axis=1) - np.linalg.norm(goals - track[-1], axis=1)
    speeds = progress / 2.0   # over 5 x 0.4 s, toward the goal [m/s]
    assert np.median(speeds) > 0.8 and np.all(speeds > 0.2), speeds
    v = np.linalg.norm(crowd.velocities, axis=1)
    assert np.all(v < 1.4 * 1.3 + 1e-6) and np.median(v) > 0.8, v


@pytest.mark.parametrize('kind', SIMULATED)
def test_density_stays_constant_with_new_goals(kind) -> None:
    crowd = make_crowd(kind, 30, _rng(3), Scene.paper(), robot_visible=False)
    first_goals = crowd.goals
    track = _run(crowd, 100)     # the benchmark's 40 s
    assert track.shape == (100, 30, 2) and np.all(np.isfinite(track))
    lo, hi = crowd.scene.bounds
    assert np.all(track >= lo - 0.5) and np.all(track <= hi + 0.5)
    assert np.mean(np.any(crowd.goals != first_goals, axis=1)) > 0.8
    assert np.array_equal(crowd.ids, np.arange(30))


@pytest.mark.parametrize('kind', SIMULATED)
def test_fixed_seed_reproduces_the_crowd(kind) -> None:
    def trial(seed):
        crowd = make_crowd(kind, 8, _rng(seed), robot_visible=True)
        return crowd.scene.robot_start, _run(crowd, 10, robot=crowd.scene.robot_start)
    (s1, a), (s2, b), (s3, c) = trial(5), trial(5), trial(6)
    assert s1 == s2 and np.array_equal(a, b)
    assert s1 != s3 and not np.allclose(a, c)


def _head_on(kind: str, visible: bool, **params) -> float:
    """Closest approach of a pedestrian walking head-on at a standing robot [m]."""
    scene = Scene(name='head_on', size=(10.0, 4.0), origin=(0.0, -2.0), robot_start=(5.0, 0.0),
                  on_arrival='stop', pedestrians=(
                      PedestrianSpec(start=(1.0, 0.05), waypoints=((9.0, 0.05),), speed=1.2),))
    crowd = make_crowd(kind, None, _rng(), scene, robot_visible=visible, **params)
    track = _run(crowd, 80, dt=0.1, robot=(5.0, 0.0))
    assert track[-1, 0, 0] > 7.0, 'the pedestrian passes the robot'
    return float(np.min(np.linalg.norm(track[:, 0] - [5.0, 0.0], axis=1)))


def test_a_stronger_social_force_keeps_more_distance() -> None:
    library = _head_on('social_force', True, forces={'social_force': {'factor': 5.1}})
    default = _head_on('social_force', True)            # the calibrated factor 10
    strong = _head_on('social_force', True, forces={'social_force': {'factor': 20.0}})
    assert library + 0.1 < default < strong - 0.1, (library, default, strong)


@pytest.mark.parametrize('kind', SIMULATED)
def test_a_visible_robot_is_avoided(kind) -> None:
    blind, seen = _head_on(kind, False), _head_on(kind, True)
    assert blind < 0.1, 'an invisible robot is walked through'
    assert seen > blind + 0.25, (blind, seen)
    if kind == 'orca':
        assert seen > 0.55, 'ORCA keeps the two 0.3 m radii apart'


def test_robot_position_none_means_no_robot() -> None:
    scene = Scene(name='x', size=(10.0, 4.0), origin=(0.0, -2.0), robot_start=(5.0, 0.0),
                  pedestrians=(PedestrianSpec(start=(1.0, 0.05), waypoints=((9.0, 0.05),)),))
    a = make_crowd('orca', None, _rng(), scene, robot_visible=True)
    b = make_crowd('orca', None, _rng(), scene, robot_visible=False)
    np.testing.assert_allclose(_run(a, 20), _run(b, 20, robot=(5.0, 0.0)), atol=1e-5)


def test_stationary_pedestrians_stand_and_walkers_follow_their_route() -> None:
    scene = load_scenario('hw_stationary_and_approaching')
    for kind in SIMULATED:
        crowd = make_crowd(kind, None, _rng(), scene, robot_visible=True)
        p0 = crowd.positions
        track = _run(crowd, 25, robot=HW_START)
        np.testing.assert_allclose(track[:, :3], np.broadcast_to(p0[:3], track[:, :3].shape),
                                   atol=1e-6)
        # the two walkers head for the robot's side of the room (x decreasing)...
        assert np.all(track[8, 3:, 0] < p0[3:, 0] - 2.0)
        # ...and turn around at the end of the route (on_arrival: reverse)
        assert np.all(track[-1, 3:, 0] > track[:, 3:, 0].min(axis=0) + 0.5)


def test_shipped_scenarios_load() -> None:
    names = scenario_names()
    assert {'paper_open_space', 'hw_stationary_and_approaching', 'hw_crossing',
            'hw_alongside_and_opposite', 'hw_two_groups_approaching'} <= set(names)
    assert load_scenario('paper_open_space') == Scene.paper()
    for name in names:
        scene = load_scenario(name)
        if name.startswith('hw_'):
            # the start is (0, 0), or sampled around it (the oncoming scenes)
            lo, hi = scene.robot_start_y_range
            assert scene.size == (6.0, 3.0) and (scene.robot_start == HW_START or (
                scene.robot_start is None and lo <= 0.0 <= hi and hi - lo <= 0.5))
            assert scene.robot_goal == HW_GOAL and scene.scripted
            for kind in SIMULATED + ('kinematic',):   # every scene runs in every model
                crowd = make_crowd(kind, None, _rng(), scene, robot_visible=True)
                assert np.all(np.isfinite(_run(crowd, 3, robot=HW_START)))
    oncoming = [n for n in names if n.startswith('hw_') and 'oncoming' in n]
    assert len(oncoming) >= 4
    assert all(load_scenario(n).crowd == 'kinematic' for n in oncoming)


def test_kinematic_pedestrians_walk_straight_through_everything() -> None:
    # the oncoming pair walks its lines at 1.2 m/s: no reaction to the robot standing on
    # its way (visible or not) nor to each other, and it stops at the end of its route
    scene = replace(load_scenario('hw_oncoming_pair'), robot_start=HW_START)
    crowd = make_crowd('kinematic', None, _rng(), scene, robot_visible=True)
    assert not crowd.robot_visible
    p0 = crowd.positions
    track = _run(crowd, 10, robot=(3.0, 0.35))         # robot right on the upper line
    np.testing.assert_allclose(track[:, :, 1], np.broadcast_to(p0[:, 1], (10, 2)))
    np.testing.assert_allclose(track[-1, :, 0], p0[:, 0] - 1.2 * 4.0)
    np.testing.assert_allclose(np.linalg.norm(crowd.velocities, axis=1), 1.2)
    track = _run(crowd, 30)
    assert np.all(np.abs(np.diff(track[-3:, :, 0], axis=0)) < 1e-12)   # stopped...
    np.testing.assert_allclose(track[-1, :, 0], -3.0 + scene.goal_tolerance, atol=0.13)
    # the social force with an invisible robot still pushes the pair apart and off its
    # lines: why the oncoming scenes need the kinematic crowd
    sf = make_crowd('social_force', None, _rng(), scene, robot_visible=False)
    drift = np.abs(_run(sf, 10)[:, :, 1] - p0[:, 1]).max()
    assert drift > 0.05, drift
    # a kinematic pedestrian turns at its waypoints and stands at speed 0
    scene = Scene(name='k', size=(6.0, 3.0), origin=(0.0, -1.5), robot_start=HW_START,
                  on_arrival='reverse', pedestrians=(
                      PedestrianSpec(start=(1.0, 0.0), waypoints=((3.0, 0.0), (3.0, 1.0)),
                                     speed=1.0),
                      PedestrianSpec(start=(5.0, 1.0), speed=0.0)))
    crowd = make_crowd('kinematic', None, _rng(), scene)
    track = _run(crowd, 10)
    assert track[:, 0, 1].max() > 0.3 and np.all(track[:, 1] == [5.0, 1.0])


@pytest.mark.parametrize('kind,params,match', [
    ('walkers', {}, 'unknown crowd kind'),
    ('orca', {'radus': 0.3}, r"unknown parameters \['radus'\]"),
    ('orca', {'radius': -1.0}, 'radius'),
    ('social_force', {'max_substep': 0.0}, 'max_substep'),
    ('orca', {'max_speed_factor': 0.5}, 'max_speed_factor'),
    ('replay', {}, 'robot is always invisible'),
    ('social_force', {'forces': {'social': {'factor': 9.0}}}, "'social' is not one of"),
    ('social_force', {'forces': {'social_force': {'factr': 9.0}}}, "unknown parameter 'factr'"),
    ('social_force', {'forces': {'social_force': {'factor': 0}}}, 'non-zero'),
])
def test_bad_crowd_parameters_are_clear_errors(kind, params, match) -> None:
    with pytest.raises(ValueError, match=match):
        make_crowd(kind, 5, _rng(), robot_visible=True, **params)


def test_bad_sizes_and_steps_are_clear_errors() -> None:
    with pytest.raises(ValueError, match='n_pedestrians'):
        make_crowd('orca', 0, _rng())
    with pytest.raises(ValueError, match='cannot place 400'):
        make_crowd('orca', 400, _rng())
    with pytest.raises(ValueError, match='scripts 5 pedestrians'):
        make_crowd('orca', 7, _rng(), load_scenario('hw_stationary_and_approaching'))
    with pytest.raises(ValueError, match='numpy.random.Generator'):
        make_crowd('orca', 5, 3)
    crowd = make_crowd('orca', 5, _rng())
    before = crowd.positions
    for dt in (0.0, -0.4, float('nan')):
        with pytest.raises(ValueError, match='dt'):
            crowd.step(dt, (1.0, 1.0), (0.0, 0.0))
    with pytest.raises(ValueError, match='robot_position'):
        crowd.step(0.4, (float('nan'), 1.0), (0.0, 0.0))
    with pytest.raises(ValueError, match='robot_velocity'):
        crowd.step(0.4, (1.0, 1.0), (0.0, 0.0, 1.0))
    assert np.array_equal(crowd.positions, before), 'a rejected step changes nothing'


@pytest.mark.parametrize('data,match', [
    ({'size': [6.0]}, 'size'),
    ({'sise': [6.0, 3.0]}, r"unknown scenario keys \['sise'\]"),
    ({'on_arrival': 'vanish'}, 'on_arrival'),
    ({'speed_range': [1.4, 1.0]}, 'speed_range'),
    ({'pedestrians': [{'start': [1, 1], 'speed': 1.0}]}, 'needs waypoints'),
    ({'pedestrians': [{'start': [1, 1], 'waypoints': [[2, 2]], 'sped': 1}]}, 'unknown keys'),
    ({'pedestrians': [{'start': [1, 1], 'waypoints': [[2, 2]]}], 'groups': [[0, 3]]}, 'group'),
    ({'crowd': 'rails'}, r"crowd 'rails'"),
])
def test_bad_scenarios_are_clear_errors(data, match) -> None:
    with pytest.raises(ValueError, match=match):
        scene_from_dict(data)


def test_bad_scenario_files_name_the_file(tmp_path) -> None:
    bad = tmp_path / 'bad.yaml'
    bad.write_text('size: [6.0, 3.0]\nrobot_goal: [1, nan]\n')
    with pytest.raises(ValueError, match='bad.yaml: robot_goal'):
        load_scenario(bad)
    with pytest.raises(ValueError, match='unknown scenario'):
        load_scenario('no_such_scene')


def test_importing_pysocialforce_leaves_logging_and_cwd_alone(tmp_path) -> None:
    code = ('import logging; from szn_sim.crowd.social_force import import_pysocialforce; '
            'import_pysocialforce(); r = logging.getLogger(); '
            'print(r.level, len(r.handlers), logging.root.manager.disable)')
    # the szn_sim under test, wherever pytest imported it from
    src = str(Path(szn_sim.__file__).resolve().parents[1])
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([src, os.environ.get('PYTHONPATH', '')]))
    out = subprocess.run([sys.executable, '-c', code], cwd=tmp_path, capture_output=True,
                         text=True, env=env)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ['30', '0', '0']   # WARNING, no handlers, not disabled
    assert out.stderr == '' and list(tmp_path.iterdir()) == []


# --- replay -------------------------------------------------------------------------------

def _write_recording(root: Path, rows) -> Path:
    """An ETH/UCY-format univ/test split (frame ped x y, 10 frame ids = 0.4 s apart)."""
    (root / 'univ' / 'test').mkdir(parents=True)
    (root / 'univ' / 'test' / 'rec.txt').write_text(
        ''.join(f'{f:.1f}\t{p:.1f}\t{x:.6f}\t{y:.6f}\n' for f, p, x, y in sorted(rows)))
    (root / 'splits.json').write_text(json.dumps(
        {'splits': {'univ': {'test': ['univ/test/rec.txt']}}}))
    return root


@pytest.fixture
def recording(tmp_path) -> Path:
    """Pedestrian 7 walks +x at 1 m/s for 4 s; 9 walks -y and leaves after 2 s."""
    rows = [(10 * k, 7, 2.0 + 0.4 * k, 3.0) for k in range(11)]
    rows += [(10 * k, 9, 5.0, 6.0 - 0.4 * k) for k in range(6)]
    return _write_recording(tmp_path, rows)


def test_replay_plays_the_recording_back(recording) -> None:
    scene = Scene(name='room', size=(8.0, 8.0))
    crowd = make_crowd('replay', 2, _rng(), scene, robot_visible=False, data_dir=recording,
                       duration=4.0, start=0.0)
    # bounding box x 2..6, y 3..6 centred on the area's centre (4, 4)
    shift = np.array([0.0, -0.5])
    assert crowd.ids.tolist() == [7, 9]
    np.testing.assert_allclose(crowd.positions, np.array([[2.0, 3.0], [5.0, 6.0]]) + shift)
    crowd.step(0.2)   # half a frame: interpolated
    np.testing.assert_allclose(crowd.positions, np.array([[2.2, 3.0], [5.0, 5.8]]) + shift)
    np.testing.assert_allclose(crowd.velocities, [[1.0, 0.0], [0.0, -1.0]])
    for _ in range(10):
        crowd.step(0.2, (2.6, 3.5), (1.0, 0.0))   # the robot is ignored
    assert crowd.ids.tolist() == [7]  # 9's track ended at 2.0 s
    np.testing.assert_allclose(crowd.positions, [[4.2, 2.5]])
    for _ in range(10):
        crowd.step(0.4)
    assert crowd.ids.size == 0 and crowd.positions.shape == (0, 2)


def test_replay_crops_to_the_area_and_thins_to_n(tmp_path) -> None:
    rows = [(10 * k, p, 1.0 + 0.3 * k + 0.01 * p, 0.5 * p) for p in range(1, 21)
            for k in range(20)]
    root = _write_recording(tmp_path, rows)
    small = Scene(name='strip', size=(4.0, 20.0))
    crowd = make_crowd('replay', 5, _rng(1), small, robot_visible=False, data_dir=root,
                       duration=8.0)
    counts = []
    for _ in range(20):
        lo, hi = small.bounds
        assert np.all(crowd.positions >= lo) and np.all(crowd.positions <= hi)
        counts.append(len(crowd.ids))
        crowd.step(0.4)
    assert 3.5 <= np.mean(counts[:10]) <= 6.5, counts
    with pytest.raises(ValueError, match='splits.json'):
        make_crowd('replay', 5, _rng(), robot_visible=False, data_dir=tmp_path / 'none')


def test_replay_of_the_real_univ_test_split() -> None:
    # the UNIV test split ships in data/eth_ucy: the default folder holds it
    assert (default_data_dir() / 'splits.json').is_file(), default_data_dir()
    for n in (5, 30):
        crowd = make_crowd('replay', n, _rng(n), Scene.paper(), robot_visible=False)
        assert crowd.source.endswith(('students001.txt', 'students003.txt'))
        counts, speeds = [], []
        for _ in range(100):
            crowd.step(0.4)
            counts.append(len(crowd.ids))
            speeds.append(np.linalg.norm(crowd.velocities, axis=1))
        assert abs(np.mean(counts) - n) <= max(2.0, 0.2 * n), (n, np.mean(counts))
        assert 0.2 < np.median(np.concatenate(speeds)) < 1.6


def test_every_kind_documents_its_parameters() -> None:
    assert set(crowd_params('orca')) >= {'max_substep', 'radius', 'robot_radius'}
    assert set(crowd_params('social_force')) == {'max_substep', 'forces'}
    assert set(crowd_params('replay')) == {'data_dir', 'files', 'duration', 'start'}
    assert set(crowd_params('kinematic')) == {'max_substep'}
    assert replace(Scene.paper(), robot_start=(0.0, 2.0)).with_robot_start(_rng()) \
        .robot_start == (0.0, 2.0)

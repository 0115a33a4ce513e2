"""Scenario files with a wrong structure are one ValueError naming the file and the field
(they were TypeError tracebacks: ``waypoints: [3.0, -0.3]``, ``start: 5``,
``pedestrians: 5``), hostile YAML is refused like a launch file, and pedestrians placed on
the robot's start or absurdly far away are warned about."""
from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pytest

from szn_sim.crowd import load_scenario, scenario_names
from szn_sim.crowd.scene import placement_warnings

ROOM = 'size: [6.0, 3.0]\norigin: [0.0, -1.5]\nrobot_start: [0.0, 0.0]\n' \
       'robot_goal: [5.72, 1.18]\n'


def scenario(tmp_path: Path, text: str, data: bytes | None = None) -> Path:
    path = tmp_path / 'scene.yaml'
    path.write_bytes(data if data is not None else (ROOM + text).encode())
    return path


@pytest.mark.parametrize('text, message', [
    ('pedestrians:\n  - {start: [2.0, 1.0], waypoints: [3.0, -0.3], speed: 1.0}\n',
     r'pedestrians\[0\]\.waypoints\[0\] \(a list of \[x, y\] points\): expected two numbers'),
    ('pedestrians:\n  - {start: 5, waypoints: [[3.0, -0.3]]}\n',
     r'pedestrians\[0\]\.start: expected two numbers \[x, y\], got 5'),
    ('pedestrians: 5\n', 'pedestrians: expected a list of pedestrians'),
    ('pedestrians:\n  - {start: [2.0, 1.0], waypoints: 7}\n',
     r'pedestrians\[0\]\.waypoints: expected a list of \[x, y\] points'),
    ('pedestrians:\n  - {start: [1, 1], speed: 0}\n  - {start: [2, 1], speed: 0}\n'
     'groups: 3\n', 'groups: expected a list of index lists'),
    ('pedestrians:\n  - {start: [1, 1], speed: 0}\n  - {start: [2, 1], speed: 0}\n'
     'groups: [[0, one]]\n', r'groups\[0\]: expected pedestrian indices'),
    ('pedestrians:\n  - {start: [1, 1], speed: fast, waypoints: [[2, 2]]}\n',
     r'pedestrians\[0\]\.speed: expected a number'),
    ('pedestrians:\n  - {start: [1, 1], speed: 0, colour: red}\n', 'unknown keys'),
    ('robot_start: 5\n', 'robot_start: expected two numbers'),
    ('a: &a [1, 1]\nb: *a\n', r'aliases \(\*a\) are not allowed'),
])
def test_a_badly_structured_scenario_is_one_line_naming_file_and_field(
        tmp_path: Path, text: str, message: str) -> None:
    path = scenario(tmp_path, text)
    with pytest.raises(ValueError, match=message) as info:
        load_scenario(path)
    assert str(path) in str(info.value) and '\n' not in str(info.value)
    assert len(str(info.value)) < 400


def test_invalid_utf8_and_long_values(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match='not UTF-8'):
        load_scenario(scenario(tmp_path, '', data=b'description: \xff\n'))
    with pytest.raises(ValueError) as info:
        load_scenario(scenario(tmp_path, 'robot_goal: ' + '[' + '1.0, ' * 20_000 + '1.0]\n'))
    assert len(str(info.value)) < 400


def test_pedestrians_on_the_robot_or_far_away_are_warned_about(tmp_path: Path) -> None:
    scene = load_scenario(scenario(tmp_path, 'pedestrians:\n'
                                   '  - {start: [0.2, 0.1], speed: 0}\n'
                                   '  - {start: [1.0e9, 0.0], waypoints: [[3, 0]]}\n'
                                   '  - {start: [3.0, 1.0], waypoints: [[-50.0, 0]]}\n'
                                   '  - {start: [6.2, 0.6], waypoints: [[3, 0]]}\n'))
    warnings = placement_warnings(scene)
    assert len(warnings) == 3, warnings
    assert warnings[0] == 'pedestrians[0] starts 0.22 m from the robot start: on the robot'
    assert warnings[1].startswith('pedestrians[1] start (1e+09, 0) is 1e+09 m outside')
    assert warnings[2].startswith('pedestrians[2] waypoint 0 (-50, 0) is 50 m outside')


def test_the_shipped_scenarios_raise_no_placement_warning() -> None:
    for name in scenario_names():
        assert placement_warnings(load_scenario(name)) == [], name


def test_crowd_sim_given_a_bad_scenario_is_one_fatal_line(tmp_path: Path) -> None:
    path = scenario(tmp_path, 'pedestrians:\n  - {start: [2.0, 1.0], waypoints: [3.0, -0.3]}\n')
    proc = subprocess.run(['szn', 'run', 'szn_sim', 'crowd_sim', '--ros-args', '-p',
                           f'scenario:={path}'], capture_output=True, text=True, timeout=120,
                          env={**os.environ, 'ROS_DOMAIN_ID': '230'})
    out = (proc.stdout + proc.stderr).strip().splitlines()
    assert proc.returncode == 2 and len(out) == 1 and '[FATAL]' in out[0], out
    assert 'waypoints[0]' in out[0]

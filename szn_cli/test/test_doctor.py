"""`szn doctor`: each check recognises the broken state it is for and names a fix."""
import json
import os
import subprocess
from pathlib import Path

import pytest

from szn_cli import doctor


def test_python_version_check() -> None:
    assert doctor.check_python((3, 11, 7)).status == doctor.OK
    bad = doctor.check_python((3, 12, 1))
    assert bad.status == doctor.FAIL
    assert '3.12.1' in bad.detail and 'python3.11' in bad.fix


def test_missing_build_tools_fail_with_install_hint() -> None:
    check = doctor.check_build_tools(which=lambda tool: None if tool == 'cmake' else '/x')
    assert check.status == doctor.FAIL
    assert 'cmake' in check.detail and 'apt-get install' in check.fix


def test_discovery_scope(monkeypatch) -> None:
    monkeypatch.setenv('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    assert doctor.check_discovery().status == doctor.OK
    monkeypatch.setenv('ROS_AUTOMATIC_DISCOVERY_RANGE', 'SUBNET')
    assert doctor.check_discovery().status == doctor.WARN
    monkeypatch.delenv('ROS_AUTOMATIC_DISCOVERY_RANGE')
    assert 'LOCALHOST' in doctor.check_discovery().fix


def test_rmw_check_starts_a_real_context(monkeypatch) -> None:
    assert doctor.check_rmw().detail == 'rmw_fastrtps_cpp'
    monkeypatch.setenv('RMW_IMPLEMENTATION', 'rmw_not_installed')
    bad = doctor.check_rmw()
    assert bad.status == doctor.FAIL and 'rmw_not_installed' in bad.detail


def test_dataset_check(tmp_path: Path) -> None:
    assert doctor.check_dataset(tmp_path / 'missing').status == doctor.WARN
    (tmp_path / 'splits.json').write_text('{}')
    (tmp_path / 'univ' / 'test').mkdir(parents=True)
    ok = doctor.check_dataset(tmp_path)
    assert ok.status == doctor.OK and 'univ' in ok.detail


def test_unrepaired_wheels_are_detected(tmp_path: Path) -> None:
    root = doctor.workspace_root()
    assert root is not None, 'tests run inside the workspace environment (env.sh)'
    cmake = tmp_path / 'share' / 'std_msgs' / 'cmake'
    cmake.mkdir(parents=True)
    (cmake / 'export.cmake').write_text(
        'INTERFACE_INCLUDE_DIRECTORIES "/opt/python/cp311-cp311/include/python3.11"\n')
    bad = doctor.check_wheel_repair(root, prefix=tmp_path)
    assert bad.status == doctor.FAIL and 'repair_ros_wheels.py' in bad.fix
    assert doctor.check_wheel_repair(root).status == doctor.OK  # the real venv is repaired


def test_unbuilt_package_fails(tmp_path: Path, monkeypatch) -> None:
    (tmp_path / 'env.sh').write_text('')
    (tmp_path / 'szn_ghost').mkdir()
    (tmp_path / 'szn_ghost' / 'package.xml').write_text(
        '<package format="3"><name>szn_ghost</name></package>')
    monkeypatch.setenv('SZN_WORKSPACE', str(tmp_path))
    checks = doctor.check_packages(doctor.workspace_root())
    assert [(c.name, c.status) for c in checks] == [('package szn_ghost', doctor.FAIL)]
    assert 'colcon build' in checks[0].fix


def test_doctor_passes_in_the_built_workspace() -> None:
    proc = subprocess.run(['szn', 'doctor', '--json'], capture_output=True, text=True)
    results = {c['name']: c for c in json.loads(proc.stdout)}
    assert proc.returncode == 0, proc.stdout
    for name in doctor.workspace_packages(Path(os.environ['SZN_WORKSPACE'])):
        assert results[f'package {name}']['status'] == doctor.OK
    assert results['rmw']['status'] == doctor.OK


def test_doctor_exits_nonzero_when_broken() -> None:
    env = dict(os.environ, RMW_IMPLEMENTATION='rmw_not_installed')
    proc = subprocess.run(['szn', 'doctor'], capture_output=True, text=True, env=env)
    assert proc.returncode == 1
    assert '[FAIL] rmw' in proc.stdout and 'fix:' in proc.stdout


@pytest.mark.parametrize('status', [doctor.OK, doctor.WARN, doctor.FAIL])
def test_check_record_is_json_serialisable(status: str) -> None:
    from dataclasses import asdict
    assert json.loads(json.dumps(asdict(doctor.Check('x', status, 'd', 'f'))))['status'] == status

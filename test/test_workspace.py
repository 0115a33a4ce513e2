"""Workspace-wide conventions and the bootstrap: what every package and `make setup` promise."""
import configparser
import importlib.util
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest
from catkin_pkg.package import parse_package

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = sorted(p.parent for p in ROOT.glob('*/package.xml'))
PYTHON_PACKAGES = [p for p in PACKAGES if (p / 'setup.py').is_file()]


def _load_setup_module():
    spec = importlib.util.spec_from_file_location('setup_workspace',
                                                  ROOT / 'tools' / 'setup_workspace.py')
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module


def test_colcon_lists_only_ros_package_types() -> None:
    out = subprocess.run(['colcon', 'list'], cwd=ROOT, capture_output=True, text=True,
                         check=True).stdout
    rows = [line.split('\t') for line in out.strip().splitlines()]
    assert {r[0] for r in rows} == {p.name for p in PACKAGES}, out
    for name, _, kind in rows:
        assert kind in ('(ros.ament_python)', '(ros.ament_cmake)'), f'{name}: {kind}'


@pytest.mark.parametrize('pkg', PACKAGES, ids=lambda p: p.name)
def test_package_xml_is_valid_format_3(pkg: Path) -> None:
    package = parse_package(str(pkg / 'package.xml'))
    package.validate()  # raises InvalidPackage with the reason
    assert package.package_format == 3
    assert package.name == pkg.name, 'the folder is named after the package'


@pytest.mark.parametrize('pkg', PYTHON_PACKAGES, ids=lambda p: p.name)
def test_ament_python_layout(pkg: Path) -> None:
    name = pkg.name
    assert (pkg / 'resource' / name).is_file(), 'ament index marker resource/<pkg>'
    cfg = configparser.ConfigParser()
    cfg.read(pkg / 'setup.cfg')
    # console scripts go to lib/<pkg> so that `ros2 run <pkg> <node>` finds them
    assert cfg['install']['install_scripts'] == f'$base/lib/{name}'
    assert cfg['develop']['script_dir'] == f'$base/lib/{name}'
    setup_py = (pkg / 'setup.py').read_text()
    # tests_require makes colcon fall back to unittest, where failing pytest tests look green
    assert 'tests_require=' not in setup_py
    assert re.search(r"extras_require=\{'test': \['pytest'\]\}", setup_py)
    assert (pkg / 'test').is_dir() and list((pkg / 'test').glob('test_*.py'))


def test_console_scripts_are_installed_under_lib_pkg() -> None:
    script = ROOT / 'install' / 'szn_cli' / 'lib' / 'szn_cli' / 'szn'
    assert script.is_file() and os.access(script, os.X_OK)


def test_env_sh_sets_up_the_workspace_shell() -> None:
    probe = ('source env.sh && python -c "import szn_msgs.msg" && '
             'printf "%s\\n" "$AMENT_PREFIX_PATH" "$RMW_IMPLEMENTATION" '
             '"$ROS_AUTOMATIC_DISCOVERY_RANGE" "$(command -v szn)"')
    env = {k: v for k, v in os.environ.items()
           if k not in ('AMENT_PREFIX_PATH', 'ROS_AUTOMATIC_DISCOVERY_RANGE',
                        'RMW_IMPLEMENTATION', 'VIRTUAL_ENV', 'PYTHONPATH')}
    out = subprocess.run(['bash', '-c', probe], cwd=ROOT, env=env, capture_output=True,
                         text=True)
    assert out.returncode == 0, out.stderr
    ament, rmw, scope, szn = out.stdout.splitlines()
    assert str(ROOT / '.venv') in ament.split(':')
    assert str(ROOT / 'install' / 'szn_msgs') in ament.split(':')
    assert (rmw, scope) == ('rmw_fastrtps_cpp', 'LOCALHOST')
    assert szn == str(ROOT / 'install' / 'szn_cli' / 'lib' / 'szn_cli' / 'szn')


def test_env_sh_keeps_a_users_discovery_choice() -> None:
    out = subprocess.run(['bash', '-c', 'source env.sh && echo $ROS_AUTOMATIC_DISCOVERY_RANGE'],
                         cwd=ROOT, env=dict(os.environ, ROS_AUTOMATIC_DISCOVERY_RANGE='SUBNET'),
                         capture_output=True, text=True)
    assert out.stdout.strip() == 'SUBNET'


def test_setup_rejects_a_wrong_python_with_a_clear_error() -> None:
    script = str(ROOT / 'tools' / 'setup_workspace.py')
    code = ('import sys; sys.version_info = (3, 10, 4, "final", 0); '
            f'sys.argv = ["setup_workspace.py"]; exec(open({script!r}).read())')
    proc = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True)
    assert proc.returncode == 2
    assert 'Python 3.11 is required' in proc.stderr and 'PYTHON=' in proc.stderr


def test_setup_names_missing_build_tools() -> None:
    setup = _load_setup_module()
    with pytest.raises(setup.SetupError, match='apt-get install build-essential cmake'):
        setup.check_tools(which=lambda tool: None if tool == 'c++' else '/usr/bin/' + tool)


def test_failed_download_says_what_to_retry(tmp_path: Path, monkeypatch) -> None:
    setup = _load_setup_module()
    reqs = tmp_path / 'requirements.txt'
    reqs.write_text('szn-no-such-package-anywhere==9.9.9\n')
    (tmp_path / 'constraints.txt').write_text('')
    monkeypatch.setattr(setup, 'REQUIREMENTS', reqs)
    monkeypatch.setattr(setup, 'CONSTRAINTS', tmp_path / 'constraints.txt')
    monkeypatch.setattr(setup, 'PIP_STAMP', tmp_path / 'stamp')
    # No index at all: pip fails the way it does when PyPI cannot be reached.
    monkeypatch.setenv('PIP_NO_INDEX', '1')
    monkeypatch.setenv('PIP_FIND_LINKS', str(tmp_path))
    with pytest.raises(setup.SetupError, match=r'check access to PyPI and re-run `make setup`'):
        setup.ensure_requirements()
    assert not (tmp_path / 'stamp').exists(), 'a failed install must not be stamped as done'


def test_source_digest_changes_with_content(tmp_path: Path, monkeypatch) -> None:
    setup = _load_setup_module()
    monkeypatch.setattr(setup, 'ROOT', tmp_path)
    (tmp_path / 'pkg').mkdir()
    (tmp_path / 'pkg' / 'a.py').write_text('x = 1\n')
    (tmp_path / 'pkg' / '__pycache__').mkdir()
    first = setup.digest([tmp_path / 'pkg'])
    (tmp_path / 'pkg' / '__pycache__' / 'a.pyc').write_bytes(b'junk')
    assert setup.digest([tmp_path / 'pkg']) == first, 'caches do not trigger a rebuild'
    (tmp_path / 'pkg' / 'a.py').write_text('x = 2\n')
    assert setup.digest([tmp_path / 'pkg']) != first


def test_second_setup_does_nothing() -> None:
    """`make setup` has already run (make test depends on it): a re-run does nothing."""
    proc = subprocess.run([sys.executable, str(ROOT / 'tools' / 'setup_workspace.py')],
                          capture_output=True, text=True, cwd=ROOT)
    assert proc.returncode == 0, proc.stderr
    assert 'dependencies up to date' in proc.stdout
    assert 'workspace build up to date' in proc.stdout
    assert '0 repaired' in proc.stdout
    assert 'colcon build:' not in proc.stdout and 'pip install' not in proc.stdout


def test_requirements_are_pinned() -> None:
    lines = (ROOT / 'requirements.txt').read_text().splitlines()
    reqs = [ln.split('#')[0].strip() for ln in lines]
    reqs = [r for r in reqs if r]
    assert reqs and all('==' in r for r in reqs), [r for r in reqs if '==' not in r]
    assert 'torch==2.13.0' in reqs
    ros = [r for r in reqs if r.startswith('ros-')]
    assert ros and all(r.startswith('ros-jazzy-') for r in ros)
    constraints = (ROOT / 'constraints.txt').read_text()
    for req in reqs:
        name = re.split(r'[\[=]', req)[0]
        assert re.search(rf'^{re.escape(name)}==', constraints, re.M | re.I), name

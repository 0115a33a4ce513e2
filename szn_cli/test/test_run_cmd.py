"""`szn run`: the `ros2 run` lookup in the ament index and lib/<package>/, listing,
argument pass-through and clear errors."""
import os
import subprocess
from pathlib import Path

import pytest


@pytest.fixture()
def fake_prefix(tmp_path: Path) -> dict[str, str]:
    """An ament prefix with package szn_fake_pkg: two executables, a data file, a subdir."""
    (tmp_path / 'share' / 'ament_index' / 'resource_index' / 'packages').mkdir(parents=True)
    (tmp_path / 'share' / 'ament_index' / 'resource_index' / 'packages' / 'szn_fake_pkg'
     ).write_text('')
    lib = tmp_path / 'lib' / 'szn_fake_pkg'
    (lib / 'tools').mkdir(parents=True)
    scripts = {'echo_args': '#!/bin/sh\nprintf "%s\\n" "$@"\n',
               'fails': '#!/bin/sh\nexit 3\n',
               'tools/nested': '#!/bin/sh\necho nested\n'}
    for name, text in scripts.items():
        (lib / name).write_text(text)
        (lib / name).chmod(0o755)
    (lib / 'data.yaml').write_text('not: executable\n')
    return dict(os.environ, AMENT_PREFIX_PATH=f'{tmp_path}:{os.environ["AMENT_PREFIX_PATH"]}')


def _szn(*args: str, env: dict | None = None) -> subprocess.CompletedProcess:
    return subprocess.run(['szn', 'run', *args], capture_output=True, text=True, env=env,
                          timeout=60)


def test_lists_executables_only(fake_prefix) -> None:
    proc = _szn('szn_fake_pkg', env=fake_prefix)
    assert proc.returncode == 0
    assert proc.stdout.splitlines() == ['szn_fake_pkg echo_args', 'szn_fake_pkg fails',
                                        'szn_fake_pkg nested']


def test_ros_args_pass_through_unchanged(fake_prefix) -> None:
    args = ['--ros-args', '-p', 'x:=1', '-r', '__node:=n', '--', 'a b', '--help']
    proc = _szn('szn_fake_pkg', 'echo_args', *args, env=fake_prefix)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.split('\n')[:-1] == args


def test_exit_code_is_the_executables(fake_prefix) -> None:
    assert _szn('szn_fake_pkg', 'fails', env=fake_prefix).returncode == 3
    assert _szn('--prefix', 'env SZN_X=1', 'szn_fake_pkg', 'nested',
                env=fake_prefix).stdout == 'nested\n'


def test_unknown_executable_lists_the_available_ones(fake_prefix) -> None:
    proc = _szn('szn_fake_pkg', 'data.yaml', env=fake_prefix)
    assert proc.returncode == 1 and 'Traceback' not in proc.stderr
    assert "no executable 'data.yaml'" in proc.stderr and 'szn_fake_pkg echo_args' in proc.stderr


def test_unknown_package_is_a_clear_error() -> None:
    proc = _szn('szn_no_such_package', 'x')
    assert proc.returncode == 1 and 'Traceback' not in proc.stderr
    assert "package 'szn_no_such_package' not found in the ament index" in proc.stderr


def test_runs_an_installed_executable() -> None:
    # szn_cli's own console script is installed in lib/szn_cli/, as `ros2 run` expects.
    assert 'szn_cli szn' in _szn('szn_cli').stdout
    proc = _szn('szn_cli', 'szn', 'run', '--help')
    assert proc.returncode == 0 and '--prefix' in proc.stdout

#!/usr/bin/env python3
"""Bootstrap the SZN-MPC workspace: .venv, pinned dependencies, ROS wheel repair, colcon build.

Run through `make setup`. Idempotent: each stage records a stamp of its inputs and is
skipped when they have not changed, so a second run does nothing.

  1. check the interpreter (Python 3.11) and the build tools (C/C++ compiler, cmake, make);
  2. create .venv and install requirements.txt with constraints.txt (pip's download
     cache, ~/.cache/pip, makes re-runs and CI fast);
  3. repair the ROS wheels' CMake exports (tools/repair_ros_wheels.py);
  4. `colcon build` the workspace into install/ (with colcon.meta's per-package options).

`--lock` instead regenerates constraints.txt from requirements.txt in a scratch venv.
"""
import sys

REQUIRED = (3, 11)
if sys.version_info[:2] != REQUIRED:  # keep this check runnable by any Python 3
    sys.stderr.write(
        'error: Python %d.%d is required (the ROS 2 Jazzy and torch wheels are cp311 builds), '
        'but %s is Python %d.%d.\n       Install Python 3.11 and run `make setup '
        'PYTHON=/path/to/python3.11`.\n' % (REQUIRED + (sys.executable,) + sys.version_info[:2]))
    sys.exit(2)

import argparse  # noqa: E402
import hashlib  # noqa: E402
import re  # noqa: E402
import shutil  # noqa: E402
import subprocess  # noqa: E402
import tempfile  # noqa: E402
from pathlib import Path  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
VENV = ROOT / '.venv'
VENV_PY = VENV / 'bin' / 'python'
REQUIREMENTS = ROOT / 'requirements.txt'
CONSTRAINTS = ROOT / 'constraints.txt'
PIP_STAMP = VENV / '.szn-requirements.sha256'
BUILD_STAMP = ROOT / 'install' / '.szn-build.sha256'
MIN_CMAKE = (3, 16)
SKIP_DIRS = {'__pycache__', '.pytest_cache', 'build', 'install', 'log'}


class SetupError(RuntimeError):
    """A failure with a message that tells the user what to do."""


def say(msg: str) -> None:
    print(f'[setup] {msg}', flush=True)


def run(cmd: list, what: str, retry_hint: str, **kwargs) -> None:
    """Run a command; on failure raise SetupError naming the step and how to retry."""
    say(f'{what}: {" ".join(map(str, cmd))}' if len(cmd) < 12 else what)
    result = subprocess.run(cmd, **kwargs)
    if result.returncode != 0:
        raise SetupError(f'{what} failed (exit {result.returncode}). {retry_hint}')


def check_tools(which=shutil.which) -> None:
    """Fail early, with the package to install, if a build tool is missing."""
    missing = [tool for tool in ('cc', 'c++', 'cmake', 'make') if which(tool) is None]
    if missing:
        raise SetupError(
            f'missing build tools: {", ".join(missing)}. szn_msgs is a C/C++ interface '
            f'package: install a compiler, cmake >= 3.16 and make (Debian/Ubuntu: '
            f'`apt-get install build-essential cmake`) and re-run `make setup`.')
    out = subprocess.run(['cmake', '--version'], capture_output=True, text=True).stdout
    match = re.search(r'(\d+)\.(\d+)', out)
    if not match or tuple(map(int, match.groups())) < MIN_CMAKE:
        raise SetupError(f'cmake >= 3.16 is required, found: {out.strip()[:40]!r}')


def digest(paths, extra: str = '') -> str:
    """SHA-256 over the contents and relative names of files (folders walked, sorted)."""
    h = hashlib.sha256(extra.encode())
    for top in paths:
        top = Path(top)
        files = [top] if top.is_file() else sorted(
            p for p in top.rglob('*') if p.is_file() and not SKIP_DIRS & set(p.parts))
        for f in files:
            h.update(str(f.relative_to(top.parent)).encode())
            h.update(f.read_bytes())
    return h.hexdigest()


def stamp_matches(stamp: Path, value: str) -> bool:
    return stamp.is_file() and stamp.read_text().strip() == value


def ensure_venv() -> None:
    """Create .venv with this interpreter; recreate it if it was made by another Python."""
    if VENV_PY.exists():
        probe = subprocess.run([str(VENV_PY), '-c', 'import sys; print(sys.version_info[:2])'],
                               capture_output=True, text=True)
        if probe.returncode == 0 and probe.stdout.strip() == str(REQUIRED):
            return
        say(f'{VENV} is broken or not Python 3.11: recreating it')
        shutil.rmtree(VENV)
    run([sys.executable, '-m', 'venv', str(VENV)], 'create .venv',
        'Is the venv module installed (Debian: `apt-get install python3.11-venv`)?')


def mark_venv_prefix() -> None:
    """Make .venv a well-formed prefix for colcon (idempotent).

    colcon must not crawl the ROS packages inside the venv as workspace packages
    (COLCON_IGNORE), and it warns about any AMENT_PREFIX_PATH entry without a
    local_setup script; the venv's environment itself comes from env.sh.
    """
    (VENV / 'COLCON_IGNORE').touch()
    for shell in ('sh', 'bash'):
        script = VENV / f'local_setup.{shell}'
        if not script.exists():
            script.write_text('# The ament prefix of the ROS 2 wheels in this venv. '
                              'Its environment is set by the workspace\'s env.sh.\n')


def ensure_requirements() -> None:
    """pip install the pinned set unless the same set is already installed."""
    want = digest([REQUIREMENTS, CONSTRAINTS], extra=sys.version)
    if stamp_matches(PIP_STAMP, want):
        say('dependencies up to date')
        return
    run([str(VENV_PY), '-m', 'pip', 'install', '--require-virtualenv',
         '--disable-pip-version-check', '-r', str(REQUIREMENTS), '-c', str(CONSTRAINTS)],
        'install pinned dependencies (requirements.txt, constraints.txt)',
        'If a download failed, check access to PyPI and re-run `make setup`: finished '
        'downloads stay in pip\'s cache (~/.cache/pip) and are not fetched again.')
    PIP_STAMP.write_text(want + '\n')


def repair_wheels() -> None:
    """Rewrite the wheel builder's include paths in the ROS CMake exports (idempotent)."""
    run([str(VENV_PY), str(ROOT / 'tools' / 'repair_ros_wheels.py'), '--prefix', str(VENV)],
        'repair ROS wheel CMake exports', 'See the error above.')


def workspace_sources() -> list:
    return sorted(p.parent for p in ROOT.glob('*/package.xml')) + [ROOT / 'colcon.meta']


def colcon_build() -> None:
    """colcon build into install/ unless no package source changed since the last build."""
    want = digest(workspace_sources())
    if stamp_matches(BUILD_STAMP, want) and (ROOT / 'install' / 'local_setup.bash').exists():
        say('workspace build up to date')
        return
    run(['bash', '-c', 'source env.sh && colcon build --event-handlers console_stderr+'],
        'colcon build', 'Fix the build error above and re-run `make setup`.', cwd=ROOT)
    BUILD_STAMP.write_text(want + '\n')


def lock() -> None:
    """Resolve requirements.txt in a scratch venv and write the full set to constraints.txt."""
    with tempfile.TemporaryDirectory() as tmp:
        py = Path(tmp) / 'bin' / 'python'
        run([sys.executable, '-m', 'venv', tmp], 'create scratch venv', '')
        run([str(py), '-m', 'pip', 'install', '-q', '-r', str(REQUIREMENTS)],
            'resolve requirements.txt', 'Check access to PyPI and retry `make lock`.')
        frozen = subprocess.run([str(py), '-m', 'pip', 'freeze', '--all'], capture_output=True,
                                text=True, check=True).stdout
    lines = [ln for ln in frozen.splitlines() if ln and not ln.startswith('pip==')]
    CONSTRAINTS.write_text('# Full resolved dependency set of requirements.txt '
                           '(generated by `make lock`; do not edit).\n' + '\n'.join(lines) + '\n')
    say(f'wrote {CONSTRAINTS} ({len(lines)} packages)')


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--lock', action='store_true', help='regenerate constraints.txt')
    parser.add_argument('--no-build', action='store_true', help='stop before colcon build')
    args = parser.parse_args()
    try:
        if args.lock:
            lock()
            return 0
        check_tools()
        ensure_venv()
        mark_venv_prefix()
        ensure_requirements()
        repair_wheels()
        if not args.no_build:
            colcon_build()
    except SetupError as exc:
        print(f'[setup] error: {exc}', file=sys.stderr)
        return 1
    say('done: `source env.sh` to use the workspace, `szn doctor` to check it')
    return 0


if __name__ == '__main__':
    sys.exit(main())

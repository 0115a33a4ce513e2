"""Style: the package passes ament_flake8 (the ROS 2 Python lint, 99-column lines).

The lint runs in a fresh interpreter: flake8 forks a pool of workers, and a pytest
process in which earlier tests started DDS, MuJoCo or numba threads cannot fork safely
(the workers segfaulted and the pool re-spawned them without end)."""
import subprocess
import sys

LINT = ('from ament_flake8.main import main_with_errors\n'
        'rc, errors = main_with_errors(argv=[])\n'
        "print(len(errors), 'flake8 errors'); print('\\n'.join(errors))\n"
        'raise SystemExit(rc)\n')


def test_flake8() -> None:
    p = subprocess.run([sys.executable, '-c', LINT], capture_output=True, text=True,
                       timeout=600)
    assert p.returncode == 0, p.stdout[-5000:] + p.stderr[-2000:]

"""Style: workspace scripts and tests outside ament_python packages pass ament_flake8.

flake8 runs in a fresh interpreter: its multiprocessing workers are forked, and forks of
this pytest process (rclpy, DDS threads and their objects loaded by earlier tests)
segfaulted while collecting garbage and hung the pool."""
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_flake8() -> None:
    paths = [str(ROOT / d) for d in ('tools', 'test', 'szn_msgs/test')]
    code = ('import sys; from ament_flake8.main import main_with_errors; '
            'rc, errors = main_with_errors(argv=sys.argv[1:]); '
            'print("\\n".join(errors)); sys.exit(rc)')
    proc = subprocess.run([sys.executable, '-c', code, *paths], capture_output=True,
                          text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout[-5000:] + proc.stderr[-3000:]

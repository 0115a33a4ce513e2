"""Style: workspace scripts and tests outside ament_python packages pass ament_flake8."""
from pathlib import Path

from ament_flake8.main import main_with_errors

ROOT = Path(__file__).resolve().parents[1]


def test_flake8() -> None:
    paths = [str(ROOT / d) for d in ('tools', 'test', 'szn_msgs/test')]
    rc, errors = main_with_errors(argv=paths)
    assert rc == 0, f'{len(errors)} flake8 errors:\n' + '\n'.join(errors)

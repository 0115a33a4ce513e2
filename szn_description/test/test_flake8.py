"""Style: the package passes ament_flake8 (the ROS 2 Python lint, 99-column lines)."""
from ament_flake8.main import main_with_errors


def test_flake8() -> None:
    rc, errors = main_with_errors(argv=[])
    assert rc == 0, f'{len(errors)} flake8 errors:\n' + '\n'.join(errors)

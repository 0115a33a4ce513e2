"""`szn run` finds the workspace's installed nodes, as `ros2 run` would."""
import subprocess


def test_szn_run_lists_and_finds_the_prediction_node() -> None:
    listed = subprocess.run(['szn', 'run', 'szn_planner'], capture_output=True, text=True,
                            check=True).stdout
    assert 'szn_planner szn_prediction' in listed.splitlines()
    missing = subprocess.run(['szn', 'run', 'szn_planner', 'szn_no_such_node'],
                             capture_output=True, text=True)
    assert missing.returncode == 1 and 'szn_planner szn_prediction' in missing.stderr

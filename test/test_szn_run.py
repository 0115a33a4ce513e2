"""`szn run` finds the workspace's installed nodes, as `ros2 run` would."""
import os
import signal
import subprocess
import threading
from domains import domain


def test_szn_run_lists_and_finds_the_prediction_node() -> None:
    listed = subprocess.run(['szn', 'run', 'szn_planner'], capture_output=True, text=True,
                            check=True).stdout
    assert 'szn_planner szn_prediction' in listed.splitlines()
    missing = subprocess.run(['szn', 'run', 'szn_planner', 'szn_no_such_node'],
                             capture_output=True, text=True)
    assert missing.returncode == 1 and 'szn_planner szn_prediction' in missing.stderr


def test_a_node_given_a_wrong_parameter_type_says_so_in_one_line() -> None:
    proc = subprocess.run(['szn', 'run', 'szn_planner', 'szn_mpc', '--ros-args', '-p',
                           'horizon:=abc'], capture_output=True, text=True, timeout=120,
                          env={**os.environ, 'ROS_DOMAIN_ID': str(domain())})
    out = (proc.stdout + proc.stderr).strip().splitlines()
    assert proc.returncode == 2 and len(out) == 1, out
    assert '[FATAL]' in out[0] and "'horizon'" in out[0] and 'INTEGER' in out[0]


def test_a_misspelled_parameter_is_warned_about_with_the_closest_name() -> None:
    proc = subprocess.Popen(['szn', 'run', 'szn_planner', 'szn_mpc', '--ros-args', '-p',
                             'horizn:=2'], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, env={**os.environ, 'ROS_DOMAIN_ID': str(domain())})
    seen = []
    guard = threading.Timer(90.0, proc.kill)     # no warning ever: fail, do not hang
    guard.start()
    try:
        for line in proc.stdout:          # the warning comes once the node is built
            seen.append(line)
            if 'is not a parameter' in line:
                break
    finally:
        proc.send_signal(signal.SIGINT)
        rest, _ = proc.communicate(timeout=30)
        guard.cancel()
    text = ''.join(seen) + rest
    assert "parameter 'horizn' is not a parameter of this node (did you mean 'horizon'?)" \
        in text, text
    assert proc.returncode == 0 and 'Traceback' not in text

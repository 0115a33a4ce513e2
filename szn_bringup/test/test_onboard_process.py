"""The onboard one-process runner: the three onboard nodes come up in one process under
their own names, as `ros2 node list` shows them, and stop on SIGINT."""
import os
import signal
import subprocess
import sys
import time

import rclpy

NODES = {'pedestrian_tracker', 'szn_prediction', 'szn_mpc'}


def test_one_process_serves_the_three_onboard_nodes_and_stops_on_sigint() -> None:
    env = {**os.environ, 'OMP_NUM_THREADS': '1'}
    proc = subprocess.Popen(
        [sys.executable, '-c', 'from szn_bringup.onboard_process import main; main()',
         '--ros-args', '-r', '__ns:=/bringup_test'],
        env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    context = rclpy.Context()
    rclpy.init(context=context)
    try:
        probe = rclpy.create_node('bringup_probe', context=context)
        seen: set[str] = set()
        deadline = time.monotonic() + 90
        while not NODES <= seen and time.monotonic() < deadline and proc.poll() is None:
            seen = {name for name, ns in probe.get_node_names_and_namespaces()
                    if ns == '/bringup_test'}
            time.sleep(0.5)
        assert NODES <= seen, (seen, proc.poll())
        probe.destroy_node()
    finally:
        rclpy.try_shutdown(context=context)
        proc.send_signal(signal.SIGINT)
        try:
            out, _ = proc.communicate(timeout=20)
        except subprocess.TimeoutExpired:
            proc.kill()
            out, _ = proc.communicate()
            raise AssertionError('onboard_process still running 20 s after SIGINT:\n'
                                 + out[-2000:])
    assert proc.returncode == 0, out[-2000:]

"""The hard exit ends a process that holds the interpreter lock, and only when armed; the
stop watchdog's cuts are told apart (rclpy's DDS teardown or elsewhere)."""
from __future__ import annotations

import subprocess
import sys
import time

import pytest
from szn_util.hard_exit import HardExit
from szn_util.stop import stop_cut

ARMED = r'''
import re, sys, time
from szn_util.hard_exit import HardExit
exit_ = HardExit()
code = int(sys.argv[2]) if len(sys.argv) > 2 else 0
print('armed', exit_.arm(0.4, '[WARN] [demo]: cut at the deadline', code), flush=True)
if sys.argv[1] == 'cancel':
    exit_.cancel()
    time.sleep(0.8)
    print('still running', flush=True)
    sys.exit(3)
re.match(r'(x+x+)+y', 'x' * 60)     # backtracks for ever, holding the interpreter lock
'''

pytestmark = pytest.mark.skipif(not HardExit().available, reason='Linux with glibc only')


def run(mode: str, *args: str) -> tuple[int, float, str]:
    start = time.monotonic()
    p = subprocess.run([sys.executable, '-c', ARMED, mode, *args], capture_output=True,
                       text=True, timeout=20)
    return p.returncode, time.monotonic() - start, p.stdout + p.stderr


def test_an_armed_hard_exit_ends_a_process_that_holds_the_interpreter_lock() -> None:
    code, took, out = run('hang')
    assert code == 0 and took < 5.0, (code, took, out)
    assert 'armed True' in out and '[WARN] [demo]: cut at the deadline' in out, out


def test_a_hard_exit_ends_with_the_code_it_was_armed_with() -> None:
    # a launcher whose ROS teardown hangs exits with its run's code (3: the robot fell)
    code, took, out = run('hang', '3')
    assert code == 3 and took < 5.0, (code, took, out)
    with pytest.raises(ValueError, match='0-255'):
        HardExit().arm(1.0, 'never', 256)


def test_a_cancelled_hard_exit_does_nothing() -> None:
    code, _, out = run('cancel')
    assert code == 3 and 'still running' in out and 'cut at the deadline' not in out, out


MAIN_IN_RCLPY = '''Thread 0x00007f1 (most recent call first):
  File "/usr/lib/python3.11/threading.py", line 331 in wait
  File "/x/szn_util/stop.py", line 157 in _watch

Thread 0x00007f2 (most recent call first):
  File "/venv/site-packages/rclpy/publisher.py", line 105 in destroy
  File "/venv/site-packages/rclpy/node.py", line 1833 in destroy_publisher
  File "/x/szn_util/node_main.py", line 139 in _spin
  File "/x/bin/digit_bridge", line 33 in <module>
[WARN] [1.0] [digit_bridge]: still stopping 1.8 s after the signal inside a C call that \
holds the interpreter lock (rclpy's teardown of DDS entities, context or logging, or a \
hang): exiting
'''


@pytest.mark.parametrize('output, cut', [
    ('[INFO] [1.0] [a]: ready\n', None),
    ('[ERROR] [1.0] [a]: still stopping 1.5 s after the signal: exiting without finishing '
     'the cleanup (at demo.py:3 hang < node_main.py:124 _spin)\n', 'elsewhere'),
    ("[WARN] [1.0] [a]: rclpy's teardown was still running 1.5 s after the signal: "
     "exiting without it (at service.py:123 destroy < node.py:1883 destroy_service)\n",
     'rclpy_teardown'),
    (MAIN_IN_RCLPY, 'rclpy_teardown'),
    # CI: 1.8 s in the context's logging finalisation (rcl_logging_fini)
    (MAIN_IN_RCLPY.replace('rclpy/publisher.py", line 105 in destroy',
                           'rclpy/context.py", line 176 in _logging_fini'), 'rclpy_teardown'),
    (MAIN_IN_RCLPY.replace('/venv/site-packages/rclpy/publisher.py", line 105 in destroy',
                           '/x/my_node.py", line 12 in solve'), 'elsewhere'),
])
def test_the_cuts_of_a_stop_are_told_apart(output: str, cut: str | None) -> None:
    assert stop_cut(output) == cut

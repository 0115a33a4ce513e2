"""`spin_node`, the entry point of every node, on a small node run as a process: a wrong
parameter type is one FATAL line and exit code 2, a misspelled override is warned about
with the closest declared name, and a stop that hangs in a callback is cut short by the
watchdog (exit 0, one line) instead of waiting for SIGKILL. `spin_nodes` (several nodes,
one process, one executor): each node keeps its name and parameters, a -p value reaches
the node that declares it and is unknown only when none does, the nodes talk, and SIGINT
stops them all with exit 0."""
from __future__ import annotations

import os
import queue
import re
import signal
import subprocess
import sys
import threading
import time

import pytest

NODE = r'''
import sys, time
from rclpy.node import Node
from szn_util.node_main import spin_node

class Demo(Node):
    def __init__(self):
        super().__init__('demo')
        self.horizon = self.declare_parameter('horizon', 8).value
        self.declare_parameter('rate', 20.0)
        print('horizon', self.horizon, flush=True)
        if sys.argv[1] == 'hang':
            self.create_timer(0.05, self.hang)
        if sys.argv[1] == 'slow_start':       # a numba compile, say: seconds of Python
            print('building', flush=True)
            end = time.monotonic() + 30.0
            while time.monotonic() < end:
                sum(range(1000))

    def destroy_node(self):
        if sys.argv[1] == 'hang_in_destroy':    # a C call that holds the interpreter lock
            import re
            print('destroying', flush=True)
            re.match(r'(x+x+)+y', 'x' * 60)
        super().destroy_node()

    def hang(self):
        print('hanging', flush=True)
        while True:          # a callback that never returns (and swallows interrupts)
            try:
                time.sleep(100)
            except BaseException:
                pass

spin_node(Demo, 'demo', sys.argv)
'''


NODES = r'''
import sys
from rclpy.node import Node
from std_msgs.msg import String
from szn_util.node_main import spin_nodes

class Talker(Node):
    def __init__(self):
        super().__init__('talker')
        self.alpha = self.declare_parameter('alpha', 1).value
        self.pub = self.create_publisher(String, 'chatter', 10)
        self.create_timer(0.05, lambda: self.pub.publish(String(data=f'alpha {self.alpha}')))

class Listener(Node):
    def __init__(self):
        super().__init__('listener')
        beta = self.declare_parameter('beta', 2).value
        self.heard = 0
        def on(msg):
            self.heard += 1
            if self.heard == 3:
                print(self.get_fully_qualified_name(), msg.data, 'beta', beta, flush=True)
        self.create_subscription(String, 'chatter', on, 10)

spin_nodes([Talker, Listener], 'pair', sys.argv)
'''


def demo(mode: str, *ros_args: str, code: str = NODE) -> subprocess.Popen:
    env = {**os.environ, 'ROS_DOMAIN_ID': str(215 + (os.getpid() + 71) % 15),
           'PYTHONUNBUFFERED': '1'}
    argv = [sys.executable, '-c', code, mode]
    if ros_args:
        argv += ['--ros-args', *ros_args]
    return subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, env=env)


class Lines:
    """A process's output lines, read on a thread (a process that stays silent fails the
    test at the timeout instead of blocking it)."""

    def __init__(self, proc: subprocess.Popen) -> None:
        self.proc, self.seen, self._queue = proc, [], queue.Queue()
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self) -> None:
        for line in iter(self.proc.stdout.readline, ''):
            self._queue.put(line)
        self._queue.put(None)

    def wait_for(self, pattern: str, timeout: float = 60.0) -> None:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            try:
                line = self._queue.get(timeout=0.2)
            except queue.Empty:
                continue
            if line is None:
                break
            self.seen.append(line)
            if re.search(pattern, line):
                return
        raise AssertionError(f'no {pattern!r} in {self.seen}')

    def rest(self, timeout: float = 30.0) -> str:
        """Everything, once the process has exited."""
        self.proc.wait(timeout=timeout)
        while (line := self._queue.get(timeout=timeout)) is not None:
            self.seen.append(line)
        return ''.join(self.seen)


def test_a_wrong_parameter_type_is_one_fatal_line_and_exit_2() -> None:
    proc = demo('run', '-p', 'horizon:=abc')
    out, _ = proc.communicate(timeout=60)
    assert proc.returncode == 2, out
    assert 'Traceback' not in out
    lines = out.strip().splitlines()
    assert len(lines) == 1 and '[FATAL]' in lines[0] and 'horizon' in lines[0], out


def test_a_malformed_override_is_one_fatal_line_and_exit_2() -> None:
    # rcl cannot parse it: rclpy.init raised a 17-line RCLError traceback
    proc = demo('run', '-p', 'horizon:=[1,')
    out, _ = proc.communicate(timeout=60)
    assert proc.returncode == 2, out
    assert 'Traceback' not in out
    fatal = [line for line in out.strip().splitlines() if '[FATAL]' in line]
    assert len(fatal) == 1 and 'bad command-line arguments' in fatal[0], out
    assert "'-p horizon:=[1,'" in fatal[0], out


@pytest.mark.parametrize('override, hint', [
    ('horizn:=2', "parameter 'horizn' is not a parameter of this node (did you mean "
                  "'horizon'?): ignored"),
    ('colour:=1', "parameter 'colour' is not a parameter of this node: ignored"),
])
def test_an_unknown_override_is_warned_about(override: str, hint: str) -> None:
    proc = demo('run', '-p', override, '-p', 'rate:=5.0')
    lines = Lines(proc)
    try:
        lines.wait_for('horizon 8')
        lines.wait_for('is not a parameter', timeout=10)
    finally:
        proc.send_signal(signal.SIGINT)
        text = lines.rest()
    assert hint in text and "'rate' is not a parameter" not in text   # declared: fine
    assert proc.returncode == 0 and 'Traceback' not in text


def test_a_stop_that_hangs_is_cut_short_by_the_watchdog() -> None:
    proc = demo('hang')
    lines = Lines(proc)
    try:
        lines.wait_for('hanging')
        sent = time.monotonic()
        proc.send_signal(signal.SIGINT)
        proc.wait(timeout=30)
        took = time.monotonic() - sent
        out = lines.rest()
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 0 and took < 2.5, (took, out)
    assert 'still stopping 1.5 s after the signal' in out and 'Traceback' not in out


def _stop_took(proc: subprocess.Popen, ready: str) -> tuple[int, float, str]:
    """SIGINT once ``ready`` is printed: (exit code, seconds to the exit, the output)."""
    lines = Lines(proc)
    try:
        lines.wait_for(ready)
        time.sleep(0.3)
        sent = time.monotonic()
        proc.send_signal(signal.SIGINT)
        proc.wait(timeout=30)
        took = time.monotonic() - sent
        return proc.returncode, took, lines.rest()
    finally:
        if proc.poll() is None:
            proc.kill()


def test_a_stop_while_the_node_is_built_ends_it_at_once() -> None:
    # issue 24 item 6: a Ctrl-C during crowd_sim's numba compile waited for the
    # construction and was cut short by the watchdog ('still stopping 1.5 s after the
    # signal', 3 of 3)
    code, took, out = _stop_took(demo('slow_start'), 'building')
    assert code == 0 and took < 1.0, (code, took, out)
    assert 'stopped while starting' in out and 'still stopping' not in out, out
    assert 'Traceback' not in out


SLOW_IMPORT = r'''
import sys
sys.path.insert(0, sys.argv[1])
from szn_util.stop import node_entry
node_entry('slow_node_module', 'slow_node')()
'''


SLOW_MODULES = {
    'plain': "import time\nprint('importing', flush=True)\ntime.sleep(30)\n",
    # where Python turns the stop's exception into another one (as a pybind11 module's
    # init turns it into 'ImportError: initialization failed'): lowlevel_controller
    # stopped 0.3-0.7 s after its start printed that traceback, 2 of 10
    'wrapped': "import time\nclass Slow:\n    def __set_name__(self, owner, name):\n"
               "        print('importing', flush=True)\n        time.sleep(30)\n"
               "class Settings:\n    rate = Slow()\n",
}


@pytest.mark.parametrize('kind', sorted(SLOW_MODULES))
def test_a_stop_while_the_node_module_imports_ends_it_at_once(tmp_path, kind: str) -> None:
    # a console script's imports (numpy, rclpy, torch) take seconds under load; a signal
    # then was a KeyboardInterrupt traceback (SIGINT) or a kill (SIGTERM)
    (tmp_path / 'slow_node_module.py').write_text(
        SLOW_MODULES[kind] + "def main():\n    print('never', flush=True)\n")
    for sig in (signal.SIGINT, signal.SIGTERM):
        proc = subprocess.Popen([sys.executable, '-c', SLOW_IMPORT, str(tmp_path)],
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                env={**os.environ, 'PYTHONUNBUFFERED': '1'})
        lines = Lines(proc)
        try:
            lines.wait_for('importing')
            sent = time.monotonic()
            proc.send_signal(sig)
            proc.wait(timeout=30)
            took, out = time.monotonic() - sent, lines.rest()
        finally:
            if proc.poll() is None:
                proc.kill()
        assert proc.returncode == 0 and took < 1.0, (sig, took, out)
        assert 'stopped while starting' in out and 'Traceback' not in out, out
        assert 'never' not in out


def test_a_stop_that_hangs_holding_the_interpreter_lock_is_ended_too() -> None:
    # issue 23 item 10: szn_mpc needed SIGKILL at a stop. The watchdog is Python and
    # needs the interpreter lock; a main thread that blocks in a C call holding it after
    # the signal (here a regular expression that backtracks for ever; in a graph, rclpy
    # destroying DDS entities) kept it from running, and the SIGTERM that followed only
    # set the flag again
    proc = demo('hang_in_destroy')
    lines = Lines(proc)
    try:
        lines.wait_for('horizon 8')
        time.sleep(0.3)
        sent = time.monotonic()
        proc.send_signal(signal.SIGINT)
        proc.wait(timeout=15)
        took, out = time.monotonic() - sent, lines.rest()
    finally:
        if proc.poll() is None:
            proc.kill()
    # the hard exit from a C library thread: every thread's stack (faulthandler), one
    # line, exit code 0, grace + 0.3 s after the signal (a launcher must not see a crash)
    assert 'destroying' in out and took < 2.5, (took, out)
    assert proc.returncode == 0 and 'destroy_node' in out, (proc.returncode, out)
    assert 'still stopping 1.8 s after the signal inside a C call' in out, out


def test_spin_nodes_runs_several_nodes_in_one_process() -> None:
    proc = demo('run', '-p', 'alpha:=5', '-p', 'beta:=7', '-p', 'gamma:=1', '-r',
                '__ns:=/robot1', code=NODES)
    lines = Lines(proc)
    try:
        lines.wait_for(r'/robot1/listener alpha 5 beta 7')
    finally:
        proc.send_signal(signal.SIGINT)
        text = lines.rest()
    assert proc.returncode == 0 and 'Traceback' not in text, text
    # alpha and beta are each declared by one node of the process: no warning for them
    assert "'alpha' is not" not in text and "'beta' is not" not in text, text
    assert text.count("parameter 'gamma' is not a parameter of this node") == 2, text

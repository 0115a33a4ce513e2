"""Process supervision for `szn launch` (ROS-free): start each node as its own process,
prefix its output lines with a colored name, restart a crashed node when asked, and stop
everything cleanly (SIGINT, then SIGTERM, then SIGKILL).

A respawned node that keeps failing soon after its start (a bad weight file, a wrong
parameter) is restarted with a doubling delay and given up after ``respawn_limit``
failures in a row; a run of ``stable_after`` seconds counts as a good start again.

Every child runs in its own session, so a Ctrl-C in the terminal reaches only the
launcher, which then stops the children in order and waits for them (a node's clean
shutdown may take a moment: rclpy destroys its node, the recorder closes its bag).
Because of those sessions a launcher that dies without stopping them (``kill -9``, a
crash) would leave the graph running; on Linux each child therefore asks the kernel for
SIGTERM when the launcher dies (``PR_SET_PDEATHSIG``), which every node and the recorder
handle as a clean stop.
"""
from __future__ import annotations

import ctypes
import ctypes.util
import os
import signal
import sys
import subprocess
import threading
import time
from dataclasses import dataclass, field
from typing import Callable, TextIO

COLORS = (36, 33, 32, 35, 34, 91, 92, 93, 94, 95, 96)   # ANSI foreground codes
MAX_RESPAWN_DELAY = 30.0       # the back-off stops doubling here [s]
RESET = '\033[0m'


@dataclass
class Child:
    """One supervised process and its history."""

    name: str
    argv: list[str]
    respawn: bool = False
    respawn_delay: float = 1.0     # wall time between an exit and the restart [s]
    required: bool = True          # an exit without respawn ends the launch
    respawn_limit: int = 3         # failures in a row (each within stable_after) respawned
    stable_after: float = 10.0     # a run this long resets the failure count [s]
    wait_for: list[str] = field(default_factory=list)   # started by the caller when ready
    popen: subprocess.Popen | None = None
    restart_at: float | None = None    # time.monotonic() of a scheduled restart
    starts: int = 0
    exits: list[int] = field(default_factory=list)
    reader: threading.Thread | None = None
    started_at: float | None = None    # clock() of the latest start
    failures: int = 0                  # exits in a row soon after the start

    @property
    def pid(self) -> int | None:
        """The live process id, or None."""
        return self.popen.pid if self.popen is not None and self.popen.poll() is None \
            else None


PR_SET_PDEATHSIG = 1     # linux/prctl.h


def _libc_prctl() -> Callable[..., int] | None:
    """libc's prctl, looked up here and not in the forked child (no dlopen after fork)."""
    if not sys.platform.startswith('linux'):
        return None
    try:
        return ctypes.CDLL(ctypes.util.find_library('c') or None, use_errno=True).prctl
    except (OSError, AttributeError):
        return None


_PRCTL = _libc_prctl()


def _child_setup(parent: int) -> Callable[[], None]:
    """What a child runs after fork, before exec (``parent``: the launcher's pid).

    SIGINT back to its default: a launcher started in the background by a
    non-interactive shell (``szn launch ... &``, CI scripts) inherits SIGINT ignored,
    and so would every node, so the Ctrl-C stop would always wait for the SIGTERM
    escalation. SIGTERM to the child when the launcher's thread that forked it ends
    (the launcher starts children from its main thread, so: when the launcher dies);
    if the launcher is already gone, the child ends before it execs.
    """
    def setup() -> None:
        signal.signal(signal.SIGINT, signal.SIG_DFL)
        if _PRCTL is not None:
            _PRCTL(PR_SET_PDEATHSIG, int(signal.SIGTERM), 0, 0, 0)
            if os.getppid() != parent:      # it died between the fork and the prctl
                os._exit(1)
    return setup


class Supervisor:
    """Starts, watches, restarts and stops a set of child processes."""

    def __init__(self, out: TextIO, color: bool = False, env: dict[str, str] | None = None,
                 clock: Callable[[], float] = time.monotonic) -> None:
        self.out = out
        self.color = color
        self.env = env
        self.clock = clock
        self.children: list[Child] = []
        self.failed: str | None = None     # name of a required child that died
        self.failure = ''                  # what happened to it, one line
        self.stopping = False
        self._lock = threading.Lock()
        self._width = 6

    # -- output --------------------------------------------------------------------------
    def _prefix(self, name: str) -> str:
        label = f'[{name}]'.ljust(self._width + 2)
        if not self.color:
            return label + ' '
        names = [c.name for c in self.children]
        code = COLORS[names.index(name) % len(COLORS)] if name in names else 1
        return f'\033[{code}m{label}{RESET} '

    def log(self, name: str, line: str) -> None:
        """Write one prefixed line (thread-safe)."""
        with self._lock:
            self.out.write(self._prefix(name) + line.rstrip('\n') + '\n')
            self.out.flush()

    def say(self, line: str) -> None:
        """A line of the launcher itself."""
        self.log('launch', line)

    def _pump(self, child: Child, stream) -> None:
        for line in iter(stream.readline, ''):
            self.log(child.name, line)
        stream.close()

    # -- processes ------------------------------------------------------------------------
    def add(self, child: Child) -> Child:
        """Register a child (started by :meth:`start_all` or :meth:`start`)."""
        self.children.append(child)
        self._width = max(self._width, len(child.name))
        return child

    def start(self, child: Child) -> None:
        """Start (or restart) one child; a failure to exec counts as an exit."""
        env = dict(self.env if self.env is not None else os.environ)
        env.setdefault('PYTHONUNBUFFERED', '1')     # lines as they come, not per 8 kB
        try:
            child.popen = subprocess.Popen(
                child.argv, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                stderr=subprocess.STDOUT, env=env, text=True, errors='replace', bufsize=1,
                start_new_session=True, preexec_fn=_child_setup(os.getpid()))
        except OSError as exc:
            self.say(f'cannot start {child.name}: {exc}')
            child.popen = None
            child.exits.append(-1)
            self._after_exit(child)
            return
        child.starts += 1
        child.restart_at = None
        child.started_at = self.clock()
        self.say(f'started {child.name} (pid {child.popen.pid})')
        child.reader = threading.Thread(target=self._pump, args=(child, child.popen.stdout),
                                        daemon=True)
        child.reader.start()

    def start_all(self) -> None:
        """Start every registered child in order, except those that wait for something."""
        for child in self.children:
            if not child.wait_for:
                self.start(child)
            else:
                self.say(f'{child.name} waits for a publisher on ' + ', '.join(child.wait_for))

    def waiting(self) -> list[Child]:
        """Children never started because they wait for something."""
        return [c for c in self.children if c.wait_for and c.starts == 0 and not c.exits]

    def _after_exit(self, child: Child) -> None:
        if self.stopping:
            return
        code = child.exits[-1]
        ran = None if child.started_at is None else self.clock() - child.started_at
        child.failures = child.failures + 1 if ran is None or ran < child.stable_after else 1
        if child.respawn and child.failures <= child.respawn_limit:
            delay = min(child.respawn_delay * 2 ** (child.failures - 1),
                        max(MAX_RESPAWN_DELAY, child.respawn_delay))
            child.restart_at = self.clock() + delay
            self.say(f'{child.name} exited with {code}; respawning in {delay:g} s')
            return
        if child.respawn:
            what = (f'{child.name} failed {child.failures} times in a row, each within '
                    f'{child.stable_after:g} s of its start (last exit code {code}): not '
                    'respawned again')
        else:
            what = f'{child.name} exited with {code}'
        if child.required and self.failed is None:
            self.failed = child.name
            self.failure = what if child.respawn else f'required node {what}'
            self.say(what + ('' if child.respawn else ' (required, no respawn)'))
        else:
            self.say(what)

    def poll(self) -> None:
        """Notice exits, schedule and perform restarts; call it often."""
        for child in self.children:
            p = child.popen
            if p is not None and child.restart_at is None and p.poll() is not None:
                if child.reader is not None:
                    child.reader.join(timeout=1.0)     # its last lines first
                child.exits.append(p.returncode)
                child.popen = None
                self._after_exit(child)
            elif child.restart_at is not None and not self.stopping \
                    and self.clock() >= child.restart_at:
                self.start(child)

    def alive(self) -> list[Child]:
        """Children whose process is running."""
        return [c for c in self.children if c.pid is not None]

    def signal(self, child: Child, sig: int) -> None:
        """Send a signal to a child's process group (it and anything it started)."""
        if child.pid is None:
            return
        try:
            os.killpg(child.pid, sig)
        except ProcessLookupError:
            pass

    def stop(self, children: list[Child] | None = None, sigint_wait: float = 8.0,
             sigterm_wait: float = 3.0) -> None:
        """Stop children (default: all): SIGINT, after ``sigint_wait`` s SIGTERM, after
        ``sigterm_wait`` s more SIGKILL; returns when all have exited."""
        self.stopping = True
        targets = self.children if children is None else children
        for child in targets:
            child.restart_at = None
        for sig, wait in ((signal.SIGINT, sigint_wait), (signal.SIGTERM, sigterm_wait),
                          (signal.SIGKILL, 5.0)):
            live = [c for c in targets if c.pid is not None]
            if not live:
                break
            if sig != signal.SIGINT:
                self.say(f'{signal.Signals(sig).name} to ' + ', '.join(c.name for c in live))
            for child in live:
                self.signal(child, sig)
            deadline = time.monotonic() + wait
            while time.monotonic() < deadline and any(c.pid is not None for c in live):
                time.sleep(0.05)
        for child in targets:
            if child.popen is not None:
                child.popen.wait()
                if child.reader is not None:
                    child.reader.join(timeout=1.0)
                child.exits.append(child.popen.returncode)
                child.popen = None

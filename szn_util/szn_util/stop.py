"""SIGINT and SIGTERM for a node process, from its first line to its exit.

A node process has two phases. While it starts (its modules import, rclpy initialises,
its nodes are built: a crowd's numba compile, a planner's CasADi functions, seconds on a
loaded machine) a stop request raises :class:`StopDuringStart` in the main thread, which
unwinds the start at once and ends the process with exit code 0: nothing has run yet
that needs finishing, and waiting for the start to end made a Ctrl-C in the first seconds
of a graph a 1.5 s watchdog exit. A main thread inside a long C call (an LLVM compile)
runs no signal handler; the watchdog then ends the process ``START_GRACE_S`` after the
signal, with the same line and exit code. Once the node spins (:meth:`StopRequest.started`), a
stop request only sets a flag that the spin loop and long callbacks (:func:`stop_requested`:
the planner's solve) look at, so that no callback is cut off half way (rclpy's own handlers
shut the context down under a running callback, which then failed with ``publisher's
context is invalid``).

In both phases a watchdog thread, woken by the signal's wakeup byte whatever the main
thread is doing, ends a process that is still running ``grace`` seconds after the signal
(one line, exit code 0: the stop was asked for, and a node must not outlive it). Its line
says where the main thread was; a stop still inside rclpy's teardown (a node's DDS
entities, where Fast DDS blocks for seconds when a whole graph stops at once on a loaded
machine, the context, its logging) is a warning, anything else an error. The watchdog
writes its line to the file descriptor itself, not through rclpy's logger, whose lock a
node being destroyed holds.

The watchdog needs the interpreter lock, which a main thread inside one long C call keeps
(rclpy destroys DDS entities without releasing it), and the SIGTERM that follows a SIGINT
only sets the flag again. So at the signal it also arms backstops that need no Python:
:class:`szn_util.hard_exit.HardExit` prints one line and ends the process with exit code 0
``HARD_EXIT_MARGIN_S`` after the grace, from a C library thread; where that is not
available (not Linux), ``faulthandler`` (a C thread) prints every thread's stack and exits
with code 1 ``BACKSTOP_S`` after the grace (with the hard exit it prints the stacks just
before it, without exiting). The kernel's SIGALRM (default action:
terminate) ends the process ``2 * BACKSTOP_S`` after the grace whatever happens.

This module imports nothing heavy, so that a console script can install the handlers
before it imports the node's module (:func:`node_entry`).
"""
from __future__ import annotations

import atexit
import faulthandler
import importlib
import os
import signal
import sys
import threading
import time
from typing import Callable, NoReturn

from .glfw_library import use_packaged_glfw
from .hard_exit import HardExit

STOP_GRACE_S = 1.5      # a stop that takes longer than this after the signal is cut short
START_GRACE_S = 0.3     # ... and one while the process starts (nothing to finish there)
HARD_EXIT_MARGIN_S = 0.3    # ... and if the watchdog cannot run, this much later (exit 0)
BACKSTOP_S = 2.0        # ... and without the hard exit, this much later still [s]
_current: 'StopRequest | None' = None


class StopDuringStart(BaseException):
    """A stop request while the process was starting: unwinds the start.

    A BaseException, like KeyboardInterrupt, so that no ``except Exception`` in library
    code (numba's compiler, say) swallows it."""


class StopRequest:
    """SIGINT / SIGTERM as :class:`StopDuringStart` while starting, then as a flag; plus
    the watchdog. One per process: :func:`install`."""

    def __init__(self, name: str, grace: float = STOP_GRACE_S) -> None:
        self.name, self.grace = name, grace
        self.event = threading.Event()
        self.finished = threading.Event()
        self._starting = True       # a signal raises StopDuringStart
        self._spinning = False      # the node spins (a stop has work to finish)
        self._armed = False
        self._arm_lock = threading.RLock()
        self._hard_exit = HardExit()
        self._read, write = os.pipe()
        os.set_blocking(write, False)
        self._previous = {sig: signal.signal(sig, self._handler)
                          for sig in (signal.SIGINT, signal.SIGTERM)}
        self._previous_fd = signal.set_wakeup_fd(write, warn_on_full_buffer=False)
        self._previous_unraisable = sys.unraisablehook
        sys.unraisablehook = self._unraisable
        threading.Thread(target=self._watch, name='stop-watchdog', daemon=True).start()

    def _handler(self, signum, frame) -> None:
        if not self.event.is_set():
            self.arm_backstops()
        self.event.set()
        if self._starting:
            self._starting = False          # once: the unwinding is not interrupted again
            raise StopDuringStart(signal.Signals(signum).name)

    def _unraisable(self, unraisable) -> None:
        """StopDuringStart raised where Python ignores exceptions (a weakref callback of
        importlib's module locks, a ``__del__``) is no error: the start goes on, and the
        stop flag or the watchdog ends it. Anything else goes to the previous hook."""
        if isinstance(unraisable.exc_value, StopDuringStart):
            return
        self._previous_unraisable(unraisable)

    def arm_backstops(self) -> None:
        """Arm the backstops (idempotent enough: the handler and the watchdog both do, at
        the signal, whichever runs first; later the main thread may block in a C call that
        holds the interpreter lock, or on a full output pipe, and neither could)."""
        # the lock makes a handler that comes second wait until the first caller has
        # armed everything: the main thread may go on into a C call that holds the
        # interpreter lock, and a watchdog thread half way through would never finish
        with self._arm_lock:
            if self._armed:
                return
            self._armed = True
            self._arm()

    def _arm(self) -> None:
        if self._spinning:
            after = self.grace + HARD_EXIT_MARGIN_S
            line = _console_line('WARN', self.name, time.time() + after,
                                 f'still stopping {after:g} s after the signal inside a C '
                                 "call that holds the interpreter lock (rclpy's teardown "
                                 'of DDS entities, context or logging, or a hang): '
                                 'exiting')
        else:
            after = START_GRACE_S + HARD_EXIT_MARGIN_S
            line = _console_line('INFO', self.name, time.time() + after,
                                 'stopped while starting (inside a C call)')
        if self._hard_exit.arm(after, line):
            # every thread's stack just before it: where the C call was
            faulthandler.dump_traceback_later(max(after - 0.01, 0.01), exit=False)
        else:
            faulthandler.dump_traceback_later(self.grace + BACKSTOP_S, exit=True)
        if signal.getsignal(signal.SIGALRM) == signal.SIG_DFL:
            signal.setitimer(signal.ITIMER_REAL, self.grace + 2 * BACKSTOP_S)

    def started(self) -> None:
        """The node spins: from now on a stop request is a flag (:meth:`is_set`)."""
        self._starting = False
        self._spinning = True

    def hold(self) -> None:
        """No signal raises from here on (what cleanup code calls first)."""
        self._starting = False

    def is_set(self) -> bool:
        """Whether a stop was requested."""
        return self.event.is_set()

    def cut_the_start(self) -> bool:
        """Whether an exception of the start is the stop's: a stop was requested before
        the node spun. StopDuringStart raised inside code that reports errors its own way
        arrives as another exception (a pybind11 module's ``ImportError: initialization
        failed``, the ``RuntimeError`` of a class body's ``__set_name__``)."""
        return self.event.is_set() and not self._spinning

    def _watch(self) -> None:
        try:
            os.read(self._read, 1)
        except OSError:
            return
        self.event.set()
        self.arm_backstops()
        if not self._spinning:
            # starting: the main thread may be inside a long C call (an LLVM compile),
            # where the handler cannot run; nothing has run that needs finishing
            if self.finished.wait(START_GRACE_S):
                self._disarm()
                return
            if not self._spinning:
                _flush()
                _write_line('INFO', self.name, 'stopped while starting')
                os._exit(0)
        if self.finished.wait(self.grace):
            self._disarm()               # done() may have run before the arming
            return
        calls, in_rclpy = _main_thread_calls()
        where = ' < '.join(calls) or 'unknown'
        _flush()
        if in_rclpy:
            _write_line('WARN', self.name, f"rclpy's teardown was still running "
                        f'{self.grace:g} s after the signal: exiting without it (other '
                        f"nodes may list this node's topics until its DDS lease ends; at "
                        f'{where})')
        else:
            _write_line('ERROR', self.name, f'still stopping {self.grace:g} s after the '
                        f'signal: exiting without finishing the cleanup (at {where})')
        os._exit(0)

    def _disarm(self) -> None:
        """Cancel the backstops (the process ends normally)."""
        self._hard_exit.cancel()
        faulthandler.cancel_dump_traceback_later()
        if signal.getsignal(signal.SIGALRM) == signal.SIG_DFL:
            signal.setitimer(signal.ITIMER_REAL, 0.0)

    def done(self) -> None:
        """The process is about to exit normally: no watchdog, handlers as before."""
        global _current
        self._starting = False
        self.finished.set()
        self._disarm()
        signal.set_wakeup_fd(self._previous_fd)
        sys.unraisablehook = self._previous_unraisable
        for sig, old in self._previous.items():
            signal.signal(sig, old)
        if _current is self:
            _current = None


def _main_thread_calls(depth: int = 4) -> tuple[list[str], bool]:
    """Where the main thread is, innermost call first (``file:line function``): what a
    stop that ran out of time was waiting for; and whether the innermost call is one of
    rclpy's (its teardown: DDS entities, the context, its logging)."""
    frame = sys._current_frames().get(threading.main_thread().ident)
    in_rclpy = frame is not None and \
        f'{os.sep}rclpy{os.sep}' in frame.f_code.co_filename
    calls = []
    while frame is not None and len(calls) < depth:
        code = frame.f_code
        calls.append(f'{os.path.basename(code.co_filename)}:{frame.f_lineno} {code.co_name}')
        frame = frame.f_back
    return calls, in_rclpy


def _console_line(level: str, name: str, stamp: float, message: str) -> str:
    """One line in rclpy's default console format."""
    return f'[{level}] [{stamp:.9f}] [{name}]: {message}'


def _write_line(level: str, name: str, message: str) -> None:
    """One console line straight to stderr's file descriptor: no lock of rclpy's logger
    (which a node being destroyed holds) and no Python stream buffer."""
    line = _console_line(level, name, time.time(), message) + '\n'
    try:
        os.write(2, line.encode('utf-8', 'replace'))
    except OSError:
        pass


def _flush() -> None:
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError):
            pass


def install(name: str, grace: float = STOP_GRACE_S) -> StopRequest:
    """The process's stop request, installed on the first call (later calls, such as
    :func:`szn_util.node_main.spin_node` after :func:`node_entry`, get the same one)."""
    global _current
    if _current is None:
        _current = StopRequest(name, grace)
    return _current


def stop_requested() -> bool:
    """Whether SIGINT or SIGTERM asked this process to stop (for work that runs long
    inside one callback, such as a solve, to end early)."""
    return _current is not None and _current.is_set()


def log_line(name: str, level: str, message: str) -> None:
    """One line in rclpy's console format, through rclpy's logger when it is loaded
    (the watchdog may fire before the node's modules have been imported)."""
    if 'rclpy.logging' in sys.modules:
        logger = sys.modules['rclpy.logging'].get_logger(name)
        getattr(logger, level.lower())(message)
    else:
        print(_console_line(level, name, time.time(), message), file=sys.stderr, flush=True)


def stop_cut(output: str) -> str | None:
    """Whether a node's console output shows a stop cut short by the watchdog, and where:
    ``'rclpy_teardown'`` (inside rclpy's teardown: the node's DDS entities, the context,
    its logging), ``'elsewhere'`` (the node's own code or a hang), None (not cut). For
    tests and stress tools that stop graphs. The watchdog's line names where the main
    thread was; the hard exit's line follows faulthandler's stacks, where the main
    thread's ends in ``<module>``, innermost call first."""
    lines = output.splitlines()
    if any('[ERROR]' in line and 'still stopping' in line for line in lines):
        return 'elsewhere'
    if any("rclpy's teardown was still running" in line for line in lines):
        return 'rclpy_teardown'
    if not any('inside a C call that holds the interpreter lock' in line for line in lines):
        return None
    for block in output.split('\n\n'):
        frames = [line.strip() for line in block.splitlines()
                  if line.strip().startswith('File ')]
        if frames and frames[-1].endswith('in <module>'):
            # a C call made from rclpy: destroying DDS entities, the context's shutdown,
            # its logging's finalisation (seen in CI: 1.8 s in rcl_logging_fini)
            return 'rclpy_teardown' if '/rclpy/' in frames[0] else 'elsewhere'
    return 'elsewhere'          # no stack to show it was the teardown


def stopped_while_starting(name: str) -> None:
    """The line and the exit of a process stopped while it started."""
    log_line(name, 'INFO', 'stopped while starting')
    stop = _current
    if stop is not None:
        stop.done()


def exit_process(code: int) -> NoReturn:
    """End the process now that its node is destroyed and rclpy shut down: the ``atexit``
    functions (a video recorder's close, logging's flush) and the streams' flush, then
    ``os._exit`` without the interpreter's teardown, which frees every module's objects
    one by one (measured on crowd_sim with numba loaded: 0.58 s from its last line to its
    exit at load 3.4, 0.04 s this way; six nodes stopping at once on two busy cores took
    seconds)."""
    try:
        atexit._run_exitfuncs()
    finally:
        _flush()
        os._exit(code)


def node_entry(module: str, name: str, function: str = 'main') -> Callable[[], None]:
    """A console-script entry point that installs the stop handlers before it imports
    ``module`` (numpy, rclpy, torch: seconds under load), calls its ``function`` and ends
    the process with :func:`exit_process`; a stop before the node spins ends it with exit
    code 0 and one line."""
    def main() -> None:
        stop = install(name)
        use_packaged_glfw()           # no pyGLFW probe process at `import mujoco`
        code = 0
        try:
            entry = getattr(importlib.import_module(module), function)
            entry()
        except StopDuringStart:
            stopped_while_starting(name)
        except Exception:
            if not stop.cut_the_start():
                raise
            stopped_while_starting(name)
        except SystemExit as exc:        # spin_node's exit code for bad input
            code = exc.code if isinstance(exc.code, int) else 1
            if exc.code is not None and not isinstance(exc.code, int):
                print(exc.code, file=sys.stderr)
        exit_process(code)
    main.__doc__ = f'{name}: {module}.{function} with the stop handlers of szn_util.stop'
    return main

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
(one line, exit code 0: the stop was asked for, and a node must not outlive it). The
watchdog needs the interpreter lock, and its line needs the output pipe; a main thread
blocked inside a C call that holds the lock, or a pipe nobody reads, would keep it from
ending the process, and the SIGTERM that follows a SIGINT only sets the flag again. So at
the signal the watchdog also arms two backstops that need neither: ``faulthandler`` (a C
thread) prints every thread's stack, to show where the process hung, and exits with code 1
``BACKSTOP_S`` after the grace; the kernel's SIGALRM (default action: terminate) ends the
process ``2 * BACKSTOP_S`` after it whatever happens.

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

STOP_GRACE_S = 1.5      # a stop that takes longer than this after the signal is cut short
START_GRACE_S = 0.3     # ... and one while the process starts (nothing to finish there)
BACKSTOP_S = 2.0        # ... and if the watchdog cannot run, this much later still [s]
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
        self._read, write = os.pipe()
        os.set_blocking(write, False)
        self._previous = {sig: signal.signal(sig, self._handler)
                          for sig in (signal.SIGINT, signal.SIGTERM)}
        self._previous_fd = signal.set_wakeup_fd(write, warn_on_full_buffer=False)
        threading.Thread(target=self._watch, name='stop-watchdog', daemon=True).start()

    def _handler(self, signum, frame) -> None:
        if not self.event.is_set():
            self.arm_backstops()
        self.event.set()
        if self._starting:
            self._starting = False          # once: the unwinding is not interrupted again
            raise StopDuringStart(signal.Signals(signum).name)

    def arm_backstops(self) -> None:
        """Arm the backstops (idempotent enough: the handler and the watchdog both do, at
        the signal, whichever runs first; later the main thread may block in a C call that
        holds the interpreter lock, or on a full output pipe, and neither could)."""
        if self._armed:
            return
        self._armed = True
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
                _disarm()
                return
            if not self._spinning:
                log_line(self.name, 'INFO', 'stopped while starting')
                _flush()
                os._exit(0)
        if self.finished.wait(self.grace):
            _disarm()                    # done() may have run before the arming
            return
        log_line(self.name, 'ERROR', f'still stopping {self.grace:g} s after the signal: '
                 'exiting without finishing the cleanup')
        _flush()
        os._exit(0)

    def done(self) -> None:
        """The process is about to exit normally: no watchdog, handlers as before."""
        global _current
        self._starting = False
        self.finished.set()
        _disarm()
        signal.set_wakeup_fd(self._previous_fd)
        for sig, old in self._previous.items():
            signal.signal(sig, old)
        if _current is self:
            _current = None


def _flush() -> None:
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError):
            pass


def _disarm() -> None:
    """Cancel the watchdog's backstops (the process ends normally)."""
    faulthandler.cancel_dump_traceback_later()
    if signal.getsignal(signal.SIGALRM) == signal.SIG_DFL:
        signal.setitimer(signal.ITIMER_REAL, 0.0)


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
        print(f'[{level}] [{time.time():.9f}] [{name}]: {message}', file=sys.stderr,
              flush=True)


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

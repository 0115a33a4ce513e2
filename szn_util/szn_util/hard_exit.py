"""An exit with code 0 at a deadline that needs neither the interpreter lock nor Python.

A stopping node process sometimes spends seconds inside one C call that holds the
interpreter lock: rclpy destroys each publisher, subscription and service through
pybind11 without releasing it, and Fast DDS's entity deletion blocked for 1-5 s when the
six processes of a graph stopped at once on two loaded cores (measured: 4 of 22 stops,
every node's stack in ``rclpy/publisher.py destroy`` or ``service.py destroy``,
docs/results.md "Node stops"). No Python thread runs meanwhile, so the stop watchdog of
:mod:`szn_util.stop` could neither end the process nor say why, and the process ran until
faulthandler's backstop ended it with exit code 1 (a launcher reports that as a crash).

:class:`HardExit` arms two POSIX timers whose expiry runs a C function on a thread of the
C library (``timer_create`` with ``SIGEV_THREAD``): at the deadline ``puts`` writes one
line prepared beforehand (C's stdout made unbuffered when armed), a moment later
``_exit(code)`` ends the process (0 unless the caller knows better: a launcher that has
its run's exit code). The timers pass their ``sigval`` as the function's only argument:
the line's address to ``puts``, the exit code to ``_exit``. Linux only (glibc's
``timer_create``); elsewhere :meth:`HardExit.arm` returns False and the caller keeps its
other backstops.
"""
from __future__ import annotations

import ctypes
import ctypes.util
import sys

_CLOCK_MONOTONIC = 1
_SIGEV_THREAD = 2
_LINE_TO_EXIT_S = 0.02      # from the printed line to the exit (the line gets out first)


class _Sigval(ctypes.Union):
    _fields_ = [('sival_int', ctypes.c_int), ('sival_ptr', ctypes.c_void_p)]


class _SigevThread(ctypes.Structure):
    _fields_ = [('function', ctypes.c_void_p), ('attribute', ctypes.c_void_p)]


class _SigevUnion(ctypes.Union):
    _fields_ = [('pad', ctypes.c_int * 12), ('tid', ctypes.c_int),
                ('thread', _SigevThread)]


class _Sigevent(ctypes.Structure):
    """Linux's ``struct sigevent`` (64 bytes on 64-bit targets)."""
    _fields_ = [('value', _Sigval), ('signo', ctypes.c_int), ('notify', ctypes.c_int),
                ('un', _SigevUnion)]


class _Timespec(ctypes.Structure):
    _fields_ = [('sec', ctypes.c_long), ('nsec', ctypes.c_long)]


class _Itimerspec(ctypes.Structure):
    _fields_ = [('interval', _Timespec), ('value', _Timespec)]


def _libc() -> ctypes.CDLL | None:
    if not sys.platform.startswith('linux'):
        return None
    try:
        # PyDLL: the calls keep the interpreter lock, so arming is not interrupted by a
        # main thread that takes the lock into a long C call
        libc = ctypes.PyDLL(ctypes.util.find_library('c') or 'libc.so.6', use_errno=True)
        libc.timer_create.argtypes = [ctypes.c_int, ctypes.c_void_p, ctypes.c_void_p]
        libc.timer_settime.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_void_p,
                                       ctypes.c_void_p]
        libc.timer_delete.argtypes = [ctypes.c_void_p]
        libc.setvbuf.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_int,
                                 ctypes.c_size_t]
    except (OSError, AttributeError):        # no timer_create: glibc before 2.34, musl
        return None
    return libc


class HardExit:
    """Print ``line`` and ``_exit(code)`` after a delay, from a C thread (see the module)."""

    def __init__(self) -> None:
        self._libc = _libc()
        self._timers: list[ctypes.c_void_p] = []
        self._line: ctypes.Array | None = None       # kept alive while a timer may print it

    @property
    def available(self) -> bool:
        """Whether this platform has the timers (Linux with glibc)."""
        return self._libc is not None

    def arm(self, after_s: float, line: str, code: int = 0) -> bool:
        """From now on, ``after_s`` seconds later, print ``line`` to stdout and exit with
        ``code`` (0-255), whatever the interpreter is doing; False where unavailable or if
        a timer cannot be made (then nothing is armed)."""
        if not 0 <= code <= 255:
            raise ValueError(f'an exit code is 0-255, not {code}')
        libc = self._libc
        if libc is None or self._timers:
            return bool(self._timers)
        self._line = ctypes.create_string_buffer(line.encode('utf-8', 'replace'))
        try:
            stdout = ctypes.c_void_p.in_dll(libc, 'stdout')
            libc.setvbuf(stdout, None, 2, 0)                 # _IONBF: puts writes at once
        except (ValueError, AttributeError):
            pass
        puts = ctypes.cast(libc.puts, ctypes.c_void_p).value
        exit_now = ctypes.cast(libc._exit, ctypes.c_void_p).value
        plan = ((puts, ctypes.cast(self._line, ctypes.c_void_p).value, after_s),
                (exit_now, code, after_s + _LINE_TO_EXIT_S))
        for function, value, delay in plan:
            timer = self._timer(function, value, delay)
            if timer is None:
                self.cancel()
                return False
            self._timers.append(timer)
        return True

    def _timer(self, function: int, value: int | None, delay: float
               ) -> ctypes.c_void_p | None:
        libc = self._libc
        event = _Sigevent()
        event.notify = _SIGEV_THREAD
        event.value.sival_ptr = value or None
        event.un.thread.function = function
        timer = ctypes.c_void_p()
        if libc.timer_create(_CLOCK_MONOTONIC, ctypes.byref(event), ctypes.byref(timer)):
            return None
        whole = int(delay)
        spec = _Itimerspec(value=_Timespec(whole, int((delay - whole) * 1e9)))
        if libc.timer_settime(timer, 0, ctypes.byref(spec), None):
            libc.timer_delete(timer)
            return None
        return timer

    def cancel(self) -> None:
        """Disarm (the process ends normally)."""
        for timer in self._timers:
            self._libc.timer_delete(timer)
        self._timers.clear()

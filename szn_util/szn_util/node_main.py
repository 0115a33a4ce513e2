"""The entry point every szn node's console script shares.

:func:`spin_node` owns the node's life: rclpy without its signal handlers, SIGINT and
SIGTERM as a stop request that the spin loop sees between callbacks (rclpy's own handlers
shut the context down under a running callback, which then failed with ``publisher's
context is invalid`` or in ``take_message``), the node destroyed before the context, and
a watchdog that ends a process whose stop hangs. Bad input at start (a parameter of the
wrong type or out of range, a bad scenario or weight file: ValueError) is one FATAL line
and exit code 2; parameter overrides that name no declared parameter are warned about.
With ``$SZN_PROFILE_DIR`` set, the spin loop is profiled (cProfile) into that folder, one
``<node>.prof`` per node.

:func:`spin_nodes` does the same for several nodes in one process (the onboard graph's
``onboard_process``): one context, one executor, each node keeping its own name,
parameters and services, so ``ros2 node`` and ``ros2 param`` see every node as before.
"""
from __future__ import annotations

import contextlib
import difflib
import os
import signal
import sys
import threading
import time
from typing import Callable, Iterator, Sequence

import rclpy
from rclpy.exceptions import InvalidParameterTypeException, \
    InvalidParameterValueException, ParameterUninitializedException
from rclpy.executors import Executor, ExternalShutdownException, SingleThreadedExecutor
from rclpy.impl.implementation_singleton import rclpy_implementation
from rclpy.logging import get_logger
from rclpy.node import Node
from rclpy.signals import SignalHandlerOptions

RCLError = rclpy_implementation.RCLError

STOP_GRACE_S = 1.5      # a stop that takes longer than this after the signal is cut short
SPIN_PERIOD_S = 0.1     # the longest the spin loop waits before it looks at the stop flag
EXIT_BAD_INPUT = 2
PROFILE_ENV = 'SZN_PROFILE_DIR'
BAD_INPUT = (ValueError, InvalidParameterTypeException, InvalidParameterValueException,
             ParameterUninitializedException)


class StopRequest:
    """SIGINT / SIGTERM as a flag, plus a watchdog thread.

    The Python handler (run by the main thread between bytecodes) only sets the flag.
    The signal's wakeup byte (written by the C-level handler, whatever the main thread is
    doing) wakes the watchdog, which sets the flag too and, if the process is still
    running ``grace`` seconds later, logs one line and exits it with code 0: the stop
    was asked for, and a node must not outlive it."""

    def __init__(self, name: str, grace: float = STOP_GRACE_S) -> None:
        self.name, self.grace = name, grace
        self.event = threading.Event()
        self.finished = threading.Event()
        self._read, write = os.pipe()
        os.set_blocking(write, False)
        self._previous = {sig: signal.signal(sig, self._handler)
                          for sig in (signal.SIGINT, signal.SIGTERM)}
        self._previous_fd = signal.set_wakeup_fd(write, warn_on_full_buffer=False)
        threading.Thread(target=self._watch, name='stop-watchdog', daemon=True).start()

    def _handler(self, signum, frame) -> None:
        self.event.set()

    def is_set(self) -> bool:
        """Whether a stop was requested."""
        return self.event.is_set()

    def _watch(self) -> None:
        try:
            os.read(self._read, 1)
        except OSError:
            return
        self.event.set()
        if self.finished.wait(self.grace):
            return
        get_logger(self.name).error(f'still stopping {self.grace:g} s after the signal: '
                                    'exiting without finishing the cleanup')
        for stream in (sys.stdout, sys.stderr):
            try:
                stream.flush()
            except (OSError, ValueError):
                pass
        os._exit(0)

    def done(self) -> None:
        """The process is about to exit normally: no watchdog, handlers as before."""
        self.finished.set()
        signal.set_wakeup_fd(self._previous_fd)
        for sig, old in self._previous.items():
            signal.signal(sig, old)


def unknown_overrides(node: Node, declared_elsewhere: frozenset[str] = frozenset()
                      ) -> list[str]:
    """One warning per parameter override (``-p``, parameter file) of ``node`` that no
    declared parameter takes, naming the closest declared name. ``declared_elsewhere``:
    the parameters of the other nodes of the process (a ``-p`` reaches every node of
    it, and is only wrong when none declares it)."""
    if getattr(node, '_allow_undeclared_parameters', False):
        return []
    declared = set(node._parameters)
    out = []
    for name in sorted(set(getattr(node, '_parameter_overrides', {})) - declared
                       - declared_elsewhere):
        if name.startswith('qos_overrides.'):
            continue
        close = difflib.get_close_matches(name, sorted(declared), n=1)
        hint = f" (did you mean '{close[0]}'?)" if close else ''
        out.append(f"parameter '{name}' is not a parameter of this node{hint}: ignored")
    return out


def spin_node(factory: Callable[[], Node], name: str, args=None) -> None:
    """Init rclpy, build the node, spin until SIGINT / SIGTERM or an external shutdown,
    destroy the node, shut down; exit code 0 on a stop, 2 on bad input at start."""
    _spin([factory], name, args, SingleThreadedExecutor)


def spin_nodes(factories: Sequence[Callable[[], Node]], name: str, args=None) -> None:
    """:func:`spin_node` for several nodes in one process (``name``: the process, for its
    log lines and profile), built in order and destroyed in reverse.

    One executor for all of them: rclpy's EventsExecutor (``rclpy.experimental``, Jazzy),
    which keeps its wait set in C++ instead of rebuilding it in Python at every wake, the
    largest CPU cost of these nodes (measured on the mocap replay: the three nodes in one
    process took 16 % of a core with it, 29-32 % with the SingleThreadedExecutor, the
    same as three processes; rclpy's MultiThreadedExecutor, with a thread per node, 88 %
    and latencies of a second). It is single-threaded like the SingleThreadedExecutor: a
    node's callbacks never overlap, and a solve holds up the other nodes' callbacks while
    it runs (the onboard launch file gives the tracker a mocap queue that outlasts one).
    Found in testing: creating a timer while it spins can fire a running periodic ROS-time
    timer once early (then skip its next period); one-shot timers, such as the planner's
    prediction timeouts, fire on time. ``-p`` values reach every node, as in any ROS 2
    process; one is reported unknown only when no node declares it."""
    from rclpy.experimental import EventsExecutor
    _spin(factories, name, args, EventsExecutor)


def _spin(factories: Sequence[Callable[[], Node]], name: str, args,
          make_executor: Callable[[], Executor]) -> None:
    stop = StopRequest(name)
    try:
        rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    except RCLError as exc:       # --ros-args rcl cannot parse (-p 'horizon:=[1,')
        get_logger(name).fatal(f'bad command-line arguments: {_one_line(exc)}')
        stop.done()
        raise SystemExit(EXIT_BAD_INPUT) from None
    nodes: list[Node] = []
    code = 0
    try:
        try:
            for factory in factories:
                nodes.append(factory())
        except BAD_INPUT as exc:
            get_logger(name).fatal(_one_line(exc))
            code = EXIT_BAD_INPUT
        else:
            for node in nodes:
                others = frozenset().union(*(set(n._parameters) for n in nodes
                                             if n is not node))
                for warning in unknown_overrides(node, others):
                    node.get_logger().warning(warning)
            executor = make_executor()
            for node in nodes:
                executor.add_node(node)
            with _profiled(name):
                while not stop.is_set() and rclpy.ok():
                    executor.spin_once(timeout_sec=SPIN_PERIOD_S)
            for node in nodes:
                executor.remove_node(node)
            executor.shutdown()
    except ExternalShutdownException:
        pass
    finally:
        for node in reversed(nodes):
            node.destroy_node()
        rclpy.try_shutdown()
        stop.done()
    if code:
        raise SystemExit(code)


@contextlib.contextmanager
def _profiled(name: str) -> Iterator[None]:
    """With ``$SZN_PROFILE_DIR`` set, cProfile the spin loop into ``<dir>/<name>.prof``
    (``python -m pstats``, snakeviz): where a node spends its CPU in a real graph. The
    timer is the thread's CPU time, so waiting in the executor counts as the idle time it
    is and the profile adds up to the CPU the loop used (a wall-clock profile put ~80 %
    of every node in ``wait``)."""
    folder = os.environ.get(PROFILE_ENV)
    if not folder:
        yield
        return
    import cProfile
    profile = cProfile.Profile(time.thread_time)
    profile.enable()
    try:
        yield
    finally:
        profile.disable()
        os.makedirs(folder, exist_ok=True)
        profile.dump_stats(os.path.join(folder, f'{name}.prof'))


def _one_line(exc: BaseException) -> str:
    """An exception's message on one line (rclpy's parameter errors span several)."""
    return ' '.join(str(exc).split()) or type(exc).__name__

"""The entry point every szn node's console script shares.

:func:`spin_node` owns the node's life: rclpy without its signal handlers, SIGINT and
SIGTERM through :mod:`szn_util.stop` (while the node starts, a stop unwinds the start and
exits 0 at once; once it spins, a stop request that the spin loop sees between callbacks,
since rclpy's own handlers shut the context down under a running callback, which then
failed with ``publisher's context is invalid`` or in ``take_message``), the node
destroyed before the context, and a watchdog that ends a process whose stop hangs. Bad
input at start (a parameter of the wrong type or out of range, a bad scenario or weight
file: ValueError) is one FATAL line and exit code 2; parameter overrides that name no
declared parameter are warned about. With ``$SZN_PROFILE_DIR`` set, the spin loop is
profiled (cProfile) into that folder, one ``<node>.prof`` per node.

:func:`spin_nodes` does the same for several nodes in one process (the onboard graph's
``onboard_process``): one context, one executor, each node keeping its own name,
parameters and services, so ``ros2 node`` and ``ros2 param`` see every node as before.
"""
from __future__ import annotations

import contextlib
import difflib
import os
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

from .stop import install, StopDuringStart, stopped_while_starting

RCLError = rclpy_implementation.RCLError

SPIN_PERIOD_S = 0.1     # the longest the spin loop waits before it looks at the stop flag
EXIT_BAD_INPUT = 2
PROFILE_ENV = 'SZN_PROFILE_DIR'
BAD_INPUT = (ValueError, InvalidParameterTypeException, InvalidParameterValueException,
             ParameterUninitializedException)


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


def spin_node(factory: Callable[[], Node], name: str, args=None,
              awaits: bool = False) -> None:
    """Init rclpy, build the node, spin until SIGINT / SIGTERM or an external shutdown,
    destroy the node, shut down; exit code 0 on a stop, 2 on bad input at start.

    The executor is rclpy's EventsExecutor (see :func:`spin_nodes`): the wait set rebuilt
    at every wake is most of the CPU of a node on a 500 Hz stream (the lockstep
    simulation's bridge and low level: the short e2e scene took 51 s of wall time and
    63 s of CPU with it, 66 s and 112 s with the SingleThreadedExecutor,
    docs/results.md, "Executors"). ``awaits``: the node
    runs coroutines that await futures (an action server's execute callback); the
    EventsExecutor resumes such a coroutine at once, again and again, while it waits (a
    whole core for as long as a goal is active, measured), so that node gets the
    SingleThreadedExecutor, which resumes it only when the executor wakes."""
    _spin([factory], name, args, SingleThreadedExecutor if awaits else _events_executor)


def _events_executor() -> Executor:
    from rclpy.experimental import EventsExecutor
    return EventsExecutor()


def spin_nodes(factories: Sequence[Callable[[], Node]], name: str, args=None) -> None:
    """:func:`spin_node` for several nodes in one process (``name``: the process, for its
    log lines and profile), built in order and destroyed in reverse, on one executor.

    rclpy's EventsExecutor (``rclpy.experimental``, Jazzy) keeps its wait set in C++
    instead of rebuilding it in Python at every wake, the largest CPU cost of these nodes
    (measured on the mocap replay: the three onboard nodes in one process took 16 % of a
    core with it, 29-32 % with the SingleThreadedExecutor, the same as three processes;
    rclpy's MultiThreadedExecutor, with a thread per node, 88 % and latencies of a
    second). Both are single-threaded: a node's callbacks never overlap, and a solve holds
    up the other nodes' callbacks while it runs (the onboard launch file gives the tracker
    a mocap queue that outlasts one). Found in testing: creating a timer while it spins
    can fire a running periodic ROS-time timer once early (then skip its next period);
    one-shot timers, such as the planner's prediction timeouts, fire on time. A coroutine
    that awaits (szn_mpc's goal action) keeps it busy while it waits: see
    :func:`spin_node`. ``-p`` values reach every node, as in any ROS 2 process; one is
    reported unknown only when no node declares it."""
    _spin(factories, name, args, _events_executor)


def _spin(factories: Sequence[Callable[[], Node]], name: str, args,
          make_executor: Callable[[], Executor]) -> None:
    stop = install(name)
    nodes: list[Node] = []
    code = 0
    try:
        try:
            rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
        except RCLError as exc:       # --ros-args rcl cannot parse (-p 'horizon:=[1,')
            get_logger(name).fatal(f'bad command-line arguments: {_one_line(exc)}')
            raise SystemExit(EXIT_BAD_INPUT) from None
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
            # from here a stop is a flag: rclpy's executor interrupted half-built fails in
            # its __del__ (no _sigint_gc), and the loop below sees the flag at once
            stop.hold()
            executor = make_executor()
            for node in nodes:
                executor.add_node(node)
            stop.started()
            with _profiled(name):
                while not stop.is_set() and rclpy.ok():
                    executor.spin_once(timeout_sec=SPIN_PERIOD_S)
            for node in nodes:
                executor.remove_node(node)
            executor.shutdown()
    except ExternalShutdownException:
        pass
    except StopDuringStart:
        code = -1
    except Exception:
        if not stop.cut_the_start():
            raise
        code = -1
    finally:
        stop.hold()                   # no signal raises inside the cleanup
        for node in reversed(nodes):
            node.destroy_node()
        rclpy.try_shutdown()
        _destroy_default_context()
        if code == -1:
            stopped_while_starting(name)
        else:
            stop.done()
    if code > 0:
        raise SystemExit(code)


def _destroy_default_context() -> None:
    """Finalise the default context (its DDS participant goes away, shared-memory ports
    included) now, not whenever the interpreter's teardown collects it: a node process
    ends with ``os._exit`` (:func:`szn_util.stop.exit_process`), which skips that."""
    try:
        rclpy.get_default_context().destroy()
    except (RCLError, RuntimeError):
        pass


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

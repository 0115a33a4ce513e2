"""Work items as Ray tasks behind :class:`concurrent.futures.Executor` (``--ray``; ROS-free).

Ray itself is imported only when :func:`connect` opens a pool (``--ray``): it takes ~0.6 s
to import and several seconds to start, which no other command should pay.

Each item runs as one task of one CPU (:func:`_call`: one BLAS thread, then ``fn(item)``),
so a trial computes exactly what it computes in a local process; an exception it raises
comes back as itself (ValueError, ImportError, ...), not wrapped in Ray's. The workers
import the function and the items' classes by name: on a cluster every node needs the
same workspace and venv (its ``ray start`` run from a shell that sourced env.sh).
"""
from __future__ import annotations

import logging
import os
import socket
import sys
from concurrent.futures import Executor, Future
from contextlib import contextmanager
from typing import Any, Callable, Iterator


class WorkersError(RuntimeError):
    """The workers cannot be reached or started (one line, for the command to print)."""


DEFAULT_PORT = 6379          # `ray start --head`'s GCS port
PROBE_TIMEOUT = 5.0          # [s] for the head's TCP port to answer
# the local instance's shared-memory object store: results are small (a trial's record is
# kilobytes), and Ray's default, 30 % of the memory, is not needed
LOCAL_OBJECT_STORE = 256 * 2 ** 20   # [B]


def parse_address(address: str) -> tuple[str, int]:
    """``HOST[:PORT]`` -> (host, port); ValueError (one line) for anything else (a Ray
    Client ``ray://`` address included: the driver runs on a node of the cluster)."""
    if '://' in address:
        raise ValueError(f'--ray {address}: give the head as HOST[:PORT] (Ray Client '
                         "addresses are not used: run szn on a node of the cluster)")
    host, sep, port = address.rpartition(':')
    if not sep:
        host, port = address, str(DEFAULT_PORT)
    if not host or not port.isdigit() or not 0 < int(port) < 65536:
        raise ValueError(f'--ray {address}: expected HOST[:PORT], e.g. 192.168.1.10:6379')
    return host, int(port)


def probe(host: str, port: int, timeout: float = PROBE_TIMEOUT) -> None:
    """WorkersError (one line) unless something accepts TCP connections at host:port:
    Ray itself retries an absent head for minutes, logging every attempt."""
    where = f'--ray {host}:{port}'
    try:
        with socket.create_connection((host, port), timeout=timeout):
            pass
    except socket.gaierror:
        raise WorkersError(f'{where}: cannot resolve the host {host!r}') from None
    except ConnectionRefusedError:
        raise WorkersError(f'{where}: no Ray head there (connection refused); start one '
                           f'with `ray start --head --port {port}`') from None
    except (socket.timeout, TimeoutError):
        raise WorkersError(f'{where}: no answer in {timeout:g} s (host down, or a '
                           'firewall in the way)') from None
    except OSError as err:
        raise WorkersError(f'{where}: {err.strerror or err}') from None


def _call(fn: Callable[[Any], Any], item: Any) -> Any:
    """One work item in a Ray worker, with one BLAS thread as the process pool's workers
    have (a worker process runs one task at a time)."""
    from szn_planner.threads import one_blas_thread
    one_blas_thread()
    return fn(item)


def _first_line(err: BaseException) -> str:
    text = str(err).strip()
    return f'{type(err).__name__}: {text.splitlines()[0] if text else ""}'


class RayExecutor(Executor):
    """``submit(fn, item)`` -> a Future of ``fn(item)`` run as a Ray task of one CPU.
    ``capacity``: the CPUs of the Ray instance (how many items run at once)."""

    def __init__(self, capacity: int) -> None:
        import ray
        self.capacity = capacity
        self._task = ray.remote(num_cpus=1)(_call)
        self._pending: dict[Any, Future] = {}

    def submit(self, fn: Callable[[Any], Any], /, *args: Any, **kwargs: Any) -> Future:
        if len(args) != 1 or kwargs:
            raise TypeError('RayExecutor.submit(fn, item): one item')
        ref = self._task.remote(fn, args[0])
        out: Future = Future()
        out.set_running_or_notify_cancel()
        self._pending[ref] = out
        ref.future().add_done_callback(lambda f, ref=ref: self._settle(ref, f))
        return out

    def _settle(self, ref: Any, done: Future) -> None:
        from ray.exceptions import RayTaskError
        out = self._pending.pop(ref, None)
        if out is None:
            return
        try:
            out.set_result(done.result())
        except RayTaskError as err:
            # the exception the item raised, as a local run would raise it
            cause = err.cause
            out.set_exception(cause if isinstance(cause, Exception) else
                              WorkersError(f'a Ray task failed: {_first_line(err)}'))
        except Exception as err:           # a worker or node died, the task was cancelled
            out.set_exception(WorkersError(f'a Ray task failed: {_first_line(err)}'))

    def shutdown(self, wait: bool = True, *, cancel_futures: bool = False) -> None:
        """Cancel the tasks still running when ``cancel_futures`` (their Futures then
        fail); the Ray instance itself is left to :func:`connect`."""
        if cancel_futures:
            import ray
            for ref in list(self._pending):
                ray.cancel(ref, force=True)


@contextmanager
def connect(address: str, cpus: int | None) -> Iterator[RayExecutor]:
    """A :class:`RayExecutor` on the Ray cluster whose head is at ``address`` (HOST[:PORT]:
    every CPU it has; ``cpus`` is for a local instance only), or on a local Ray instance of
    ``cpus`` CPUs (None: every core) when ``address`` is ''. A Ray this process has already
    joined is used as it is (and left running; the address is still checked).
    WorkersError (one line) when the head does not answer or Ray cannot start."""
    if address:
        try:
            host, port = parse_address(address)
        except ValueError as err:
            raise WorkersError(str(err)) from None
        probe(host, port)
    # a local instance reports nothing to Ray's usage statistics unless the user says so
    os.environ.setdefault('RAY_USAGE_STATS_ENABLED', '0')
    try:
        import ray
    except ImportError as err:
        raise WorkersError(f'--ray needs Ray ({err}); `make setup` installs it') from None
    owned = not ray.is_initialized()
    if owned:
        try:
            if address:
                ray.init(address=f'{host}:{port}', logging_level=logging.WARNING)
            else:
                # 'local': a new instance, not one a `ray start` left on this machine
                ray.init(address='local', num_cpus=cpus, include_dashboard=False,
                         object_store_memory=LOCAL_OBJECT_STORE,
                         logging_level=logging.WARNING)
        except WorkersError:
            raise
        except Exception as err:           # Ray's own: ConnectionError, RuntimeError, ...
            where = f'--ray {address}' if address else '--ray (a local instance)'
            raise WorkersError(f'{where}: Ray did not start: {_first_line(err)}') from None
    pool = None
    try:
        capacity = int(ray.cluster_resources().get('CPU', 0))
        if capacity < 1:
            raise WorkersError('--ray: the Ray cluster has no CPUs')
        pool = RayExecutor(capacity)
        if owned:                          # once, by whoever joined it
            print(f'Ray: {cluster_line()} '
                  f'({"the cluster at " + address if address else "local"})', file=sys.stderr)
        yield pool
    finally:
        if pool is not None:
            pool.shutdown(cancel_futures=True)
        if owned:
            ray.shutdown()


def cluster_line() -> str:
    """'N CPUs on M nodes' of the Ray instance this process joined."""
    import ray
    nodes = [n for n in ray.nodes() if n.get('Alive')]
    cpus = int(ray.cluster_resources().get('CPU', 0))
    return (f'{cpus} CPU{"s" if cpus != 1 else ""} on {len(nodes)} '
            f'node{"s" if len(nodes) != 1 else ""}')

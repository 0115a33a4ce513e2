"""Work items of the harnesses in parallel, with a progress bar (ROS-free).

One interface, two places to run: :class:`Workers` names local processes (``--jobs N``)
or Ray tasks (``--ray [ADDRESS]``: a local Ray instance, or the cluster whose head is at
ADDRESS); :meth:`Workers.pool` opens a :class:`concurrent.futures.Executor` for either,
and :func:`parallel_map` runs a list through it. The work function and its items are the
same in every case, so every trial takes the one code path, whichever runs it. Ray is
imported only when a Ray pool opens (``szn_bench.ray_pool``).
"""
from __future__ import annotations

import argparse
import sys
from concurrent.futures import as_completed, Executor, Future
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Callable, Iterable, Iterator, TypeVar

from .ray_pool import connect, WorkersError   # Ray itself: only when a Ray pool opens

__all__ = ['Lookahead', 'Workers', 'WorkersError', 'add_arguments', 'from_args',
           'parallel_map', 'session']

A = TypeVar('A')
R = TypeVar('R')


@dataclass(frozen=True)
class Workers:
    """Where work items run. ``ray`` None: ``jobs`` local processes (1: in this one, in
    order); ``ray`` '': a local Ray instance of ``jobs`` CPUs (None: every core); else the
    Ray cluster whose head is at ``ray`` (HOST[:PORT], port 6379 by default), every CPU it
    has (``jobs`` must then be None)."""

    jobs: int | None = 1
    ray: str | None = None

    @property
    def serial(self) -> bool:
        """Whether the items run in this process, in order."""
        return self.ray is None and (self.jobs or 1) == 1

    @contextmanager
    def pool(self) -> Iterator[Executor]:
        """An executor whose ``submit(fn, item)`` runs ``fn(item)`` with one BLAS thread:
        in a process pool, or as a Ray task (see :func:`szn_bench.ray_pool.connect`);
        WorkersError (one line) when Ray is not installed or its cluster is not there.
        ``capacity`` on the executor: how many items run at once."""
        if self.ray is None:
            from concurrent.futures import ProcessPoolExecutor

            from szn_planner.threads import one_blas_thread
            with ProcessPoolExecutor(self.jobs or 1, initializer=one_blas_thread) as pool:
                pool.capacity = self.jobs or 1
                yield pool
            return
        with connect(self.ray, self.jobs) as pool:
            yield pool


@contextmanager
def session(workers: Workers) -> Iterator[None]:
    """Keeps ``workers`` up for every pool opened inside (a Ray instance starts once for
    a bench's trials and its fault report's reruns); nothing to do for processes.
    WorkersError (one line) when Ray cannot start or its cluster is not there."""
    if workers.ray is None:
        yield
        return
    with workers.pool():
        yield


def add_arguments(parser: argparse.ArgumentParser, what: str) -> None:
    """``--jobs N`` and ``--ray [ADDRESS]`` (see :func:`from_args`)."""
    parser.add_argument('--jobs', type=int, default=None, metavar='N',
                        help=f'{what} in N parallel processes (default 1); with --ray and '
                             'no ADDRESS: the CPUs of the local Ray instance (default: every '
                             'core)')
    parser.add_argument('--ray', nargs='?', const='', default=None, metavar='ADDRESS',
                        help=f'{what} as Ray tasks: on a local Ray instance, or on the Ray '
                             'cluster whose head is at ADDRESS (HOST[:PORT], port 6379 by '
                             "default; `ray start --head` there); the same results as --jobs")


def from_args(args: argparse.Namespace) -> Workers:
    """The :class:`Workers` of ``--jobs`` and ``--ray``; ValueError (one line) for
    ``--jobs`` < 1 or ``--jobs`` with a cluster's ADDRESS."""
    if args.jobs is not None and args.jobs < 1:
        raise ValueError('--jobs must be at least 1')
    if args.ray and args.jobs is not None:
        raise ValueError(f"--ray {args.ray}: the cluster's CPUs decide how many run at once; "
                         'leave out --jobs')
    return Workers(args.jobs if args.ray is not None else (args.jobs or 1), args.ray)


class Lookahead:
    """``fn(item)`` for a search that asks for one item at a time, computed on ``pool``
    (an executor of :meth:`Workers.pool`) ahead of its asking: :meth:`start` submits the
    items it will ask for, :meth:`start_ahead` the ones it may ask for while workers are
    idle, :meth:`get` waits for one. Items are told apart by ``key(item)``; each runs once
    (results the search never asks for are dropped with it)."""

    def __init__(self, fn: Callable[[A], R], pool: Executor, key: Callable[[A], object]):
        self.fn, self.pool, self.key = fn, pool, key
        self._started: dict[object, Future] = {}

    def start(self, items: Iterable[A]) -> None:
        """Submit the items not yet submitted."""
        for item in items:
            if self.key(item) not in self._started:
                self._started[self.key(item)] = self.pool.submit(self.fn, item)

    def start_ahead(self, groups: Iterable[Iterable[A]]) -> None:
        """Submit the groups in order while fewer items run than the pool has workers."""
        for items in groups:
            if sum(not f.done() for f in self._started.values()) >= self.pool.capacity:
                return
            self.start(items)

    def get(self, item: A) -> R:
        """``fn(item)``: its result (submitted now unless it was), or its exception."""
        self.start([item])
        return self._started[self.key(item)].result()


def parallel_map(fn: Callable[[A], R], items: Iterable[A], workers: Workers, desc: str,
                 unit: str) -> list[R]:
    """``[fn(item) for item in items]`` on ``workers`` (each worker with one BLAS thread),
    under a tqdm bar that counts the items as they finish. ``fn`` and the items must be
    picklable (a module-level function or a partial of one) unless the workers are
    serial. The first item to fail raises its exception here (the others are cancelled)."""
    from tqdm import tqdm

    items = list(items)
    # a bar redrawn every 0.1 s fills a log file with thousands of lines
    bar = dict(desc=desc, unit=unit, total=len(items),
               mininterval=0.1 if sys.stderr.isatty() else 30.0)
    if workers.serial:
        return [fn(item) for item in tqdm(items, **bar)]
    with workers.pool() as pool:
        futures = [pool.submit(fn, item) for item in items]
        for done in tqdm(as_completed(futures), **bar):
            if done.exception() is not None:
                pool.shutdown(wait=True, cancel_futures=True)     # fail fast
                raise done.exception()
        return [f.result() for f in futures]

"""Work items of the harnesses in parallel processes, with a progress bar (ROS-free)."""
from __future__ import annotations

import sys
from typing import Callable, Iterable, TypeVar

A = TypeVar('A')
R = TypeVar('R')


def parallel_map(fn: Callable[[A], R], items: Iterable[A], jobs: int, desc: str,
                 unit: str) -> list[R]:
    """``[fn(item) for item in items]`` in ``jobs`` processes (1: in this one, in order),
    each process with one BLAS thread, under a tqdm bar. ``fn`` must be picklable (a
    module-level function or a partial of one) when ``jobs`` > 1."""
    from concurrent.futures import ProcessPoolExecutor

    from tqdm import tqdm

    from szn_planner.threads import one_blas_thread

    items = list(items)
    # a bar redrawn every 0.1 s fills a log file with thousands of lines
    bar = dict(desc=desc, unit=unit, total=len(items),
               mininterval=0.1 if sys.stderr.isatty() else 30.0)
    if jobs == 1:
        return [fn(item) for item in tqdm(items, **bar)]
    with ProcessPoolExecutor(jobs, initializer=one_blas_thread) as pool:
        return list(tqdm(pool.map(fn, items), **bar))

"""Thread limits for the planner's processes."""
from __future__ import annotations


def one_blas_thread() -> None:
    """One BLAS thread in this process: the planner's matrix products are tiny (one
    thread was measured 2x faster per product on this 2-core machine than two), and
    parallel benchmark workers or nodes must not oversubscribe the cores."""
    from threadpoolctl import threadpool_limits
    threadpool_limits(1)

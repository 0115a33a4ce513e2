"""ROS domains for the workspace tests: every graph a test starts gets a domain of its own.

Graphs of other tests or of a user on this host must never cross-talk with a test's graph
(0 stays the users'). Within one pytest process no domain is handed out twice until the
range is used up; a runner that starts several pytest processes at once gives each a
disjoint range in ``SZN_TEST_DOMAINS`` (``LOW-HIGH``, inclusive; default 100-199).
"""
from __future__ import annotations

import os
import random

DEFAULT_RANGE = (100, 199)
_used: set[int] = set()


def domain_range() -> tuple[int, int]:
    """The (low, high) domain range of this test process."""
    text = os.environ.get('SZN_TEST_DOMAINS', '')
    if not text:
        return DEFAULT_RANGE
    low, _, high = text.partition('-')
    return int(low), int(high)


def domain() -> int:
    """A ROS domain for one graph, not yet used by this process if any is left."""
    low, high = domain_range()
    free = [d for d in range(low, high + 1) if d not in _used]
    if not free:
        _used.clear()
        free = list(range(low, high + 1))
    d = random.choice(free)
    _used.add(d)
    return d

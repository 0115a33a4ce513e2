"""builtin_interfaces/Time conversions, exact to the nanosecond where it matters.

Stamps are compared and used as keys as integer nanoseconds (:func:`to_ns`); float
seconds (:func:`to_seconds`) are for arithmetic on durations. Float seconds since 1970
resolve only ~0.2 us, so a node that keeps float time stamps of absolute (wall-clock)
time measures them from an epoch near the first stamp (:class:`EpochSeconds`).
"""
from __future__ import annotations

from builtin_interfaces.msg import Time

NS = 1_000_000_000


def to_ns(stamp: Time) -> int:
    """A stamp as integer nanoseconds."""
    return stamp.sec * NS + stamp.nanosec


def to_seconds(stamp: Time) -> float:
    """A stamp as float seconds."""
    return stamp.sec + 1e-9 * stamp.nanosec


def from_ns(ns: int) -> Time:
    """Integer nanoseconds as a stamp."""
    ns = int(ns)
    return Time(sec=ns // NS, nanosec=ns % NS)


def from_seconds(t: float) -> Time:
    """Float seconds (>= 0) as a stamp, rounded to the nanosecond."""
    return from_ns(round(t * 1e9))


class EpochSeconds:
    """Stamps <-> float seconds from an epoch near the first stamp (exact to the ns).

    The epoch is the first stamp rounded down to a multiple of 2^16 s, so it does not
    depend on which topic spoke first."""

    _ROUND = 1 << 16

    def __init__(self) -> None:
        self._epoch: int | None = None      # whole seconds

    def seconds(self, t: Time) -> float:
        """Seconds of ``t`` since the epoch (set by the first call)."""
        if self._epoch is None:
            self._epoch = t.sec - t.sec % self._ROUND
        return (t.sec - self._epoch) + t.nanosec * 1e-9

    def time(self, s: float) -> Time:
        """The stamp ``s`` seconds after the epoch."""
        return from_ns((self._epoch or 0) * NS + round(s * 1e9))

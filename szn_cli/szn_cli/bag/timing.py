"""Playback timing, ROS-free: where on the wall clock a bag message is due."""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class PlaybackClock:
    """Maps bag time (log time, ns) to wall time (a monotonic clock, s) at a rate.

    ``bag_start_ns`` is played at ``wall_start_s``; a bag second lasts 1/rate wall
    seconds after it."""

    bag_start_ns: int
    wall_start_s: float
    rate: float = 1.0

    def __post_init__(self) -> None:
        if not self.rate > 0.0 or self.rate == float('inf'):
            raise ValueError(f'rate must be a positive finite number, got {self.rate}')

    def wall_time(self, bag_ns: int) -> float:
        """Wall time (s) at which the message logged at ``bag_ns`` is due."""
        return self.wall_start_s + (bag_ns - self.bag_start_ns) * 1e-9 / self.rate

    def bag_time(self, wall_s: float) -> int:
        """Bag time (ns) that is playing at wall time ``wall_s``."""
        return self.bag_start_ns + int(round((wall_s - self.wall_start_s) * self.rate * 1e9))

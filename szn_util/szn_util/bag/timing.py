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


class RateLimit:
    """Per-topic thinning of a recording: a message is kept when at least 1/Hz of log time
    has passed since the last one kept on its topic (topics without a rate: all kept). A
    clock that jumps back (a restarted simulation) starts the topic over."""

    def __init__(self, max_rates: dict[str, float]) -> None:
        for topic, hz in max_rates.items():
            if not hz > 0:
                raise ValueError(f'max rate of {topic} must be > 0 Hz, got {hz}')
        self.min_period_ns = {t: int(round(1e9 / hz)) for t, hz in max_rates.items()}
        self._last: dict[str, int] = {}
        self.dropped = 0

    def keep(self, topic: str, log_ns: int) -> bool:
        """Whether to write the message of ``topic`` logged at ``log_ns``."""
        period = self.min_period_ns.get(topic)
        if period is None:
            return True
        last = self._last.get(topic)
        if last is not None and 0 <= log_ns - last < period:
            self.dropped += 1
            return False
        self._last[topic] = log_ns
        return True

"""The rclpy side of `szn bag`: a recorder node that writes what it hears, serialized, to
a BagWriter, and a player node that republishes a bag with its recorded timing and QoS.

Both stop when a ``threading.Event`` is set (the CLI sets it on SIGINT/SIGTERM), so the
bag is always closed with its summary. The recorder stores the receive time as log time:
wall clock by default, or, with ``use_sim_time`` (rosbag2's ``--use-sim-time``), the time
of the latest /clock message, messages before the first /clock being dropped. The
player replays the log-time timeline, optionally publishing it on /clock.
"""
from __future__ import annotations

import threading
import time
from dataclasses import dataclass, field
from functools import partial
from typing import Callable, Iterable, Iterator

from builtin_interfaces.msg import Time
from rclpy.clock import Clock as RosClock, ClockType
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import (DurabilityPolicy, HistoryPolicy, LivelinessPolicy, QoSProfile,
                       ReliabilityPolicy)
from rosgraph_msgs.msg import Clock

from szn_util.bag import BagError
from szn_util.bag.definitions import (definition_mismatch, full_type_name, installed_type_hash,
                                      message_definition)
from szn_util.bag.mcap_io import BagReader
from szn_util.bag.mcap_writer import BagWriter
from szn_util.bag.qos import INFINITE_NS, QosRecord, playback_profile, request_for_offers
from szn_util.bag.timing import PlaybackClock, RateLimit
from szn_util.bag.types import message_class

RECORD_DEPTH = 100  # subscription queue per recorded topic [messages]
# Chunks are closed and written this often, so a recorder killed with SIGKILL loses at
# most this much (the rest is readable with --recover) [s].
FLUSH_PERIOD_S = 1.0
CLOCK_TOPIC = '/clock'


def qos_record(profile: QoSProfile) -> QosRecord:
    """A QosRecord of an rclpy profile (as the graph reports a publisher's offer)."""
    def ns(duration) -> int:
        return min(max(int(duration.nanoseconds), 0), INFINITE_NS)
    return QosRecord(
        history=HistoryPolicy(profile.history).name.lower(), depth=int(profile.depth),
        reliability=ReliabilityPolicy(profile.reliability).name.lower(),
        durability=DurabilityPolicy(profile.durability).name.lower(),
        deadline_ns=ns(profile.deadline), lifespan_ns=ns(profile.lifespan),
        liveliness=LivelinessPolicy(profile.liveliness).name.lower(),
        liveliness_lease_duration_ns=ns(profile.liveliness_lease_duration),
        avoid_ros_namespace_conventions=bool(profile.avoid_ros_namespace_conventions))


def rclpy_qos(record: QosRecord) -> QoSProfile:
    """A keep-last rclpy profile with the record's depth, reliability and durability."""
    return QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=max(int(record.depth), 1),
                      reliability=ReliabilityPolicy[record.reliability.upper()],
                      durability=DurabilityPolicy[record.durability.upper()])


def absolute(topic: str) -> str:
    """A topic name as the graph lists it (leading slash)."""
    return topic if topic.startswith('/') else '/' + topic


def is_hidden(topic: str) -> bool:
    """Hidden topics (a name component starting with '_') are not recorded by --all."""
    return any(part.startswith('_') for part in topic.split('/'))


class BagRecorder(Node):
    """Subscribes to topics as they appear in the graph and writes every message, as the
    CDR bytes DDS delivered, with its receive time (ns; wall clock, or the latest /clock
    with use_sim_time) as log time and the DDS source timestamp as publish time.

    The subscription QoS follows the publishers' offers (reliable / transient-local only
    when all offer it) so that it hears every publisher; the offers are stored as the
    channel's ``offered_qos_profiles``. A topic is subscribed once, when it first has a
    publisher; publishers that join later with an incompatible QoS are not heard.

    ``max_rates`` ({topic: Hz}) thins a fast topic (the robot's 500 Hz odometry): a
    message is written only when 1/Hz of log time has passed since the last one written
    on that topic."""

    def __init__(self, writer: BagWriter, topics: Iterable[str] = (), record_all: bool = False,
                 discovery_period_s: float = 0.5, use_sim_time: bool = False,
                 flush_period_s: float = FLUSH_PERIOD_S,
                 max_rates: dict[str, float] | None = None, **node_kwargs) -> None:
        super().__init__('szn_bag_recorder', start_parameter_services=False,
                         parameter_overrides=[Parameter('use_sim_time', value=use_sim_time)],
                         **node_kwargs)
        self.writer = writer
        self.use_sim_time = use_sim_time
        self.dropped = 0  # messages received before the first /clock (use_sim_time) [-]
        self.wanted = {absolute(t) for t in topics}
        self.record_all = record_all
        self.rate_limit = RateLimit({absolute(t): hz for t, hz in (max_rates or {}).items()})
        self.subscribed: dict[str, str] = {}  # topic -> type
        self.failure = ''    # why the bag stopped taking messages (a full disk); '' none
        self._warned: set[str] = set()
        # Steady clock: under use_sim_time a ROS-clock timer would wait for /clock.
        steady = RosClock(clock_type=ClockType.STEADY_TIME)
        self.create_timer(discovery_period_s, self.discover, clock=steady)
        self.create_timer(flush_period_s, lambda: self._write(writer.flush), clock=steady)
        self.discover()

    def _warn_once(self, key: str, text: str) -> None:
        if key not in self._warned:
            self._warned.add(key)
            self.get_logger().warning(text)

    def discover(self) -> None:
        """Subscribe to every wanted topic that now has a publisher."""
        for topic, types in self.get_topic_names_and_types():
            if topic in self.subscribed:
                continue
            if not (topic in self.wanted or (self.record_all and not is_hidden(topic))):
                continue
            if len(types) != 1:
                self._warn_once(topic, f'{topic} has several types {types}: not recorded')
                continue
            infos = self.get_publishers_info_by_topic(topic)
            if not infos:
                continue  # subscribers only, so far: the publishers' QoS decides ours
            try:
                cls = message_class(types[0])
                definition = message_definition(types[0])
            except BagError as exc:
                self._warn_once(topic, f'{topic} ({types[0]}) is not recorded: {exc}')
                continue
            offers = [qos_record(info.qos_profile) for info in infos]
            # the publishers' hash (version < 1: one that sent none), else the installed
            # type's: every channel carries one, as rosbag2 writes them
            type_hash = infos[0].topic_type_hash
            self.writer.add_topic(topic, types[0], definition, offers,
                                  type_hash=str(type_hash) if type_hash.version >= 1
                                  else installed_type_hash(types[0]))
            self.create_subscription(cls, topic, partial(self._on_message, topic),
                                     rclpy_qos(request_for_offers(offers, RECORD_DEPTH)),
                                     raw=True)
            self.subscribed[topic] = full_type_name(types[0])
            self.get_logger().info(f'recording {topic} ({types[0]})')

    def _on_message(self, topic: str, data: bytes, info: dict) -> None:
        if self.use_sim_time:
            received = self.get_clock().now().nanoseconds
            if received == 0:  # no /clock yet: the message has no time on the bag's clock
                self.dropped += 1
                self._warn_once('', 'use_sim_time: dropping messages until /clock arrives')
                return
        else:
            received = time.time_ns()
        if not self.rate_limit.keep(topic, received):
            return
        source = info.get('source_timestamp', 0) if isinstance(info, dict) else 0
        self._write(lambda: self.writer.write(topic, data, received, source or received))

    def _write(self, call) -> None:
        """A writer call; a bag that cannot take more (the writer has closed it at its
        last complete chunk) ends the recording: :func:`record` returns."""
        if self.failure:
            return
        try:
            call()
        except BagError as exc:
            self.failure = str(exc)

    def missing(self) -> list[str]:
        """Requested topics never subscribed (never seen with a publisher)."""
        return sorted(self.wanted - set(self.subscribed))


def record(recorder: BagRecorder, executor, stop: threading.Event,
           duration_s: float | None = None, on_tick: Callable[[], None] | None = None) -> None:
    """Spin the recorder until ``stop`` is set, the context shuts down, ``duration_s``
    (wall clock) has passed or the bag cannot take more (``recorder.failure``)."""
    end = None if duration_s is None else time.monotonic() + duration_s
    while not stop.is_set() and recorder.context.ok() and not recorder.failure:
        remaining = None if end is None else end - time.monotonic()
        if remaining is not None and remaining <= 0:
            break
        executor.spin_once(timeout_sec=0.1 if remaining is None else min(0.1, remaining))
        if on_tick is not None:
            on_tick()


@dataclass
class PlayOptions:
    """What `szn bag play` does with a bag."""

    rate: float = 1.0
    topics: list[str] | None = None  # None: all
    start_offset_s: float = 0.0  # skip this much bag time from the first message [s]
    loop: bool = False
    clock: bool = False  # publish /clock from the bag time
    clock_rate_hz: float = 40.0  # /clock rate [Hz] (wall time)
    # also publish /clock right before each message of these topics (rosbag2's
    # --clock-topics); None: every topic (--clock-topics-all)
    clock_topics: list[str] | None = field(default_factory=list)
    wait_for_subscribers_s: float = 0.0  # wait up to this long for every topic to be heard [s]
    delay_s: float = 0.0  # wall time between creating the publishers and the first message [s]


def _stamp(ns: int) -> Time:
    return Time(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)


class BagPlayer(Node):
    """Republishes a bag's serialized messages with their recorded timing (scaled by the
    rate) and each topic's recorded QoS; optionally publishes the bag time on /clock.

    /clock goes out as rosbag2's player sends it: at ``clock_rate_hz`` of wall time, plus
    right before each message of the ``clock_topics``. Every node with use_sim_time
    wakes for each /clock, so a clock before every 100 Hz mocap message made each node
    of a replay wake ~140 times a second, which a robot (no /clock at all) never does.
    """

    def __init__(self, reader: BagReader, options: PlayOptions, **node_kwargs) -> None:
        super().__init__('szn_bag_player', start_parameter_services=False, **node_kwargs)
        PlaybackClock(0, 0.0, options.rate)  # validates the rate
        self.reader, self.options = reader, options
        topics = {t.name: t for t in reader.summary.topics}
        selected = list(topics) if options.topics is None else [
            absolute(t) for t in options.topics]
        unknown = [t for t in selected if t not in topics]
        if unknown:
            raise BagError(f'{", ".join(unknown)} not in {reader.path}; it has: '
                           f'{", ".join(sorted(topics)) or "no topics"}')
        self.publishers_by_topic = {}
        self.skipped: dict[str, str] = {}  # topic -> why it is not played
        for name in selected:
            info = topics[name]
            try:
                if info.message_encoding != 'cdr':
                    raise BagError(f'{info.message_encoding!r}-encoded, not cdr')
                cls = message_class(info.type)
                # bytes recorded with another definition of the type decode as garbage
                why = definition_mismatch(info.type, info.definition) if info.definition \
                    else ''
                if why:
                    raise BagError(f'its {info.type} was recorded with another definition '
                                   f'than the installed one ({why}); migrate the bag: '
                                   'python tools/migrate_bag.py BAG')
            except BagError as exc:
                if options.topics is not None:  # asked for by name: refuse
                    raise BagError(f'cannot play {name}: {exc}') from None
                self.skipped[name] = str(exc)
                self.get_logger().warning(f'not playing {name}: {exc}')
                continue
            if info.qos_error:
                self.get_logger().warning(f'{name}: unreadable recorded QoS '
                                          f'({info.qos_error}); using the default')
            self.publishers_by_topic[name] = self.create_publisher(
                cls, name, rclpy_qos(playback_profile(info.offered_qos)))
        self.clock_publisher = self.create_publisher(
            Clock, CLOCK_TOPIC, QoSProfile(depth=1)) if options.clock else None
        self.start_ns = reader.summary.start_ns + int(round(options.start_offset_s * 1e9))
        self.published = 0
        self._last_clock_ns = -1
        self._clock_due = 0.0                   # wall time of the next rate tick [s]
        self._clock_triggers = None if options.clock_topics is None else {
            absolute(t) for t in options.clock_topics}

    def wait_for_subscribers(self, stop: threading.Event) -> bool:
        """Wait (up to options.wait_for_subscribers_s) until every topic has a subscriber."""
        end = time.monotonic() + self.options.wait_for_subscribers_s
        while not stop.is_set() and self.context.ok():
            if all(p.get_subscription_count() > 0 for p in self.publishers_by_topic.values()):
                return True
            if time.monotonic() >= end:
                return False
            time.sleep(0.02)
        return False

    def _publish_clock(self, bag_ns: int) -> None:
        if self.clock_publisher is not None and bag_ns > self._last_clock_ns:
            self._last_clock_ns = bag_ns
            self.clock_publisher.publish(Clock(clock=_stamp(bag_ns)))

    def _clock_tick(self, clock: PlaybackClock, now: float, bag_ns: int) -> float:
        """Publish /clock if a rate tick is due at wall time ``now`` (never past the next
        message, ``bag_ns``); the wall time of the next tick."""
        if self.clock_publisher is None:
            return float('inf')
        if now >= self._clock_due:
            self._publish_clock(min(clock.bag_time(now), bag_ns))
            period = 1.0 / self.options.clock_rate_hz
            # on the tick grid; after a stall, from now (no burst of late ticks)
            self._clock_due = max(self._clock_due + period, now + 0.5 * period)
        return self._clock_due

    def _sleep_until(self, clock: PlaybackClock, bag_ns: int, stop: threading.Event) -> bool:
        """Sleep until the message at ``bag_ns`` is due, publishing /clock at its rate
        meanwhile; False when stopped."""
        due = clock.wall_time(bag_ns)
        while True:
            if stop.is_set() or not self.context.ok():
                return False
            now = time.monotonic()
            if now >= due:
                self._clock_tick(clock, now, bag_ns)
                return True
            tick = self._clock_tick(clock, now, bag_ns)
            time.sleep(max(0.0, min(due, tick, now + 0.1) - now))

    def play(self, stop: threading.Event,
             progress: Callable[[int], None] | None = None) -> bool:
        """Publish the bag (again and again with loop); False when stopped early.

        ``progress`` is called with the bag time (ns) of every published message."""
        if self.options.delay_s > 0 and not _sleep(self.options.delay_s, stop):
            return False
        topics = list(self.publishers_by_topic)
        while True:
            clock = PlaybackClock(self.start_ns, time.monotonic(), self.options.rate)
            self._last_clock_ns, self._clock_due = -1, 0.0
            published_before = self.published
            for topic, data, log_ns, _ in self.reader.messages(topics, self.start_ns):
                if not self._sleep_until(clock, log_ns, stop):
                    return False
                if self._clock_triggers is None or topic in self._clock_triggers:
                    self._publish_clock(log_ns)
                self.publishers_by_topic[topic].publish(data)
                self.published += 1
                if progress is not None:
                    progress(log_ns)
            if not self.options.loop or stop.is_set() or self.published == published_before:
                return not stop.is_set()

    def wait_for_delivery(self, timeout_s: float = 2.0) -> bool:
        """Wait until every reliable subscriber has acknowledged what was published, at
        most ``timeout_s`` in all (rosbag2's --wait-for-all-acked): a player that exits at
        once loses the last messages still in flight. True when all were acknowledged."""
        from rclpy.duration import Duration
        end = time.monotonic() + timeout_s
        acked = True
        for publisher in self.publishers_by_topic.values():
            if publisher.qos_profile.reliability != ReliabilityPolicy.RELIABLE:
                continue
            left = max(0.0, end - time.monotonic())
            acked = publisher.wait_for_all_acked(Duration(seconds=left)) and acked
        return acked


def _sleep(seconds: float, stop: threading.Event) -> bool:
    return not stop.wait(seconds)


def decoded_messages(reader: BagReader, topics: Iterable[str] | None = None,
                     start_ns: int | None = None) -> Iterator[tuple[str, object, int]]:
    """(topic, rclpy message, log time ns) of a bag in log-time order, deserialized with
    the installed message classes (for plots, analyses and tests of replays)."""
    from rclpy.serialization import deserialize_message
    types = {t.name: t.type for t in reader.summary.topics}
    classes: dict[str, type] = {}
    for topic, data, log_ns, _ in reader.messages(topics, start_ns):
        if topic not in classes:
            classes[topic] = message_class(types[topic])
        yield topic, deserialize_message(data, classes[topic]), log_ns

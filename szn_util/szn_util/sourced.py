"""Subscriptions that know who published each message, and keep only the trusted one's.

rclpy (Jazzy 7.1) hands a callback the message and a MessageInfo of timestamps and
sequence numbers, but not ``rmw_message_info_t.publisher_gid``, the publisher that sent
it. A :class:`SourcedSubscription` is an rcl subscription like any other (``ros2 topic
info`` lists it) that the executor waits on as a Waitable; it takes each message with
``rcl_take_serialized_message`` (librcl, through ctypes), which fills in the publisher's
GID and sequence number, deserializes it, and asks its
:class:`~szn_util.source_guard.SourceGuard` whether that publisher is the paired one.
Trusted messages go to the callback; the others are counted and their publishers logged
once each (WARN) and listed by :meth:`note` for the node's status and ``/diagnostics``.

The graph (``get_publishers_info_by_topic``) is read again whenever a message comes from
a GID the guard does not know, and every ``GRAPH_PERIOD`` of wall time, so that a second
publisher is reported even before it sends anything, and a respawned trusted node is
paired again.

A message from a publisher the graph lists without its node yet (the few milliseconds
between DDS discovery and rmw's node information, when a node has just started) is held,
not dropped, and the graph read again every ``PENDING_RETRY`` of steady time until it
names the node: then the held messages are admitted or dropped as any other, in arrival
order; after ``PENDING_LIMIT`` still unnamed they are dropped and counted. A trusted
node's first message (a lockstep graph's first touchdown) is not lost to that race.

Every message is taken as soon as the wait set wakes: with a keep-all reliable history
(:data:`GUARDED_COMMAND`) a foreign publisher's messages queue beside the trusted one's
instead of overwriting it.
"""
from __future__ import annotations

import ctypes
import ctypes.util
import time
from collections import deque
from typing import Any, Callable, Iterable

from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rclpy.callback_groups import CallbackGroup
from rclpy.clock import Clock, ClockType
from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy
from rclpy.node import Node
from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.serialization import deserialize_message
from rclpy.type_support import check_is_valid_msg_type
from rclpy.waitable import NumberOfEntities, Waitable

from .interfaces import Topic
from .source_guard import Endpoint, GID_SIZE, qualified, SourceGuard, Verdict

GRAPH_PERIOD = 1.0      # [s] of wall time between graph reads without a new GID
PENDING_RETRY = 0.01    # [s] between graph reads while messages of an unnamed node wait
PENDING_LIMIT = 2.0     # [s] a message waits for the graph to name its publisher's node
PENDING_MAX = 1000      # messages held at most (the oldest go first) [-]
RCL_RET_OK = 0
RCL_RET_SUBSCRIPTION_TAKE_FAILED = 401
# Commands the receiver must not lose to other traffic: keep every sample until taken
# (reliable, keep all), so that a foreign publisher's commands queue beside the paired
# one's instead of evicting it from a depth-1 history. Offered QoS stays the table's.
GUARDED_COMMAND = QoSProfile(depth=1, history=HistoryPolicy.KEEP_ALL,
                             reliability=ReliabilityPolicy.RELIABLE)


class _Allocator(ctypes.Structure):
    _fields_ = [('allocate', ctypes.c_void_p), ('deallocate', ctypes.c_void_p),
                ('reallocate', ctypes.c_void_p), ('zero_allocate', ctypes.c_void_p),
                ('state', ctypes.c_void_p)]


class _Uint8Array(ctypes.Structure):            # rcutils_uint8_array_t
    _fields_ = [('buffer', ctypes.POINTER(ctypes.c_uint8)), ('buffer_length', ctypes.c_size_t),
                ('buffer_capacity', ctypes.c_size_t), ('allocator', _Allocator)]


class _Gid(ctypes.Structure):                   # rmw_gid_t (Jazzy: 16 bytes of data)
    _fields_ = [('implementation_identifier', ctypes.c_char_p),
                ('data', ctypes.c_uint8 * GID_SIZE)]


class _MessageInfo(ctypes.Structure):           # rmw_message_info_t
    _fields_ = [('source_timestamp', ctypes.c_int64), ('received_timestamp', ctypes.c_int64),
                ('publication_sequence_number', ctypes.c_uint64),
                ('reception_sequence_number', ctypes.c_uint64), ('publisher_gid', _Gid),
                ('from_intra_process', ctypes.c_bool)]


def _library(name: str) -> ctypes.CDLL:
    """The shared library rclpy already loaded (found by soname, else on the path)."""
    try:
        return ctypes.CDLL(f'lib{name}.so')
    except OSError:
        path = ctypes.util.find_library(name)
        if path is None:
            raise
        return ctypes.CDLL(path)


_RCL = _library('rcl')
_RCUTILS = _library('rcutils')
_RCL.rcl_take_serialized_message.restype = ctypes.c_int32
_RCL.rcl_take_serialized_message.argtypes = [ctypes.c_void_p, ctypes.POINTER(_Uint8Array),
                                             ctypes.POINTER(_MessageInfo), ctypes.c_void_p]
_RCUTILS.rcutils_get_default_allocator.restype = _Allocator
_RCUTILS.rcutils_uint8_array_init.restype = ctypes.c_int32
_RCUTILS.rcutils_uint8_array_init.argtypes = [ctypes.POINTER(_Uint8Array), ctypes.c_size_t,
                                              ctypes.POINTER(_Allocator)]
_RCUTILS.rcutils_uint8_array_fini.restype = ctypes.c_int32
_RCUTILS.rcutils_uint8_array_fini.argtypes = [ctypes.POINTER(_Uint8Array)]


def take_sourced(handle, msg_type: Any) -> tuple[Any, bytes, int] | None:
    """One message of the rcl subscription ``handle`` (an rclpy ``_rclpy.Subscription``)
    with its publisher's GID and publication sequence number; None when none is left."""
    buffer = _Uint8Array()
    allocator = _RCUTILS.rcutils_get_default_allocator()
    if _RCUTILS.rcutils_uint8_array_init(ctypes.byref(buffer), 0, ctypes.byref(allocator)):
        raise MemoryError('rcutils_uint8_array_init failed')
    try:
        info = _MessageInfo()
        with handle:
            ret = _RCL.rcl_take_serialized_message(handle.pointer, ctypes.byref(buffer),
                                                   ctypes.byref(info), None)
        if ret == RCL_RET_SUBSCRIPTION_TAKE_FAILED:
            return None
        if ret != RCL_RET_OK:
            raise RuntimeError(f'rcl_take_serialized_message failed ({ret})')
        data = ctypes.string_at(buffer.buffer, buffer.buffer_length)
    finally:
        _RCUTILS.rcutils_uint8_array_fini(ctypes.byref(buffer))
    return (deserialize_message(data, msg_type), bytes(info.publisher_gid.data),
            int(info.publication_sequence_number))


class SourcedSubscription(Waitable):
    """A subscription of ``topic`` whose callback gets only ``trusted_node``'s messages
    (see the module docstring). ``trusted_node`` is a node name, relative names resolved
    in ``node``'s namespace."""

    def __init__(self, node: Node, topic: Topic, callback: Callable[[Any], None],
                 trusted_node: str, qos: QoSProfile | None = None,
                 callback_group: CallbackGroup | None = None) -> None:
        super().__init__(callback_group or node.default_callback_group)
        self.node, self.topic, self.callback = node, topic, callback
        self.name = node.resolve_topic_name(topic.name)
        self.guard = SourceGuard(self.name, qualified(trusted_node, node.get_namespace()))
        check_is_valid_msg_type(topic.type)         # loads its type support
        with node.handle:
            self.handle = _rclpy.Subscription(node.handle, topic.type, topic.name,
                                              (qos or topic.qos).get_c_qos_profile())
        self._index: int | None = None
        self._ready = False
        self._graph_read = -float('inf')
        self._pending: deque[tuple[float, Any, bytes, int]] = deque(maxlen=PENDING_MAX)
        # steady time: under use_sim_time a lockstep clock stands still until the held
        # message (the first touchdown, say) is used
        self._retry = node.create_timer(PENDING_RETRY, self._release_pending,
                                        callback_group=self.callback_group,
                                        clock=Clock(clock_type=ClockType.STEADY_TIME))
        self._retry.cancel()
        node.add_waitable(self)
        self.read_graph()

    # -- the source check ----------------------------------------------------------------
    def read_graph(self) -> None:
        """Read the topic's publishers from the graph; log each new foreign one once."""
        self._graph_read = time.monotonic()
        endpoints = [Endpoint(bytes(e.endpoint_gid[:GID_SIZE]),
                              qualified(e.node_name, e.node_namespace))
                     for e in self.node.get_publishers_info_by_topic(self.name)]
        for p in self.guard.update(endpoints):
            paired = self.guard.paired
            self.node.get_logger().warn(
                f'{self.name}: a publisher other than {self.guard.trusted_node}: '
                f'{p.label()}; its messages are ignored'
                + (f' (paired with {paired.label()})' if paired else ''))

    def admit(self, gid: bytes, sequence: int) -> Verdict:
        """The guard's verdict on a message, the graph read again for an unknown GID."""
        known = self.guard.paired is not None and gid == self.guard.paired.gid
        # an unresolved publisher's messages wait for the retry timer's graph reads
        seen = gid in self.guard.foreign or gid in self.guard.unresolved
        if not known and (not seen or time.monotonic() - self._graph_read > GRAPH_PERIOD):
            self.read_graph()
        return self.guard.admit(gid, sequence)

    def _release_pending(self) -> None:
        """The retry timer: the held messages that the graph now shows trusted go to the
        callback."""
        for msg in self._drain_pending():
            self.callback(msg)

    def _drain_pending(self) -> list:
        """Read the graph again for the held messages; return the trusted ones in arrival
        order, drop the others and those that waited ``PENDING_LIMIT``."""
        self.read_graph()
        now = time.monotonic()
        kept: deque[tuple[float, Any, bytes, int]] = deque(maxlen=PENDING_MAX)
        trusted = []
        for held in self._pending:
            since, msg, gid, sequence = held
            verdict = self.guard.admit(gid, sequence)
            if verdict.pending and now - since < PENDING_LIMIT:
                kept.append(held)
            elif verdict.pending:
                self.guard.dropped += 1
            elif verdict.trusted:
                trusted.append(msg)
        self._pending = kept
        if not kept:
            self._retry.cancel()
        return trusted

    def note(self) -> str:
        """The foreign publishers and dropped messages, for a status message ('' none)."""
        if time.monotonic() - self._graph_read > GRAPH_PERIOD:
            self.read_graph()
        return self.guard.note()

    @property
    def foreign(self) -> bool:
        """Whether a publisher other than the paired one is in the graph now."""
        return bool(self.guard.foreign)

    # -- Waitable ------------------------------------------------------------------------
    def __enter__(self) -> None:
        self.handle.__enter__()

    def __exit__(self, t, v, tb) -> None:
        self.handle.__exit__(t, v, tb)

    def get_num_entities(self) -> NumberOfEntities:
        return NumberOfEntities(num_subs=1)

    def add_to_wait_set(self, wait_set) -> None:
        self._index = wait_set.add_subscription(self.handle)

    def is_ready(self, wait_set) -> bool:
        if self._index is not None and wait_set.is_ready('subscription', self._index):
            self._ready = True
        return self._ready

    def take_data(self) -> list:
        """Every message waiting, the trusted ones in arrival order."""
        self._ready = False
        # held messages first: a publisher's messages reach the guard in their order
        trusted = self._drain_pending() if self._pending else []
        while (taken := take_sourced(self.handle, self.topic.type)) is not None:
            msg, gid, sequence = taken
            verdict = self.admit(gid, sequence)
            if verdict.pending:
                self._pending.append((time.monotonic(), msg, gid, sequence))
                self._retry.reset()
            elif verdict.trusted:
                trusted.append(msg)
        return trusted

    async def execute(self, taken_data: list) -> None:
        for msg in taken_data or ():
            self.callback(msg)

    def destroy(self) -> None:
        """Remove from the node and free the rcl subscription."""
        self.node.remove_waitable(self)
        self.node.destroy_timer(self._retry)
        self.handle.destroy_when_not_in_use()


def sources_note(subscriptions: Iterable[SourcedSubscription]) -> str:
    """The notes of ``subscriptions`` in one line ('' when no topic has one)."""
    return '; '.join(n for n in (s.note() for s in subscriptions) if n)


def sources_diagnostics(name: str, note: str, stamp: Time) -> DiagnosticArray:
    """A one-entry ``/diagnostics`` message named ``name``: WARN with ``note`` (from
    :func:`sources_note`), OK 'trusted sources only' without."""
    level = DiagnosticStatus.WARN if note else DiagnosticStatus.OK
    entry = DiagnosticStatus(level=level, name=name, message=note or 'trusted sources only',
                             values=[KeyValue(key='foreign publishers', value=note or 'none')])
    out = DiagnosticArray(status=[entry])
    out.header.stamp = stamp
    return out

"""Which publisher of a topic a node trusts (ROS-free): the source check of the graph.

Without SROS2 (the Fast DDS of the ROS wheels is built without its security plugins: the
README's reliability section) any process on the ROS domain may publish on any topic. A
node that acts on a topic (the low level on StepCommands, the planner on predictions and
touchdowns, the launcher on odometry and the low level's status) therefore pairs with
one publisher, named by the node that must own it, and drops the messages of every other
publisher, reporting each one once.

A publisher is known by its endpoint GID (16 bytes, what the DDS graph lists for each
endpoint and what every message's ``rmw_message_info_t.publisher_gid`` names). Pairing:
the publisher whose node has the trusted fully qualified name; once paired, the guard
stays with that GID while it is in the graph, so a second node that takes the same name
later (an impostor, or a node started twice) does not take over; when the paired
publisher leaves the graph (the trusted node exited and was respawned) the guard pairs
again. Two publishers with the trusted name and none paired yet is ambiguous: neither is
trusted until one leaves. Within the paired publisher, DDS sequence numbers only grow:
a gap is counted (messages the reader lost), a number that does not grow is dropped.

A publisher the graph lists before it knows its node (rmw has the DDS endpoint but not
yet the ``ros_discovery_info`` message that names its node: ``_NODE_NAME_UNKNOWN_``, for
a few milliseconds after a node starts) is *unresolved*: neither paired nor reported, and
its messages are pending (:attr:`Verdict.pending`), for the caller to hold and ask again
once the graph names the node, instead of dropping a trusted node's first messages.

What this cannot do: a process that names its node like the trusted one before the
trusted node publishes is paired instead of it, and a forger on the network that writes
raw RTPS with the trusted writer's GUID is not detectable at this level; both need
authenticated participants (SROS2).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Iterable

GID_SIZE = 16           # bytes of an rmw_gid_t's data in Jazzy [-]
UNKNOWN_NODE = '_NODE_NAME_UNKNOWN_'    # rmw's node name of an endpoint not yet resolved


@dataclass(frozen=True)
class Endpoint:
    """One publisher of a topic, as the ROS graph lists it."""

    gid: bytes          # the endpoint GID (GID_SIZE bytes)
    node: str           # the fully qualified name of the node that owns it, e.g. '/szn_mpc'

    @property
    def unresolved(self) -> bool:
        """Whether the graph does not know this publisher's node yet."""
        return self.node.rsplit('/', 1)[-1] == UNKNOWN_NODE

    def label(self) -> str:
        """``node (gid 01.0f.2a.…)`` for logs and status messages."""
        return f'{self.node} (gid {gid_text(self.gid)})'


def gid_text(gid: bytes) -> str:
    """A GID as dotted hex, without trailing zero bytes."""
    return '.'.join(f'{b:02x}' for b in gid.rstrip(b'\0') or gid[:1])


def qualified(name: str, namespace: str) -> str:
    """The fully qualified name of the node ``name`` seen from ``namespace``: an absolute
    name (starting with '/') as it is, a relative one inside ``namespace``."""
    if name.startswith('/'):
        return name
    return f"{namespace.rstrip('/')}/{name}"


@dataclass(frozen=True)
class Verdict:
    """What the guard says about one message."""

    trusted: bool
    reason: str = ''        # why not ('' when trusted)
    lost: int = 0           # messages of the paired publisher missed before this one [-]
    pending: bool = False   # from a publisher whose node the graph does not name yet


@dataclass
class SourceGuard:
    """Pairs a topic with the publisher of one trusted node (see the module docstring)."""

    topic: str
    trusted_node: str                   # fully qualified, e.g. '/robot1/szn_mpc'
    paired: Endpoint | None = None
    foreign: dict[bytes, Endpoint] = field(default_factory=dict)   # in the graph now
    unresolved: dict[bytes, Endpoint] = field(default_factory=dict)   # node not known yet
    reported: set[bytes] = field(default_factory=set)   # foreign GIDs already reported
    dropped: int = 0                    # messages not from the paired publisher [-]
    lost: int = 0                       # paired messages missed (sequence gaps) [-]
    _last_sequence: int | None = None

    def update(self, publishers: Iterable[Endpoint]) -> list[Endpoint]:
        """The topic's publishers now (the ROS graph); returns the foreign publishers not
        reported before, each once in the guard's life."""
        publishers = list(publishers)
        gids = {p.gid for p in publishers}
        self.unresolved = {p.gid: p for p in publishers if p.unresolved}
        publishers = [p for p in publishers if not p.unresolved]
        if self.paired is not None and self.paired.gid not in gids:
            self.paired, self._last_sequence = None, None      # the trusted node left
        named = [p for p in publishers if p.node == self.trusted_node]
        if self.paired is None and len(named) == 1:
            self.paired = named[0]
        self.foreign = {p.gid: p for p in publishers
                        if self.paired is None or p.gid != self.paired.gid}
        new = [p for p in self.foreign.values() if p.gid not in self.reported]
        self.reported.update(p.gid for p in new)
        return new

    def admit(self, gid: bytes, sequence: int) -> Verdict:
        """Whether a message from ``gid`` with DDS publication sequence number
        ``sequence`` (0: unknown) is to be used; pending while its publisher is
        unresolved (neither used nor counted as dropped)."""
        if gid in self.unresolved:
            return Verdict(False, f'from {gid_text(gid)}, whose node the graph does not '
                                  'name yet', pending=True)
        if self.paired is None or gid != self.paired.gid:
            self.dropped += 1
            who = self.foreign.get(gid)
            if self.paired is None:
                reason = f'not paired with {self.trusted_node} yet'
            else:
                reason = f'not from {self.paired.label()}'
            return Verdict(False, f'{reason}: from {who.label() if who else gid_text(gid)}')
        lost = 0
        if sequence and self._last_sequence is not None:
            if sequence <= self._last_sequence:
                self.dropped += 1
                return Verdict(False, f'sequence number {sequence} after '
                                      f'{self._last_sequence}: not new')
            lost = sequence - self._last_sequence - 1
        if sequence:
            self._last_sequence = sequence
        self.lost += lost
        return Verdict(True, lost=lost)

    def note(self) -> str:
        """One line for a status message: the foreign publishers in the graph now and the
        messages dropped ('' when there is nothing to say)."""
        if not self.foreign and not self.dropped:
            return ''
        who = (f'paired with {self.paired.label()}' if self.paired is not None
               else f'no publisher of {self.trusted_node}')
        others = ', '.join(sorted(p.node for p in self.foreign.values()))
        text = f'{self.topic}: {who}'
        if others:
            text += f'; ignoring {len(self.foreign)} other publisher(s): {others}'
        if self.dropped:
            # no count: the note must not change with every dropped message (the status
            # is published when its text changes)
            text += '; messages from others dropped'
        return text

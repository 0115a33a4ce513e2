"""QoS profiles in a bag's channel metadata (``offered_qos_profiles``), ROS-free.

rosbag2 stores, per topic, the QoS profiles its publishers offered, as a YAML list. Since
metadata version 9 (Jazzy) policies are written as their rmw names ("reliable"); before
that as the rmw enum integers. A reader of an MCAP file learns the version from the
file's ``rosbag2`` metadata record (``szn_util.bag.rosbag2_record``) and, without one,
assumes the integer form. Our bags carry a version 9 record, so we write names, as Jazzy's
`ros2 bag record` does, and read both forms.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import yaml

# rmw enum values (rmw/types.h): index = the integer rosbag2 wrote before version 9,
# name = what it writes since (rmw_qos_*_policy_to_str; 'unknown' for UNKNOWN).
HISTORY = ('system_default', 'keep_last', 'keep_all', 'unknown')
RELIABILITY = ('system_default', 'reliable', 'best_effort', 'unknown', 'best_available')
DURABILITY = ('system_default', 'transient_local', 'volatile', 'unknown', 'best_available')
LIVELINESS = ('system_default', 'automatic', 'manual_by_node', 'manual_by_topic', 'unknown',
              'best_available')
# RMW_DURATION_INFINITE as rosbag2 writes it: {sec: 9223372036, nsec: 854775807}.
INFINITE_NS = 2**63 - 1
DEFAULT_DEPTH = 10  # rosbag2's default queue depth for a recorded publisher


@dataclass(frozen=True)
class QosRecord:
    """One offered QoS profile, with policies by their lower-case rmw names."""

    history: str = 'keep_last'
    depth: int = DEFAULT_DEPTH
    reliability: str = 'reliable'
    durability: str = 'volatile'
    deadline_ns: int = INFINITE_NS
    lifespan_ns: int = INFINITE_NS
    liveliness: str = 'automatic'
    liveliness_lease_duration_ns: int = INFINITE_NS
    avoid_ros_namespace_conventions: bool = False


def _duration(ns: int) -> dict[str, int]:
    return {'sec': ns // 1_000_000_000, 'nsec': ns % 1_000_000_000}


def profile_items(profiles: list[QosRecord]) -> list[dict]:
    """The profiles as rosbag2 (metadata version 9) serializes them: one mapping each,
    policies by name, durations as ``{sec, nsec}``; what a version 9 ``rosbag2`` record
    holds as a topic's ``offered_qos_profiles``."""
    return [{
        'history': p.history,
        'depth': int(p.depth),
        'reliability': p.reliability,
        'durability': p.durability,
        'deadline': _duration(p.deadline_ns),
        'lifespan': _duration(p.lifespan_ns),
        'liveliness': p.liveliness,
        'liveliness_lease_duration': _duration(p.liveliness_lease_duration_ns),
        'avoid_ros_namespace_conventions': bool(p.avoid_ros_namespace_conventions),
    } for p in profiles]


def encode_profiles(profiles: list[QosRecord]) -> str:
    """The YAML text rosbag2 (Jazzy) stores as a channel's ``offered_qos_profiles``.

    No profiles is ``[]``, an empty YAML list, not an empty string: a reader that parses
    the text as a list of profiles gets an empty one either way."""
    return yaml.safe_dump(profile_items(profiles), sort_keys=False)


def profiles_form(text: str) -> str:
    """'names' (version 9) or 'integers' (before) for the policies in an
    ``offered_qos_profiles`` text, '' when it holds no profile (or is not one)."""
    try:
        items = yaml.safe_load(text) if text.strip() else None
    except yaml.YAMLError:
        return ''
    if not (isinstance(items, list) and items and isinstance(items[0], dict)):
        return ''
    history = items[0].get('history')
    return 'integers' if isinstance(history, int) and not isinstance(history, bool) \
        else 'names'


def _policy(value: object, names: tuple[str, ...]) -> str:
    if isinstance(value, bool):
        raise ValueError(f'policy {value!r}')
    if isinstance(value, int):
        return names[value]
    text = str(value).strip().lower()
    if text not in names:
        raise ValueError(f'policy {value!r}')
    return text


def _ns(value: object) -> int:
    if not isinstance(value, dict):
        raise ValueError(f'duration {value!r}')
    ns = int(value.get('sec', 0)) * 1_000_000_000 + int(value.get('nsec', 0))
    return min(ns, INFINITE_NS)


def decode_profiles(text: str) -> list[QosRecord]:
    """Parse ``offered_qos_profiles`` (either form); ValueError when it is not one."""
    if not text.strip():
        return []
    try:
        items = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise ValueError(f'not YAML: {exc}') from None
    return profiles_from_items(items)


def profiles_from_items(items: object) -> list[QosRecord]:
    """QosRecords of a parsed YAML list of profiles (either form); ValueError otherwise."""
    if not isinstance(items, list):
        raise ValueError('not a list of profiles')
    profiles = []
    for item in items:
        if not isinstance(item, dict):
            raise ValueError(f'profile {item!r} is not a mapping')
        try:
            profiles.append(QosRecord(
                history=_policy(item.get('history', 1), HISTORY),
                depth=int(item.get('depth', DEFAULT_DEPTH)),
                reliability=_policy(item.get('reliability', 1), RELIABILITY),
                durability=_policy(item.get('durability', 2), DURABILITY),
                deadline_ns=_ns(item.get('deadline', _duration(INFINITE_NS))),
                lifespan_ns=_ns(item.get('lifespan', _duration(INFINITE_NS))),
                liveliness=_policy(item.get('liveliness', 1), LIVELINESS),
                liveliness_lease_duration_ns=_ns(
                    item.get('liveliness_lease_duration', _duration(INFINITE_NS))),
                avoid_ros_namespace_conventions=bool(
                    item.get('avoid_ros_namespace_conventions', False)),
            ))
        except (IndexError, TypeError, ValueError) as exc:
            raise ValueError(f'bad profile {item!r}: {exc}') from None
    return profiles


def request_for_offers(offers: list[QosRecord], depth: int) -> QosRecord:
    """The subscription QoS that hears every publisher (rosbag2's rule): reliable only if
    all offer reliable, transient-local only if all offer it."""
    reliable = bool(offers) and all(p.reliability == 'reliable' for p in offers)
    latched = bool(offers) and all(p.durability == 'transient_local' for p in offers)
    return QosRecord(history='keep_last', depth=depth,
                     reliability='reliable' if reliable else 'best_effort',
                     durability='transient_local' if latched else 'volatile')


def playback_profile(recorded: list[QosRecord]) -> QosRecord:
    """The QoS a player offers for a topic: the recorded one when the publishers agreed on
    the policies that decide compatibility, else rosbag2's default (reliable, volatile).

    History is not visible in the graph (it is often recorded as unknown, depth 0), so a
    keep-last queue of the recorded depth, or DEFAULT_DEPTH, is offered."""
    if not recorded:
        return QosRecord()
    first = recorded[0]
    key = (first.reliability, first.durability, first.deadline_ns, first.liveliness,
           first.liveliness_lease_duration_ns)
    if any((p.reliability, p.durability, p.deadline_ns, p.liveliness,
            p.liveliness_lease_duration_ns) != key for p in recorded[1:]):
        return QosRecord()
    usable = {'reliable', 'best_effort'}
    return replace(
        first, history='keep_last',
        depth=first.depth if first.depth > 0 else DEFAULT_DEPTH,
        reliability=first.reliability if first.reliability in usable else 'reliable',
        durability=first.durability if first.durability in {'volatile', 'transient_local'}
        else 'volatile')

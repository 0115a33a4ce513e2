"""The ``rosbag2`` metadata record of an MCAP bag, as ROS 2 Jazzy's rosbag2 writes and
reads it, ROS-free.

When it closes a file, Jazzy's MCAP storage plugin (rosbag2_storage_mcap 0.26) writes a
Metadata record named ``rosbag2`` whose key ``serialized_metadata`` holds the bag's
BagMetadata as YAML: the mapping metadata.yaml holds under
``rosbag2_bagfile_information``, without that key (MetadataIo::serialize_metadata). `ros2
bag info FILE.mcap` and `ros2 bag play FILE.mcap` open a single file through that plugin
when no metadata.yaml is next to it; the record tells them the metadata version, which
decides how the channels' ``offered_qos_profiles`` are parsed (9: policies by name).

Jazzy's decoder (``convert<BagMetadata>`` in rosbag2_storage/yaml.hpp) reads every field
listed below by name and fails on a missing one (those of a newer version than the
record's are skipped); fields it does not know are ignored. Version 9 stores a topic's
``offered_qos_profiles`` as a YAML list, earlier versions as the text of one.
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field

import yaml

from szn_util.bag.qos import QosRecord, decode_profiles, profile_items, profiles_from_items

RECORD_NAME = 'rosbag2'
RECORD_KEY = 'serialized_metadata'
METADATA_VERSION = 9  # BagMetadata::version of Jazzy's rosbag2_storage
STORAGE_ID = 'mcap'
SERIALIZATION_FORMAT = 'cdr'
# The fields Jazzy's decoder reads, at each level, with the metadata version that
# introduced each (a record of an older version may lack the newer ones).
BAG_FIELDS = {'version': 1, 'storage_identifier': 1, 'duration': 1, 'starting_time': 1,
              'message_count': 1, 'topics_with_message_count': 1, 'relative_file_paths': 1,
              'compression_format': 3, 'compression_mode': 3, 'files': 5, 'custom_data': 6,
              'ros_distro': 8}
TOPIC_FIELDS = {'name': 1, 'type': 1, 'serialization_format': 1, 'offered_qos_profiles': 4,
                'type_description_hash': 7}
FILE_FIELDS = {'path': 1, 'starting_time': 1, 'duration': 1, 'message_count': 1}


@dataclass(frozen=True)
class RecordTopic:
    """One entry of ``topics_with_message_count``."""

    name: str
    type: str
    message_count: int
    type_hash: str = ''  # type_description_hash (RIHS01_...), '' when unknown
    offered_qos: tuple[QosRecord, ...] = ()
    serialization_format: str = SERIALIZATION_FORMAT


@dataclass(frozen=True)
class Rosbag2Record:
    """The parts of a ``rosbag2`` record that `ros2 bag info` shows, and the version."""

    version: int
    storage_identifier: str
    start_ns: int
    duration_ns: int
    message_count: int
    topics: tuple[RecordTopic, ...]
    relative_file_paths: tuple[str, ...] = ()
    compression_format: str = ''
    compression_mode: str = ''
    ros_distro: str = ''
    custom_data: dict[str, str] = field(default_factory=dict)


def _ns(value: int) -> dict[str, int]:
    return {'nanoseconds': int(value)}


def _since_epoch(value: int) -> dict[str, int]:
    return {'nanoseconds_since_epoch': int(value)}


def serialize_record(file_name: str, topics: list[RecordTopic], start_ns: int,
                     end_ns: int, ros_distro: str | None = None) -> str:
    """The ``serialized_metadata`` text of a one-file bag named ``file_name`` holding the
    messages counted in ``topics``, logged from ``start_ns`` to ``end_ns``.

    Times are the first and last log times, so the duration is end - start, as rosbag2's
    writer computes it; an empty bag starts at 0 with duration 0. ``ros_distro`` defaults
    to $ROS_DISTRO, where rosbag2 takes it from. Compression is empty: MCAP chunk
    compression is inside the storage file (a non-empty format would make rosbag2
    decompress the whole file or every message first)."""
    total = sum(t.message_count for t in topics)
    start = int(start_ns) if total else 0
    duration = max(int(end_ns) - int(start_ns), 0) if total else 0
    info = {
        'version': METADATA_VERSION,
        'storage_identifier': STORAGE_ID,
        'duration': _ns(duration),
        'starting_time': _since_epoch(start),
        'message_count': total,
        'topics_with_message_count': [{
            'topic_metadata': {
                'name': t.name,
                'type': t.type,
                'serialization_format': t.serialization_format,
                'offered_qos_profiles': profile_items(list(t.offered_qos)),
                'type_description_hash': t.type_hash,
            },
            'message_count': int(t.message_count),
        } for t in topics],
        'compression_format': '',
        'compression_mode': '',
        'relative_file_paths': [file_name],
        'files': [{'path': file_name, 'starting_time': _since_epoch(start),
                   'duration': _ns(duration), 'message_count': total}],
        'custom_data': {},
        'ros_distro': os.environ.get('ROS_DISTRO', '') if ros_distro is None else ros_distro,
    }
    return yaml.safe_dump(info, sort_keys=False)


def _required(node: object, fields: dict[str, int], version: int, where: str) -> dict:
    if not isinstance(node, dict):
        raise ValueError(f'{where} is not a mapping')
    missing = [k for k, since in fields.items() if since <= version and k not in node]
    if missing:
        raise ValueError(f'{where} lacks {", ".join(missing)}')
    return node


def _count(value: object, where: str) -> int:
    """A non-negative integer, as the decoder's ``as<uint64_t>`` wants."""
    if isinstance(value, bool) or not isinstance(value, int) or value < 0:
        raise ValueError(f'{where} is {value!r}, not a count')
    return value


def _time(node: object, key: str, where: str) -> int:
    if not isinstance(node, dict) or key not in node:
        raise ValueError(f'{where} lacks {key}')
    return _count(node[key], f'{where}.{key}')


def parse_record(text: str) -> Rosbag2Record:
    """Parse a ``serialized_metadata`` text as Jazzy's decoder would; ValueError saying
    what it lacks or what is malformed (what would make `ros2 bag info` fail)."""
    try:
        node = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise ValueError(f'not YAML: {exc}') from None
    if not isinstance(node, dict) or 'version' not in node:
        raise ValueError('not a BagMetadata mapping (no version)')
    version = node['version']
    if isinstance(version, bool) or not isinstance(version, int):
        raise ValueError(f'version is {version!r}')
    _required(node, BAG_FIELDS, version, 'the record')
    topics = []
    entries = node['topics_with_message_count']
    if not isinstance(entries, list):
        raise ValueError('topics_with_message_count is not a list')
    for i, entry in enumerate(entries):
        where = f'topic {i + 1}'
        _required(entry, {'topic_metadata': 1, 'message_count': 1}, version, where)
        meta = _required(entry['topic_metadata'], TOPIC_FIELDS, version, where)
        qos = meta.get('offered_qos_profiles', [])
        try:
            profiles = profiles_from_items(qos) if version >= 9 else \
                decode_profiles(str(qos or ''))
        except ValueError as exc:
            raise ValueError(f'{where} ({meta["name"]}): offered_qos_profiles: {exc}') from None
        topics.append(RecordTopic(
            name=str(meta['name']), type=str(meta['type']),
            message_count=_count(entry['message_count'], f'{where} message_count'),
            type_hash=str(meta.get('type_description_hash') or ''),
            offered_qos=tuple(profiles),
            serialization_format=str(meta['serialization_format'])))
    paths = node['relative_file_paths']
    if not isinstance(paths, list):
        raise ValueError('relative_file_paths is not a list')
    for i, entry in enumerate(node.get('files') or []):
        _required(entry, FILE_FIELDS, version, f'file {i + 1}')
    custom = node.get('custom_data') or {}
    if not isinstance(custom, dict):
        raise ValueError('custom_data is not a mapping')
    return Rosbag2Record(
        version=version, storage_identifier=str(node['storage_identifier']),
        start_ns=_time(node['starting_time'], 'nanoseconds_since_epoch', 'starting_time'),
        duration_ns=_time(node['duration'], 'nanoseconds', 'duration'),
        message_count=_count(node['message_count'], 'message_count'),
        topics=tuple(topics), relative_file_paths=tuple(str(p) for p in paths),
        compression_format=str(node.get('compression_format') or ''),
        compression_mode=str(node.get('compression_mode') or ''),
        ros_distro=str(node.get('ros_distro') or ''),
        custom_data={str(k): str(v) for k, v in custom.items()})

"""The text `szn bag info` prints, modelled on `ros2 bag info`, and its JSON form."""
from __future__ import annotations

from dataclasses import asdict
from datetime import datetime, timezone

from szn_util.bag.mcap_io import BagSummary


def human_size(size: int) -> str:
    """Bytes as B / KiB / MiB / GiB."""
    value = float(size)
    for unit in ('B', 'KiB', 'MiB', 'GiB'):
        if value < 1024 or unit == 'GiB':
            return f'{value:.0f} {unit}' if unit == 'B' else f'{value:.1f} {unit}'
        value /= 1024
    return f'{size} B'


def format_time(ns: int) -> str:
    """A log time as UTC date and time, with the seconds since the epoch."""
    stamp = datetime.fromtimestamp(ns / 1e9, tz=timezone.utc)
    return f'{stamp:%b %d %Y %H:%M:%S}.{ns % 1_000_000_000 // 1_000_000:03d} UTC ' \
           f'({ns // 1_000_000_000}.{ns % 1_000_000_000:09d})'


def format_summary(s: BagSummary) -> str:
    """The human-readable summary of a bag."""
    lines = [
        f'Files:             {s.path}',
        f'Bag size:          {human_size(s.size_bytes)}',
        'Storage id:        mcap',
        f'ROS Distro:        {s.rosbag2.ros_distro if s.rosbag2 else "(unknown)"}',
        f'Profile:           {s.profile or "(none)"}',
        f'Duration:          {s.duration_ns / 1e9:.3f}s',
    ]
    if s.message_count:
        lines += [f'Start:             {format_time(s.start_ns)}',
                  f'End:               {format_time(s.end_ns)}']
    lines.append(f'Messages:          {s.message_count}')
    width_name = max((len(t.name) for t in s.topics), default=0)
    width_type = max((len(t.type) for t in s.topics), default=0)
    width_count = max((len(str(t.count)) for t in s.topics), default=0)
    prefix = 'Topic information: '
    for i, t in enumerate(sorted(s.topics, key=lambda t: t.name)):
        lines.append(f'{prefix if i == 0 else " " * len(prefix)}Topic: {t.name:<{width_name}} | '
                     f'Type: {t.type:<{width_type}} | Count: {t.count:>{width_count}} | '
                     f'Serialization Format: {t.message_encoding}')
    if not s.topics:
        lines.append(f'{prefix}(no topics)')
    lines.append(f'rosbag2 metadata:  {record_line(s)}')
    return '\n'.join(lines)


def record_line(s: BagSummary) -> str:
    """What the bag's ``rosbag2`` record says, or why it has none, in one line."""
    if s.rosbag2 is None:
        return s.rosbag2_problem or 'none'
    r = s.rosbag2
    hashed = sum(1 for t in r.topics if t.type_hash)
    head = (f'version {r.version}, {len(r.topics)} topics ({hashed} with type hash), '
            f'{r.message_count} messages')
    return f'{head}; disagrees: {s.rosbag2_problem}' if s.rosbag2_problem else \
        f'{head}; agrees with the summary'


def summary_dict(s: BagSummary) -> dict:
    """The summary as plain JSON-serializable data."""
    return {
        'path': str(s.path), 'size_bytes': s.size_bytes, 'profile': s.profile,
        'library': s.library, 'message_count': s.message_count, 'start_ns': s.start_ns,
        'end_ns': s.end_ns, 'duration_ns': s.duration_ns,
        'topics': [{
            'name': t.name, 'type': t.type, 'count': t.count,
            'message_encoding': t.message_encoding, 'schema_encoding': t.schema_encoding,
            'offered_qos_profiles': [asdict(q) for q in t.offered_qos],
            'type_hash': t.type_hash,
        } for t in s.topics],
        'rosbag2': None if s.rosbag2 is None else asdict(s.rosbag2),
        'rosbag2_problem': s.rosbag2_problem,
    }

"""Reading MCAP files in the layout of ROS 2 Jazzy's rosbag2 (profile ``ros2``,
``ros2msg`` schemas, ``cdr`` messages, ``offered_qos_profiles`` and ``topic_type_hash``
channel metadata, the ``rosbag2`` metadata record), ROS-free; damaged files are refused
with the reason or recovered up to the damage. Writing: ``szn_util.bag.mcap_writer``.

Message payloads stay serialized bytes end to end: the player publishes the bytes the
recorder stored, so nothing from a bag is ever executed.
"""
from __future__ import annotations

import struct
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO, Iterable, Iterator

from mcap.exceptions import McapError
from mcap.reader import NonSeekingReader, SeekingReader
from mcap.records import Chunk
from mcap.stream_reader import StreamReader, breakup_chunk
from zstandard import ZstdError

from szn_util.bag import BagError
from szn_util.bag.qos import QosRecord, decode_profiles, profiles_form
from szn_util.bag.rosbag2_record import (METADATA_VERSION, RECORD_KEY, RECORD_NAME,
                                         Rosbag2Record, STORAGE_ID, parse_record)

# What a damaged file makes the mcap library (or its decompressors) raise.
READ_ERRORS = (McapError, ZstdError, struct.error, EOFError, ValueError, KeyError, OSError,
               RuntimeError)


@dataclass
class TopicInfo:
    """One recorded topic (an MCAP channel)."""

    name: str
    type: str
    count: int
    message_encoding: str
    schema_encoding: str
    definition: str
    offered_qos: list[QosRecord] = field(default_factory=list)
    qos_error: str = ''  # why offered_qos could not be parsed, if it could not
    type_hash: str = ''  # the channel's topic_type_hash (RIHS01_...), '' when it has none
    qos_form: str = ''  # 'names' or 'integers' (qos.profiles_form), '' without profiles


@dataclass
class BagSummary:
    """What `szn bag info` prints."""

    path: Path
    size_bytes: int
    profile: str
    library: str
    message_count: int
    start_ns: int
    end_ns: int
    topics: list[TopicInfo]
    rosbag2: Rosbag2Record | None = None  # the file's rosbag2 metadata record
    rosbag2_problem: str = ''  # why there is none, or how it disagrees with the summary

    @property
    def duration_ns(self) -> int:
        """Time between the first and the last message's log time."""
        return self.end_ns - self.start_ns if self.message_count else 0


class BagReader:
    """An MCAP bag opened for reading. Every failure is a BagError that says what is
    wrong with the file (missing, not MCAP, truncated, corrupt).

    A complete file without a summary section (a bag the writer ended early, on a full
    disk) is read by scanning it (``scanned``), as MCAP readers do. A file whose summary
    is unreadable or missing because the file is cut short (a recorder killed before it
    could close) is an error unless ``recover``: then the file is read linearly up to the
    first damaged record and ``damage`` says what stopped the scan. Scanned and recovered
    files give their messages in file order (the recorder's receive order)."""

    def __init__(self, path: str | Path, recover: bool = False) -> None:
        self.path = Path(path)
        self.damage = ''
        self.scanned = False      # read by scanning: no summary section
        if not self.path.is_file():
            raise BagError(f'{self.path}: no such file')
        self._stream: IO[bytes] = open(self.path, 'rb')
        try:
            self._reader = SeekingReader(self._stream, validate_crcs=True)
            self.header = self._reader.get_header()
        except READ_ERRORS as exc:
            self._stream.close()
            raise BagError(f'{self.path} is not a readable MCAP file ({describe(exc)}): it is '
                           'truncated or corrupt') from None
        try:
            summary = self._reader.get_summary()
            problem = '' if summary is not None and summary.statistics is not None else \
                'it has no summary section (statistics and index)'
        except READ_ERRORS as exc:
            summary, problem = None, f'its summary is unreadable ({describe(exc)})'
        if summary is None and not problem.startswith('its summary') and self._scan(''):
            return                # complete to its footer: no damage, nothing recovered
        if problem and not recover:
            self._stream.close()
            raise BagError(f'{self.path}: {problem}: it is truncated or corrupt, e.g. a '
                           'recording killed before it could close; --recover reads the '
                           'messages before the damage')
        if problem:
            self._scan(problem)
        else:
            self._from_summary(summary)

    def _from_summary(self, summary) -> None:
        stats = summary.statistics
        topics = [_topic_info(channel, summary.schemas.get(channel.schema_id),
                              stats.channel_message_counts.get(cid, 0))
                  for cid, channel in sorted(summary.channels.items())]
        self.summary = BagSummary(
            path=self.path, size_bytes=self.path.stat().st_size, profile=self.header.profile,
            library=self.header.library, message_count=stats.message_count,
            start_ns=stats.message_start_time, end_ns=stats.message_end_time, topics=topics)
        self._read_record(summary)

    def _read_record(self, summary) -> None:
        """Parse the ``rosbag2`` record (found through the summary's metadata index, as
        rosbag2 finds it) and compare it with the summary."""
        s = self.summary
        if not any(i.name == RECORD_NAME for i in summary.metadata_indexes):
            s.rosbag2_problem = ('no rosbag2 metadata record (Jazzy\'s ros2 bag reads the '
                                 'channels alone; tools/migrate_bag.py adds it)')
            return
        try:
            texts = [m.metadata.get(RECORD_KEY) for m in self._reader.iter_metadata()
                     if m.name == RECORD_NAME]
        except READ_ERRORS as exc:
            s.rosbag2_problem = f'rosbag2 metadata record unreadable ({describe(exc)})'
            return
        text = next((t for t in texts if t is not None), None)
        if text is None:
            s.rosbag2_problem = f'rosbag2 metadata record without {RECORD_KEY}'
            return
        try:
            s.rosbag2 = parse_record(text)
        except ValueError as exc:
            s.rosbag2_problem = f'rosbag2 metadata record malformed: {exc}'
            return
        s.rosbag2_problem = '; '.join(disagreements(s.rosbag2, s))

    def _scan(self, problem: str) -> bool:
        """The summary from reading every message in file order; ``problem``: why the
        file is read this way ('' a complete file without a summary). False when the
        scan stopped at damage and ``problem`` is '' (nothing is set then)."""
        channels: dict[int, tuple] = {}
        counts: dict[int, int] = {}
        start = end = 0
        total = 0
        try:
            for schema, channel, message in self._linear():
                channels.setdefault(channel.id, (channel, schema))
                counts[channel.id] = counts.get(channel.id, 0) + 1
                start = message.log_time if total == 0 else min(start, message.log_time)
                end = max(end, message.log_time)
                total += 1
        except READ_ERRORS as exc:
            if not problem:
                return False
            self.damage = f'{problem}; scan stopped at {describe(exc)}'
        else:
            self.damage = problem
        self.scanned = not problem
        topics = [_topic_info(channel, schema, counts[cid])
                  for cid, (channel, schema) in sorted(channels.items())]
        self.summary = BagSummary(
            path=self.path, size_bytes=self.path.stat().st_size, profile=self.header.profile,
            library=self.header.library, message_count=total, start_ns=start, end_ns=end,
            topics=topics,
            rosbag2_problem='not read (a file without a summary section)' if self.scanned
            else 'not read (recovered file)')
        return True

    def _linear(self, topics: list[str] | None = None, start_ns: int | None = None):
        self._stream.seek(0)
        return NonSeekingReader(self._stream, validate_crcs=True).iter_messages(
            topics=topics, starting_at=start_ns, log_time_order=False)

    def messages(self, topics: Iterable[str] | None = None,
                 start_ns: int | None = None) -> Iterator[tuple[str, bytes, int, int]]:
        """(topic, serialized data, log_time ns, publish_time ns) in log-time order (file
        order when recovered), from ``start_ns`` on, optionally only on some topics."""
        wanted = None if topics is None else list(topics)
        try:
            if self.damage or self.scanned:
                source = self._linear(wanted, start_ns)
            else:
                source = self._reader.iter_messages(
                    topics=wanted, starting_at=start_ns, log_time_order=True)
            for _, channel, message in source:
                yield channel.topic, message.data, message.log_time, message.publish_time
        except READ_ERRORS as exc:
            if self.damage:
                return  # the end of what a recovered file holds, reported at open
            raise BagError(f'{self.path}: corrupt data while reading messages '
                           f'({describe(exc)})') from None

    def verify(self) -> int:
        """Read every message, which checks every chunk's CRC and the message count
        against the summary; returns the chunks checked. BagError on any damage (the
        summary alone says nothing about the data behind it)."""
        if self.damage:
            raise BagError(f'{self.path}: recovered, nothing to verify against')
        if self.scanned:          # no summary to check against: the chunks' CRCs
            self._stream.seek(0)
            reader = StreamReader(self._stream, skip_magic=False, emit_chunks=True)
            try:
                chunks = [r for r in reader.records if isinstance(r, Chunk)]
                for chunk in chunks:
                    breakup_chunk(chunk, validate_crc=True)
            except READ_ERRORS as exc:
                raise BagError(f'{self.path}: corrupt data ({describe(exc)})') from None
            return len(chunks)
        chunks = len(self._reader.get_summary().chunk_indexes)
        count = sum(1 for _ in self.messages())
        if count != self.summary.message_count:
            raise BagError(f'{self.path}: {count} messages readable, the summary says '
                           f'{self.summary.message_count}: the file is corrupt')
        return chunks

    def close(self) -> None:
        """Close the file."""
        self._stream.close()

    def __enter__(self) -> 'BagReader':
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _topic_info(channel, schema, count: int) -> TopicInfo:
    text = channel.metadata.get('offered_qos_profiles', '')
    try:
        qos, qos_error = decode_profiles(text), ''
    except ValueError as exc:
        qos, qos_error = [], str(exc)
    return TopicInfo(
        name=channel.topic, type=schema.name if schema else '', count=count,
        message_encoding=channel.message_encoding,
        schema_encoding=schema.encoding if schema else '',
        definition=schema.data.decode(errors='replace') if schema else '',
        offered_qos=qos, qos_error=qos_error,
        type_hash=channel.metadata.get('topic_type_hash', ''), qos_form=profiles_form(text))


def describe(exc: BaseException) -> str:
    """A one-line description of a reading error."""
    text = str(exc).strip()
    return f'{type(exc).__name__}: {text}' if text else type(exc).__name__


def disagreements(record: Rosbag2Record, summary: BagSummary) -> list[str]:
    """How a bag's ``rosbag2`` record disagrees with its MCAP summary and channels, one
    line each ([] when it agrees): what `ros2 bag info` would show wrongly or a reader
    would misparse (the topics, types, counts, first time, duration and type hashes; the
    record's version against the channels' QoS form)."""
    out = []
    if record.version != METADATA_VERSION:
        out.append(f'version {record.version}, not {METADATA_VERSION} (Jazzy)')
    if record.storage_identifier != STORAGE_ID:
        out.append(f'storage_identifier {record.storage_identifier!r}, not {STORAGE_ID!r}')
    if record.message_count != summary.message_count:
        out.append(f'{record.message_count} messages, the summary has '
                   f'{summary.message_count}')
    if summary.message_count and (record.start_ns, record.duration_ns) != (
            summary.start_ns, summary.duration_ns):
        out.append(f'starts at {record.start_ns} ns and lasts {record.duration_ns} ns, the '
                   f'messages at {summary.start_ns} ns for {summary.duration_ns} ns')
    mine = {t.name: t for t in record.topics}
    channels = {t.name: t for t in summary.topics}
    for name in sorted(set(mine) ^ set(channels)):
        out.append(f'{name} only in the {"record" if name in mine else "channels"}')
    for name in sorted(set(mine) & set(channels)):
        r, c = mine[name], channels[name]
        if (r.type, r.message_count, r.type_hash) != (c.type, c.count, c.type_hash):
            out.append(f'{name}: {r.type}, {r.message_count} messages, hash '
                       f'{r.type_hash or "none"}; the channel: {c.type}, {c.count}, '
                       f'{c.type_hash or "none"}')
        if record.version >= 9 and c.qos_form == 'integers':
            out.append(f'{name}: channel QoS in the integer form, version {record.version} '
                       'readers parse names')
    return out

"""Writing MCAP files in the layout of ROS 2 Jazzy's rosbag2 (profile ``ros2``,
``ros2msg`` schemas, ``cdr`` messages, ``offered_qos_profiles`` and ``topic_type_hash``
channel metadata, the ``rosbag2`` metadata record written at close), ROS-free; a full
disk or a file-size limit ends the file at its last complete chunk, readable.

Message payloads stay serialized bytes end to end: the recorder stores what DDS delivered.
"""
from __future__ import annotations

import os
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Iterable

from mcap.data_stream import RecordBuilder
from mcap.records import DataEnd, Footer, Metadata
from mcap.well_known import MessageEncoding, Profile, SchemaEncoding
from mcap.writer import CompressionType, MCAP0_MAGIC, Writer

from szn_util.bag import BagError
from szn_util.bag.definitions import full_type_name, matching_installed_hash
from szn_util.bag.qos import QosRecord, encode_profiles
from szn_util.bag.rosbag2_record import (RECORD_KEY, RECORD_NAME, RecordTopic,
                                         serialize_record)

LIBRARY = 'szn bag (mcap python)'


class BagWriteError(BagError):
    """The file could not take more (a full disk, a file-size limit): the bag was closed
    at its last complete chunk and holds the messages before it."""


class _RecordFile:
    """The file under the mcap writer, unbuffered. The writer hands it whole records
    (a chunk with its indexes, the header, the summary), so the offset after the last
    write that reached the file in full is a record boundary: where a failed write is
    cut back to (:meth:`cut`), leaving a file that readers can read to its end."""

    def __init__(self, path: Path) -> None:
        self._file = open(path, 'wb', buffering=0)
        self.offset = 0        # bytes written [B]
        self.good = 0          # the end of the last complete write [B]

    def write(self, data) -> int:
        view = memoryview(data)
        while view:            # a raw write may take part of it (the disk filling up)
            n = self._file.write(view)
            self.offset += n
            view = view[n:]
        self.good = self.offset
        return len(data)

    def tell(self) -> int:
        return self.offset

    def flush(self) -> None:
        """Nothing is buffered here."""

    def cut(self, offset: int) -> None:
        """Drop what follows ``offset`` (a record boundary)."""
        os.ftruncate(self._file.fileno(), offset)
        self._file.seek(offset)
        self.offset = self.good = offset

    def close(self) -> None:
        self._file.close()


@dataclass
class _EndPoint:
    """A place in the data section the file can be ended at, and what it holds there."""

    offset: int                       # [B]
    counts: dict[str, int]            # messages per topic before it
    span: tuple[int | None, int]      # their first and last log times [ns]
    has_record: bool                  # the rosbag2 record is among them


class BagWriter:
    """An MCAP file being written: topics first (add_topic), then messages (write).

    Always close() it (or use it as a context manager): the ``rosbag2`` metadata record
    (counts and times of what was written, every topic's QoS and type hash; what `ros2 bag
    info` reads) and the summary section, which indexes the messages and holds the counts,
    are written at close. ``ros_distro`` goes into the record (default: $ROS_DISTRO).

    When the file cannot take more (ENOSPC, EFBIG) write, flush and close raise
    :class:`BagWriteError` once, after cutting the file back to its last complete chunk
    and ending it there (the ``rosbag2`` record of what it holds, the data end, the
    footer; the summary is left out, readers scan a file without one): ``saved`` then
    counts the messages the file holds, and every later call is refused.
    """

    def __init__(self, path: str | Path, compression: str = 'zstd',
                 chunk_size: int = 1024 * 1024, ros_distro: str | None = None) -> None:
        self.path = Path(path)
        if self.path.is_dir():
            raise BagError(f'{self.path} is a directory: give the bag a file name, e.g. '
                           f'{self.path / "run.mcap"}')
        blocking = next((p for p in self.path.parents if p.exists()), None)
        if blocking is not None and not blocking.is_dir():
            raise BagError(f'cannot write {self.path}: {blocking} is a file, not a directory')
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            self._stream = _RecordFile(self.path)
        except OSError as exc:
            raise BagError(f'cannot write {self.path}: {exc.strerror or exc}'
                           + (f' ({exc.filename})' if exc.filename else '')) from None
        self._writer = Writer(self._stream, chunk_size=chunk_size,
                              compression=CompressionType[compression.upper()])
        self._writer.start(profile=Profile.ROS2, library=LIBRARY)
        self._schemas: dict[str, int] = {}
        self._channels: dict[str, int] = {}
        self._topics: dict[str, RecordTopic] = {}  # the record's entries, counts at 0
        self.counts: dict[str, int] = {}
        self._first_ns: int | None = None
        self._last_ns = 0
        self._ros_distro = ros_distro
        self._closed = False
        self.saved: dict[str, int] = {}   # after a write error: the messages the file kept
        self.error = ''                    # why writing stopped early ('' it did not)
        self._record_written = False
        # where the file can be ended: the header, then after each chunk
        self._ends = [_EndPoint(self._stream.good, {}, (None, 0), False)]

    def add_topic(self, topic: str, type_name: str, definition: str,
                  offered_qos: Iterable[QosRecord] = (), type_hash: str = '') -> None:
        """Register a topic with its type's full ``ros2msg`` definition, the QoS its
        publishers offered and its type's RIHS01 hash. A topic is registered once; later
        calls are ignored.

        Without ``type_hash`` the channel gets the installed type's hash when
        ``definition`` has the installed structure (the bytes then are the installed
        type's), else none: a hash that does not describe the bytes would be worse."""
        if topic in self._channels:
            return
        type_name = full_type_name(type_name)
        if type_name not in self._schemas:
            self._schemas[type_name] = self._writer.register_schema(
                name=type_name, encoding=SchemaEncoding.ROS2, data=definition.encode())
        type_hash = type_hash or matching_installed_hash(type_name, definition)
        offered = tuple(offered_qos)
        # both keys on every channel, as rosbag2 writes them (an unknown hash is '')
        metadata = {'offered_qos_profiles': encode_profiles(list(offered)),
                    'topic_type_hash': type_hash}
        self._channels[topic] = self._writer.register_channel(
            topic=topic, message_encoding=MessageEncoding.CDR,
            schema_id=self._schemas[type_name], metadata=metadata)
        self._topics[topic] = RecordTopic(name=topic, type=type_name, message_count=0,
                                          type_hash=type_hash, offered_qos=offered)
        self.counts[topic] = 0

    def flush(self) -> None:
        """End the chunk in progress and push everything to the file, so that a process
        killed later loses nothing written before (readable with BagReader recover)."""
        if not self._closed:
            self._guarded(self._writer.flush)

    def has_topic(self, topic: str) -> bool:
        """Whether add_topic was called for this topic."""
        return topic in self._channels

    def write(self, topic: str, data: bytes, log_time_ns: int,
              publish_time_ns: int | None = None) -> None:
        """Append one serialized (CDR) message; times in ns since the Unix epoch."""
        if self._closed:
            raise BagError(f'{self.path} is already closed')
        channel = self._channels.get(topic)
        if channel is None:
            raise BagError(f'topic {topic} was not added to {self.path}')
        self.counts[topic] += 1
        log_time_ns = int(log_time_ns)
        self._first_ns = log_time_ns if self._first_ns is None else \
            min(self._first_ns, log_time_ns)
        self._last_ns = max(self._last_ns, log_time_ns)
        self._guarded(lambda: self._writer.add_message(
            channel_id=channel, log_time=int(log_time_ns), data=bytes(data),
            publish_time=int(log_time_ns if publish_time_ns is None else publish_time_ns),
            sequence=self.counts[topic]))

    def _guarded(self, call, data_section: bool = True) -> None:
        """Run a writer call. When it wrote records of the data section (a chunk with its
        index, the rosbag2 record), the end of them is a point the file can be ended at,
        holding every message so far; when the file refused bytes, end the file at the
        latest such point that leaves room for the ending."""
        good = self._stream.good
        try:
            call()
        except OSError as exc:
            if data_section and self._stream.good != good:   # the chunk, not its index
                self._mark()
            raise self._salvage(exc) from None
        if data_section and self._stream.good != good:
            self._mark()

    def _mark(self) -> None:
        self._ends.append(_EndPoint(self._stream.good, dict(self.counts),
                                    (self._first_ns, self._last_ns), self._record_written))

    def _salvage(self, exc: OSError) -> BagWriteError:
        """Cut the file back to the latest end point and end it there: the ``rosbag2``
        record of what it holds (unless written already), the data end and the footer if
        they fit, else the data end and the footer alone; where neither fits, an earlier
        point (a file-size limit can leave a few bytes of room only)."""
        self._closed = True
        end = RecordBuilder()
        DataEnd(0).write(end)
        Footer(0, 0, 0).write(end)
        ending = end.end() + MCAP0_MAGIC
        kept = _EndPoint(0, {}, (None, 0), False)
        for point in reversed(self._ends):
            tail = RecordBuilder()
            if not point.has_record:
                Metadata(RECORD_NAME, {RECORD_KEY: self._record(point.counts, *point.span)}
                         ).write(tail)
            if self._end_at(point.offset, (tail.end() + ending, ending)):
                kept = point
                break
        else:
            self._end_at(0, ())          # not even the header: an empty file
        try:
            self._stream.close()
        except OSError:
            pass
        self.saved = kept.counts
        n_kept = sum(kept.counts.values())
        self.error = (f'cannot write {self.path}: {exc.strerror or exc}; the bag ends at its '
                      f'last complete chunk: {n_kept} messages kept, '
                      f'{sum(self.counts.values()) - n_kept} lost')
        return BagWriteError(self.error)

    def _end_at(self, offset: int, endings) -> bool:
        """Cut the file at ``offset`` and append the first of ``endings`` that fits."""
        for data in endings:
            try:
                self._stream.cut(offset)
                self._stream.write(data)
                return True
            except OSError:
                continue
        try:
            self._stream.cut(offset)
        except OSError:
            pass
        return False

    def rosbag2_record(self) -> str:
        """The ``serialized_metadata`` text of what was written so far."""
        return self._record(self.counts, self._first_ns, self._last_ns)

    def _record(self, counts: dict[str, int], first_ns: int | None, last_ns: int) -> str:
        topics = [replace(t, message_count=counts.get(name, 0))
                  for name, t in self._topics.items()]
        first = last_ns if first_ns is None else first_ns
        return serialize_record(self.path.name, topics, first, last_ns,
                                ros_distro=self._ros_distro)

    def close(self) -> None:
        """Write the ``rosbag2`` record after the last message (as rosbag2 does when it
        closes a file), then the summary (indexes, statistics), and close the file;
        idempotent."""
        if self._closed:
            return
        try:
            # the last chunk first: the record follows every message
            self._guarded(self._writer.flush)
            self._guarded(lambda: self._writer.add_metadata(
                RECORD_NAME, {RECORD_KEY: self.rosbag2_record()}))
            self._record_written = True
            self._ends[-1].has_record = True
            self._guarded(self._writer.finish, data_section=False)
            self._closed = True
            self._stream.close()
        except BagWriteError:
            raise
        except BaseException:
            self._closed = True
            self._stream.close()
            raise

    def __enter__(self) -> 'BagWriter':
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

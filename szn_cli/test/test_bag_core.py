"""The ROS-free bag core: type names and definitions, QoS metadata, MCAP writing and
reading (also by the plain mcap + mcap_ros2 libraries), the rosbag2 metadata record,
damaged files, playback timing."""
import os
import sys
from array import array
from pathlib import Path

import pytest
import yaml
from mcap.reader import NonSeekingReader, make_reader
from mcap.writer import Writer
from mcap_ros2.decoder import DecoderFactory
from rclpy.serialization import serialize_message
from std_msgs.msg import String
from szn_msgs.msg import LipState, StepCommand

from szn_util.bag import BagError
from szn_util.bag.definitions import (field_types, full_type_name, installed_type_hash,
                                      message_definition, msg_file, split_type)
from szn_cli.bag_info import format_summary
from szn_util.bag.mcap_io import BagReader
from szn_util.bag.mcap_writer import BagWriter
from szn_util.bag.qos import (INFINITE_NS, QosRecord, decode_profiles, encode_profiles,
                              playback_profile, request_for_offers)
from szn_util.bag.timing import PlaybackClock
from szn_util.bag.types import message_class

T0 = 1_700_000_000_000_000_000  # a log time [ns]


def test_type_names_are_strict() -> None:
    assert split_type('szn_msgs/msg/StepCommand') == ('szn_msgs', 'StepCommand')
    assert full_type_name('std_msgs/String') == 'std_msgs/msg/String'
    for bad in ('os/system', 'os.path/msg/X', '../x/msg/Y', 'std_msgs/msg/string',
                'std_msgs/srv/Trigger', 'std_msgs/msg/String;rm', ''):
        with pytest.raises(BagError):
            split_type(bad)


def test_unknown_types_are_errors_and_import_nothing() -> None:
    for name in ('szn_no_such_pkg/msg/Thing', 'std_msgs/msg/NoSuchType'):
        with pytest.raises(BagError):
            message_class(name)
    assert 'szn_no_such_pkg' not in sys.modules
    # A real Python package that is not an interface package is refused before import.
    with pytest.raises(BagError, match='not an interface package'):
        message_class('pytest/msg/Main')
    assert message_class('std_msgs/msg/String') is String


def test_field_types_skip_primitives_constants_and_bounds() -> None:
    text = ('uint8 A = 1  # constant\nstring<=5 s\nfloat64[3] v\nbool[<=2] b\n'
            'Zonotope[] z  # same package\ngeometry_msgs/Point p\n# Foo/Bar comment\n'
            'geometry_msgs/Point[] q\n')
    assert field_types(text, 'szn_msgs') == ['szn_msgs/Zonotope', 'geometry_msgs/Point']


def test_definition_has_every_dependency_once_in_rosbag2_layout() -> None:
    text = message_definition('szn_msgs/msg/PedestrianTrackArray')
    assert text.startswith(msg_file('szn_msgs/PedestrianTrackArray').read_text().rstrip())
    sections = text.split('=' * 80 + '\nMSG: ')
    names = [s.split('\n', 1)[0] for s in sections[1:]]
    assert sorted(names) == sorted({'std_msgs/Header', 'builtin_interfaces/Time',
                                    'szn_msgs/PedestrianTrack', 'geometry_msgs/Point',
                                    'geometry_msgs/Vector3'})


def test_qos_round_trip_in_jazzy_name_form() -> None:
    profiles = [QosRecord(reliability='best_effort', depth=5),
                QosRecord(durability='transient_local', deadline_ns=1_500_000_000)]
    text = encode_profiles(profiles)
    # metadata version 9: policies by rmw name, as Jazzy's recorder writes them
    assert 'reliability: best_effort' in text and 'durability: transient_local' in text
    assert 'history: keep_last' in text and 'liveliness: automatic' in text
    assert 'sec: 9223372036' in text and 'nsec: 854775807' in text  # infinite, as rmw
    assert decode_profiles(text) == profiles
    assert yaml.safe_load(encode_profiles([])) == []  # a list, never an empty string


def test_qos_reads_the_integer_form_of_older_bags() -> None:
    old = ('- history: 1\n  depth: 5\n  reliability: 2\n  durability: 1\n'
           '  deadline:\n    sec: 1\n    nsec: 500000000\n  liveliness: 1\n')
    (p,) = decode_profiles(old)
    assert (p.history, p.reliability, p.durability, p.deadline_ns) == (
        'keep_last', 'best_effort', 'transient_local', 1_500_000_000)


def test_qos_reads_jazzy_string_form() -> None:
    jazzy = ('- history: keep_last\n  depth: 7\n  reliability: best_effort\n'
             '  durability: transient_local\n  deadline:\n    sec: 0\n    nsec: 0\n'
             '  lifespan:\n    sec: 9223372036\n    nsec: 854775807\n  liveliness: automatic\n'
             '  liveliness_lease_duration:\n    sec: 9223372036\n    nsec: 854775807\n'
             '  avoid_ros_namespace_conventions: false\n')
    (p,) = decode_profiles(jazzy)
    assert (p.depth, p.reliability, p.durability, p.deadline_ns, p.lifespan_ns) == (
        7, 'best_effort', 'transient_local', 0, INFINITE_NS)
    assert decode_profiles('') == []
    for bad in ('- reliability: 9', '{a: 1}', '- 3', '[', '- reliability: wobbly'):
        with pytest.raises(ValueError):
            decode_profiles(bad)


def test_request_and_playback_qos_follow_rosbag2() -> None:
    reliable, best = QosRecord(), QosRecord(reliability='best_effort')
    latched = QosRecord(durability='transient_local')
    assert request_for_offers([reliable, latched], 100).reliability == 'reliable'
    assert request_for_offers([reliable, latched], 100).durability == 'volatile'
    assert request_for_offers([latched, latched], 100).durability == 'transient_local'
    assert request_for_offers([reliable, best], 100).reliability == 'best_effort'
    # As the graph reports an offer: unknown history, depth 0.
    seen = QosRecord(history='unknown', depth=0, reliability='best_effort')
    play = playback_profile([seen])
    assert (play.history, play.depth, play.reliability) == ('keep_last', 10, 'best_effort')
    assert playback_profile([best, latched]) == QosRecord()  # disagreeing publishers
    assert playback_profile([]) == QosRecord()


def _messages() -> list[tuple[str, object, int]]:
    """(topic, message, log time) of a small mixed recording."""
    out = []
    for k in range(4):
        cmd = StepCommand(step_index=k, sagittal_velocity=0.1 * k, heading_change=-0.01 * k,
                          braking_sagittal_velocity=[0.1 * j for j in range(k)],
                          braking_lateral_velocity=[0.0] * k, braking_heading_change=[0.0] * k)
        out.append(('/szn/step_command', cmd, T0 + k * 400_000_000))
        out.append(('/chatter', String(data=f'step {k}'), T0 + k * 400_000_000 + 1_000))
    out.append(('/szn/lip_state', LipState(x=1.5, y=-2.0, step_index=9), T0 + 50))
    return out


def _write(path: Path, compression: str = 'zstd') -> list:
    msgs = _messages()
    types = {'/szn/step_command': 'szn_msgs/msg/StepCommand', '/chatter': 'std_msgs/msg/String',
             '/szn/lip_state': 'szn_msgs/msg/LipState'}
    with BagWriter(path, compression=compression) as writer:
        for topic, type_name in types.items():
            writer.add_topic(topic, type_name, message_definition(type_name),
                             [QosRecord(reliability='best_effort')])
        for topic, msg, t in msgs:
            writer.write(topic, serialize_message(msg), t, t - 7)
    return msgs


def _assert_same(decoded: object, msg: object) -> None:
    """An mcap_ros2-decoded message has the fields and values of the rclpy message."""
    for field in msg.get_fields_and_field_types():
        want, got = getattr(msg, field), getattr(decoded, field)
        if hasattr(want, 'get_fields_and_field_types'):
            _assert_same(got, want)
        elif isinstance(want, (array, list, tuple)):    # rclpy: array('d'); mcap_ros2: list
            assert list(got) == list(want), field
        else:
            assert got == want, field


@pytest.mark.parametrize('compression', ['zstd', 'lz4', 'none'])
def test_other_tools_read_our_bags(tmp_path: Path, compression: str) -> None:
    msgs = _write(tmp_path / 'b.mcap', compression)
    with open(tmp_path / 'b.mcap', 'rb') as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        assert reader.get_header().profile == 'ros2'
        decoded = list(reader.iter_decoded_messages(log_time_order=True))
    expected = sorted(msgs, key=lambda m: m[2])
    assert len(decoded) == len(expected)
    for (schema, channel, message, ros_msg), (topic, msg, t) in zip(decoded, expected):
        assert schema.encoding == 'ros2msg' and channel.message_encoding == 'cdr'
        assert channel.topic == topic and message.log_time == t
        assert message.publish_time == t - 7
        assert schema.name == f'{type(msg).__module__.split(".")[0]}/msg/{type(msg).__name__}'
        _assert_same(ros_msg, msg)
        assert decode_profiles(channel.metadata['offered_qos_profiles'])[0].reliability == \
            'best_effort'


# What Jazzy's rosbag2 (rosbag2_storage/yaml.hpp, metadata version 9) writes in its
# BagMetadata YAML, level by level; its decoder reads these keys and ignores others.
BAG_KEYS = {'version', 'storage_identifier', 'duration', 'starting_time', 'message_count',
            'topics_with_message_count', 'compression_format', 'compression_mode',
            'relative_file_paths', 'files', 'custom_data', 'ros_distro'}
TOPIC_KEYS = {'name', 'type', 'serialization_format', 'offered_qos_profiles',
              'type_description_hash'}
FILE_KEYS = {'path', 'starting_time', 'duration', 'message_count'}
QOS_KEYS = {'history', 'depth', 'reliability', 'durability', 'deadline', 'lifespan',
            'liveliness', 'liveliness_lease_duration', 'avoid_ros_namespace_conventions'}


def _rosbag2_record(path: Path) -> tuple[dict, object]:
    """The parsed ``serialized_metadata`` of the file's one ``rosbag2`` metadata record
    (found through the summary's metadata index, as rosbag2 finds it), and the summary."""
    with open(path, 'rb') as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        assert [i.name for i in summary.metadata_indexes] == ['rosbag2']
        (record,) = [m for m in reader.iter_metadata() if m.name == 'rosbag2']
    assert set(record.metadata) == {'serialized_metadata'}
    return yaml.safe_load(record.metadata['serialized_metadata']), summary


def test_writer_closes_with_the_rosbag2_record_jazzy_reads(tmp_path: Path) -> None:
    msgs = _write(tmp_path / 'b.mcap')
    info, summary = _rosbag2_record(tmp_path / 'b.mcap')
    assert set(info) == BAG_KEYS
    assert (info['version'], info['storage_identifier']) == (9, 'mcap')
    assert (info['compression_format'], info['compression_mode']) == ('', '')  # chunks
    assert info['ros_distro'] == os.environ.get('ROS_DISTRO', '')
    times = [t for _, _, t in msgs]
    span = max(times) - min(times)
    assert info['message_count'] == len(msgs)
    assert info['starting_time'] == {'nanoseconds_since_epoch': min(times)}
    assert info['duration'] == {'nanoseconds': span}
    assert info['relative_file_paths'] == ['b.mcap']
    (file_info,) = info['files']
    assert set(file_info) == FILE_KEYS and file_info['path'] == 'b.mcap'
    assert (file_info['message_count'], file_info['duration']) == (len(msgs), info['duration'])
    channels = {c.topic: c for c in summary.channels.values()}
    counts = {}
    for entry in info['topics_with_message_count']:
        meta = entry['topic_metadata']
        assert set(meta) == TOPIC_KEYS and meta['serialization_format'] == 'cdr'
        channel = channels[meta['name']]
        assert meta['type'] == summary.schemas[channel.schema_id].name
        # every channel carries the installed type's hash, and the record the same
        assert meta['type_description_hash'] == channel.metadata['topic_type_hash'] == \
            installed_type_hash(meta['type'])
        (qos,) = meta['offered_qos_profiles']  # version 9: a YAML list, names
        assert set(qos) == QOS_KEYS and qos['reliability'] == 'best_effort'
        assert 'reliability: best_effort' in channel.metadata['offered_qos_profiles']
        counts[meta['name']] = entry['message_count']
    assert counts == {'/szn/step_command': 4, '/chatter': 4, '/szn/lip_state': 1}
    assert counts == {name: summary.statistics.channel_message_counts[c.id]
                      for name, c in channels.items()}
    # written at close: after the last chunk of messages, as rosbag2 writes it
    assert summary.metadata_indexes[0].offset > max(
        c.chunk_start_offset for c in summary.chunk_indexes)


def test_hash_only_for_definitions_with_the_installed_structure(tmp_path: Path) -> None:
    installed = message_definition('szn_msgs/LipState')
    stale = '\n'.join(line for line in installed.splitlines()
                      if not line.startswith('float64 lateral_velocity'))
    with BagWriter(tmp_path / 'h.mcap') as writer:
        writer.add_topic('/now', 'szn_msgs/msg/LipState', installed)
        writer.add_topic('/stale', 'szn_msgs/msg/LipState', stale)
        writer.add_topic('/given', 'szn_msgs/msg/LipState', stale, type_hash='RIHS01_ab')
        writer.add_topic('/foreign', 'szn_not_installed_msgs/msg/X', 'float64 x\n')
    info, _ = _rosbag2_record(tmp_path / 'h.mcap')
    hashes = {e['topic_metadata']['name']: e['topic_metadata']['type_description_hash']
              for e in info['topics_with_message_count']}
    assert hashes == {'/now': installed_type_hash('szn_msgs/LipState'), '/stale': '',
                      '/given': 'RIHS01_ab', '/foreign': ''}
    assert info['message_count'] == 0 and info['starting_time'] == {
        'nanoseconds_since_epoch': 0}
    with BagReader(tmp_path / 'h.mcap') as reader:
        assert {t.name: t.type_hash for t in reader.summary.topics} == hashes


def _plain_bag(path: Path, record: str | None) -> None:
    """A bag written by the plain mcap library: one String message, and a rosbag2 record
    with ``record`` as serialized_metadata (none when None)."""
    with open(path, 'wb') as f:
        writer = Writer(f)
        writer.start(profile='ros2', library='test')
        schema = writer.register_schema('std_msgs/msg/String', 'ros2msg',
                                        message_definition('std_msgs/String').encode())
        channel = writer.register_channel('/chatter', 'cdr', schema, metadata={
            'offered_qos_profiles': encode_profiles([QosRecord()]),
            'topic_type_hash': installed_type_hash('std_msgs/String')})
        writer.add_message(channel, T0, serialize_message(String(data='x')), T0)
        if record is not None:
            writer.add_metadata('rosbag2', {'serialized_metadata': record})
        writer.finish()


def test_info_reads_the_record_and_says_when_a_bag_lacks_it(tmp_path: Path) -> None:
    _write(tmp_path / 'ours.mcap')
    with BagReader(tmp_path / 'ours.mcap') as reader:
        s = reader.summary
    assert s.rosbag2 is not None and s.rosbag2_problem == ''
    assert {(t.name, t.type, t.message_count, t.type_hash) for t in s.rosbag2.topics} == \
        {(t.name, t.type, t.count, t.type_hash) for t in s.topics}
    text = format_summary(s)
    assert f'ROS Distro:        {os.environ.get("ROS_DISTRO", "")}' in text
    assert 'rosbag2 metadata:  version 9, 3 topics (3 with type hash), 9 messages; agrees' \
        in text

    _plain_bag(tmp_path / 'none.mcap', None)
    with BagReader(tmp_path / 'none.mcap') as reader:
        s = reader.summary
    assert s.rosbag2 is None and 'no rosbag2 metadata record' in s.rosbag2_problem
    assert 'rosbag2 metadata:  no rosbag2 metadata record' in format_summary(s)

    # a record that miscounts, and one Jazzy's decoder could not read
    good = yaml.safe_load(_record_text(tmp_path))
    good['topics_with_message_count'][0]['message_count'] = 5
    good['message_count'] = 5
    _plain_bag(tmp_path / 'wrong.mcap', yaml.safe_dump(good))
    with BagReader(tmp_path / 'wrong.mcap') as reader:
        problem = reader.summary.rosbag2_problem
    assert '5 messages, the summary has 1' in problem and '/chatter' in problem
    del good['files']
    _plain_bag(tmp_path / 'broken.mcap', yaml.safe_dump(good))
    with BagReader(tmp_path / 'broken.mcap') as reader:
        s = reader.summary
    assert s.rosbag2 is None and 'malformed: the record lacks files' in s.rosbag2_problem


def _record_text(tmp_path: Path) -> str:
    """The serialized_metadata our writer gives the one-message bag of _plain_bag."""
    with BagWriter(tmp_path / 'ref.mcap') as writer:
        writer.add_topic('/chatter', 'std_msgs/msg/String', message_definition('std_msgs/String'),
                         [QosRecord()])
        writer.write('/chatter', serialize_message(String(data='x')), T0)
        return writer.rosbag2_record()


def test_whole_file_validates_with_crcs(tmp_path: Path) -> None:
    msgs = _write(tmp_path / 'b.mcap')
    with open(tmp_path / 'b.mcap', 'rb') as f:  # linear read: data-section and chunk CRCs
        assert len(list(NonSeekingReader(f, validate_crcs=True).iter_messages())) == len(msgs)


def test_reader_summary_and_filtered_messages(tmp_path: Path) -> None:
    msgs = _write(tmp_path / 'b.mcap')
    with BagReader(tmp_path / 'b.mcap') as reader:
        s = reader.summary
        assert s.profile == 'ros2' and s.message_count == len(msgs)
        assert (s.start_ns, s.end_ns) == (T0, T0 + 3 * 400_000_000 + 1_000)
        counts = {t.name: (t.type, t.count) for t in s.topics}
        assert counts == {'/szn/step_command': ('szn_msgs/msg/StepCommand', 4),
                          '/chatter': ('std_msgs/msg/String', 4),
                          '/szn/lip_state': ('szn_msgs/msg/LipState', 1)}
        got = list(reader.messages(['/chatter'], start_ns=T0 + 400_000_000))
    want = [(tp, serialize_message(m), t) for tp, m, t in msgs
            if tp == '/chatter' and t >= T0 + 400_000_000]
    assert [(tp, d, t) for tp, d, t, _ in got] == want


def test_writer_refuses_unknown_topics_and_writes_after_close(tmp_path: Path) -> None:
    writer = BagWriter(tmp_path / 'w.mcap')
    with pytest.raises(BagError):
        writer.write('/nope', b'\x00\x01\x00\x00', T0)
    writer.close()
    writer.close()  # idempotent
    with pytest.raises(BagError):
        writer.write('/nope', b'', T0)
    with BagReader(tmp_path / 'w.mcap') as reader:  # an empty bag is a valid bag
        assert reader.summary.message_count == 0 and reader.summary.duration_ns == 0


def test_damaged_files_are_clear_errors(tmp_path: Path) -> None:
    _write(tmp_path / 'good.mcap')
    data = (tmp_path / 'good.mcap').read_bytes()
    cases = {'truncated.mcap': data[:len(data) // 2], 'tail_cut.mcap': data[:-5],
             'empty.mcap': b'', 'text.mcap': b'not an mcap file at all\n' * 20}
    for name, content in cases.items():
        (tmp_path / name).write_bytes(content)
        with pytest.raises(BagError, match='truncated or corrupt|no summary'):
            BagReader(tmp_path / name)
    with pytest.raises(BagError, match='no such file'):
        BagReader(tmp_path / 'missing.mcap')


def test_corrupt_chunk_is_an_error_while_reading(tmp_path: Path) -> None:
    _write(tmp_path / 'good.mcap', compression='none')
    data = bytearray((tmp_path / 'good.mcap').read_bytes())
    at = data.find(b'step 2')  # inside the (uncompressed) chunk
    data[at:at + 6] = b'XXXXXX'
    (tmp_path / 'bad.mcap').write_bytes(bytes(data))
    with BagReader(tmp_path / 'bad.mcap') as reader:  # the summary is intact
        with pytest.raises(BagError, match='corrupt'):
            list(reader.messages())


def test_playback_clock_scales_and_inverts() -> None:
    clock = PlaybackClock(bag_start_ns=T0, wall_start_s=100.0, rate=4.0)
    assert clock.wall_time(T0) == 100.0
    assert clock.wall_time(T0 + 2_000_000_000) == pytest.approx(100.5)
    assert clock.bag_time(100.5) == T0 + 2_000_000_000
    for bad in (0.0, -1.0, float('nan'), float('inf')):
        with pytest.raises(ValueError):
            PlaybackClock(T0, 0.0, bad)


def test_recover_reads_what_a_killed_writer_flushed(tmp_path: Path) -> None:
    msgs = _messages()
    data = [(tp, serialize_message(m), t) for tp, m, t in msgs]
    writer = BagWriter(tmp_path / 'live.mcap')
    for topic in {tp for tp, _, _ in data}:
        writer.add_topic(topic, 'std_msgs/msg/String', message_definition('std_msgs/String'))
    for tp, d, t in data[:5]:
        writer.write(tp, d, t)
    writer.flush()
    first = (tmp_path / 'live.mcap').stat().st_size
    for tp, d, t in data[5:]:
        writer.write(tp, d, t)
    writer.flush()
    killed = (tmp_path / 'live.mcap').read_bytes()  # what a SIGKILL now would leave
    writer.close()
    (tmp_path / 'killed.mcap').write_bytes(killed)
    (tmp_path / 'cut.mcap').write_bytes(killed[:(first + len(killed)) // 2])
    with pytest.raises(BagError, match='--recover'):
        BagReader(tmp_path / 'killed.mcap')
    with BagReader(tmp_path / 'killed.mcap', recover=True) as reader:
        assert 'summary' in reader.damage
        assert reader.summary.message_count == len(data)
        assert [(tp, d, t) for tp, d, t, _ in reader.messages()] == data
        assert len(list(reader.messages(['/chatter']))) == 4
    with BagReader(tmp_path / 'cut.mcap', recover=True) as reader:  # second chunk damaged
        assert reader.summary.message_count == 5
        assert [(tp, d, t) for tp, d, t, _ in reader.messages()] == data[:5]

"""`szn bag` as a user runs it, over real DDS on a private domain: record -> info -> play
round trip, QoS kept, timing at a rate, /clock, --all, clean close on signals, and clear
errors for damaged bags."""
import json
import os
import signal
import subprocess
import threading
import time
from pathlib import Path

import numpy as np
import pytest
import rclpy
import yaml
from builtin_interfaces.msg import Time
from geometry_msgs.msg import Point, Vector3
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
from rclpy.executors import SingleThreadedExecutor
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rclpy.serialization import deserialize_message, serialize_message
from rosgraph_msgs.msg import Clock
from std_msgs.msg import Header, String
from szn_msgs.msg import PedestrianTrack, PedestrianTrackArray, StepCommand

from szn_util.bag import BagError
from szn_util.bag.definitions import message_definition
from szn_util.bag.mcap_io import BagReader
from szn_util.bag.mcap_writer import BagWriter
from szn_util.bag.qos import QosRecord
from szn_util.bag.ros import BagPlayer, decoded_messages, PlayOptions

RELIABLE = QoSProfile(depth=50)
SENSOR = QoSProfile(depth=50, reliability=ReliabilityPolicy.BEST_EFFORT)
# depth N: a keep-last-1 latched topic may legitimately drop a message a slow reader has
# not taken yet, which would make the in-order comparison below flaky on a busy machine
LATCHED = QoSProfile(depth=50, durability=DurabilityPolicy.TRANSIENT_LOCAL)
T0 = 1_700_000_000_000_000_000  # [ns]


@pytest.fixture(scope='module', autouse=True)
def private_domain():
    """A DDS domain of our own: parallel test runs on this machine do not hear each other."""
    saved = {k: os.environ.get(k) for k in ('ROS_DOMAIN_ID', 'ROS_AUTOMATIC_DISCOVERY_RANGE')}
    os.environ.update(ROS_DOMAIN_ID=str(100 + (os.getpid() + 37) % 100),
                      ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST')
    yield
    for key, value in saved.items():
        if value is None:
            os.environ.pop(key, None)
        else:
            os.environ[key] = value


class Ros:
    """One rclpy Context with a node and an executor, shut down by close()."""

    def __init__(self, name: str) -> None:
        self.context = rclpy.Context()
        rclpy.init(context=self.context)
        self.node = rclpy.create_node(name, context=self.context)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)

    def spin_until(self, done, timeout: float, proc: subprocess.Popen | None = None) -> bool:
        """Spin until done() (or the timeout; or 1 s after ``proc`` exited)."""
        end = time.monotonic() + timeout
        while time.monotonic() < end and not done():
            if proc is not None and proc.poll() is not None:
                end = min(end, time.monotonic() + 1.0)
                proc = None
            self.executor.spin_once(timeout_sec=0.02)
        return done()

    def close(self) -> None:
        self.executor.shutdown()
        self.node.destroy_node()
        rclpy.shutdown(context=self.context)


def _szn(*args: str, **kwargs) -> subprocess.Popen:
    return subprocess.Popen(['szn', *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, **kwargs)


def _tracks(k: int) -> PedestrianTrackArray:
    track = PedestrianTrack(id=k, position=Point(x=1.0 * k, y=2.0), velocity=Vector3(x=0.5),
                            history=[Point(x=0.1 * i) for i in range(3)],
                            history_valid=[False, True, True], last_seen=Time(sec=k))
    return PedestrianTrackArray(header=Header(stamp=Time(sec=k, nanosec=7), frame_id='world'),
                                step_duration=0.4, sensory_radius=4.0, tracks=[track])


# (topic, message class, publisher QoS, message maker)
TOPICS = [
    ('/test_bag/step_command', StepCommand, RELIABLE,
     lambda k: StepCommand(step_index=k, sagittal_velocity=0.3 + 0.01 * k, heading_change=-0.1)),
    ('/test_bag/tracks', PedestrianTrackArray, SENSOR, _tracks),
    ('/test_bag/chatter', String, RELIABLE, lambda k: String(data=f'message {k}')),
    ('/test_bag/latched', String, LATCHED, lambda k: String(data=f'latched {k}')),
]
N = 6


def _record(bag: Path, args: list[str], pub: Ros, publishers: list) -> subprocess.Popen:
    proc = _szn('bag', 'record', '-o', str(bag), '--compression', 'none', *args)
    subscribed = pub.spin_until(
        lambda: proc.poll() is not None or all(
            p.get_subscription_count() > 0 for p in publishers), 30.0)
    if proc.poll() is not None or not subscribed:
        proc.kill()
        pytest.fail(f'the recorder did not subscribe within 30 s: {proc.communicate()} '
                    f'{pub.node.get_node_names()} {pub.node.get_topic_names_and_types()}')
    return proc


def _stop(proc: subprocess.Popen, sig: int) -> tuple[str, str]:
    proc.send_signal(sig)
    out, err = proc.communicate(timeout=20)
    assert proc.returncode == 0, err
    assert 'Traceback' not in err
    return out, err


@pytest.fixture(scope='module')
def recording(tmp_path_factory) -> tuple[Path, dict[str, list]]:
    """Publish N messages on each topic while `szn bag record` runs; stop it with SIGINT."""
    bag = tmp_path_factory.mktemp('bag') / 'round_trip.mcap'
    pub = Ros('test_bag_publisher')
    publishers = [pub.node.create_publisher(cls, topic, qos) for topic, cls, qos, _ in TOPICS]
    try:
        proc = _record(bag, ['--topics', *(t[0] for t in TOPICS)], pub, publishers)
        sent: dict[str, list] = {topic: [] for topic, *_ in TOPICS}
        for k in range(N):
            for publisher, (topic, _, _, make) in zip(publishers, TOPICS):
                msg = make(k)
                publisher.publish(msg)
                sent[topic].append(msg)
            pub.spin_until(lambda: False, 0.05)
        pub.spin_until(lambda: False, 0.5)  # let the last messages arrive
        _, err = _stop(proc, signal.SIGINT)
    finally:
        pub.close()
    assert f'wrote {N * len(TOPICS)} messages on {len(TOPICS)} topics' in err
    return bag, sent


def test_info_counts_and_types(recording) -> None:
    bag, sent = recording
    proc = subprocess.run(['szn', 'bag', 'info', '--json', str(bag)], capture_output=True,
                          text=True, check=True)
    info = json.loads(proc.stdout)
    assert info['profile'] == 'ros2' and info['message_count'] == N * len(TOPICS)
    topics = {t['name']: t for t in info['topics']}
    for topic, cls, qos, _ in TOPICS:
        assert topics[topic]['count'] == N
        assert topics[topic]['type'] == f'{cls.__module__.split(".")[0]}/msg/{cls.__name__}'
        (offer,) = topics[topic]['offered_qos_profiles']
        assert offer['reliability'] == qos.reliability.name.lower()
        assert offer['durability'] == qos.durability.name.lower()
    # Receive times (log times) span the recording: N rounds 50 ms apart.
    assert 0.2 < info['duration_ns'] / 1e9 < 5.0
    # the rosbag2 record `ros2 bag info` reads: every topic, its count and the graph's hash
    assert info['rosbag2_problem'] == ''
    record = {t['name']: t for t in info['rosbag2']['topics']}
    assert {n: (t['message_count'], t['type_hash']) for n, t in record.items()} == {
        n: (N, topics[n]['type_hash']) for n in topics}
    assert all(t['type_hash'].startswith('RIHS01_') for t in topics.values())
    text = subprocess.run(['szn', 'bag', 'info', str(bag)], capture_output=True, text=True,
                          check=True).stdout
    assert f'Messages:          {N * len(TOPICS)}' in text
    assert 'Topic: /test_bag/tracks' in text and 'szn_msgs/msg/PedestrianTrackArray' in text
    assert 'rosbag2 metadata:  version 9, 4 topics (4 with type hash)' in text


def test_plain_mcap_reads_the_recording(recording) -> None:
    bag, sent = recording
    with open(bag, 'rb') as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        assert reader.get_header().profile == 'ros2'
        got: dict[str, list] = {}
        for schema, channel, message, decoded in reader.iter_decoded_messages():
            assert schema.encoding == 'ros2msg' and channel.message_encoding == 'cdr'
            assert 'offered_qos_profiles' in channel.metadata
            assert channel.metadata['topic_type_hash'].startswith('RIHS01_')
            assert message.log_time > 1_600_000_000 * 10**9  # wall-clock ns
            got.setdefault(channel.topic, []).append(message.data)
    for topic, cls, _, _ in TOPICS:
        assert [deserialize_message(d, cls) for d in got[topic]] == sent[topic]
    with BagReader(bag) as reader:  # and our own reader, deserializing
        ours: dict[str, list] = {}
        times = []
        for topic, msg, log_ns in decoded_messages(reader):
            ours.setdefault(topic, []).append(msg)
            times.append(log_ns)
    assert ours == sent and times == sorted(times)


def test_play_at_rate_10_republishes_identical_messages_in_order(recording) -> None:
    bag, sent = recording
    sub = Ros('test_bag_subscriber')
    got: dict[str, list] = {topic: [] for topic, *_ in TOPICS}
    for topic, cls, qos, _ in TOPICS:
        sub.node.create_subscription(cls, topic, got[topic].append, qos)
    try:
        proc = _szn('bag', 'play', str(bag), '--rate', '10', '--wait-for-subscribers', '20')
        sub.spin_until(lambda: all(len(v) == N for v in got.values()), 30.0, proc)
        out, err = proc.communicate(timeout=20)
    finally:
        sub.close()
    assert proc.returncode == 0, err
    assert f'published {N * len(TOPICS)} messages' in err
    for topic in got:
        assert got[topic] == sent[topic], topic


def _synthetic_bag(path: Path, seconds: list[float], topic: str = '/test_bag/timed') -> None:
    with BagWriter(path) as writer:
        writer.add_topic(topic, 'std_msgs/msg/String', message_definition('std_msgs/String'),
                         [QosRecord()])
        for i, s in enumerate(seconds):
            writer.write(topic, serialize_message(String(data=str(i))), T0 + int(s * 1e9))


def _play_in_thread(bag: Path, options: PlayOptions) -> tuple[threading.Thread, dict]:
    """Play a bag with BagPlayer in its own Context and thread."""
    result: dict = {}
    stop = threading.Event()

    def target() -> None:
        ctx = rclpy.Context()
        rclpy.init(context=ctx)
        try:
            with BagReader(bag) as reader:
                player = BagPlayer(reader, options, context=ctx)
                player.wait_for_subscribers(stop)
                result['finished'] = player.play(stop)
                result['published'] = player.published
                player.destroy_node()
        finally:
            rclpy.shutdown(context=ctx)

    thread = threading.Thread(target=target)
    result['stop'] = stop
    thread.start()
    return thread, result


def _play_timed(bag: Path, options: PlayOptions) -> tuple[list, list, dict]:
    """Play ``bag`` and hear its /test_bag/timed messages (wall arrival, data) and its
    /clock values [ns]."""
    sub = Ros('test_bag_timing')
    arrivals: list[tuple[float, str]] = []
    clocks: list[int] = []
    sub.node.create_subscription(String, '/test_bag/timed',
                                 lambda m: arrivals.append((time.monotonic(), m.data)),
                                 RELIABLE)
    # reliable (the player's /clock is): the player waits for the played topic's
    # subscriber only, and a best-effort clock subscription still matching the player
    # when the first tick goes out loses it (seen in CI under load); a reliable one gets
    # it from the writer's history once matched
    sub.node.create_subscription(
        Clock, '/clock', lambda m: clocks.append(m.clock.sec * 10**9 + m.clock.nanosec),
        QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE))
    try:
        thread, result = _play_in_thread(bag, options)
        sub.spin_until(lambda: len(arrivals) == 4, 30.0)
        sub.spin_until(lambda: False, 0.1)
        thread.join(timeout=20)
    finally:
        sub.close()
    return arrivals, clocks, result


def test_timing_start_offset_and_clock(tmp_path: Path) -> None:
    bag = tmp_path / 'timed.mcap'
    _synthetic_bag(bag, [0.0, 1.0, 2.0, 3.0, 5.0, 7.0, 11.0])
    options = PlayOptions(rate=10.0, start_offset_s=2.5, clock=True, clock_rate_hz=50.0,
                          wait_for_subscribers_s=20.0)
    arrivals, clocks, result = _play_timed(bag, options)
    assert result['finished'] and result['published'] == 4
    assert [d for _, d in arrivals] == ['3', '4', '5', '6']  # 2.5 s offset skips 0, 1, 2
    gaps = [b - a for (a, _), (b, _) in zip(arrivals, arrivals[1:])]
    # Bag gaps 2, 2, 4 s at rate 10: 0.2, 0.2, 0.4 s, within scheduling jitter.
    for gap, want in zip(gaps, [0.2, 0.2, 0.4]):
        assert abs(gap - want) < 0.05, gaps
    # /clock: the bag time, non-decreasing, within the played span, at its rate (rosbag2's
    # --clock): 8.5 bag s at rate 10 are 0.85 s of wall time, 50 Hz of it ~43 ticks (fewer
    # when the machine is loaded: a late tick is not made up), not one per message on top
    assert clocks == sorted(clocks)
    assert T0 + 2_500_000_000 <= clocks[0] and clocks[-1] <= T0 + 11_000_000_000
    assert 15 <= len(clocks) <= 50, len(clocks)
    assert max(b - a for a, b in zip(clocks, clocks[1:])) < 1_500_000_000, clocks


def test_clock_before_the_messages_of_clock_topics(tmp_path: Path) -> None:
    bag = tmp_path / 'timed.mcap'
    _synthetic_bag(bag, [0.0, 1.0, 2.0, 3.0, 5.0, 7.0, 11.0])
    for topics in (['/test_bag/timed'], None):   # --clock-topics T, --clock-topics-all
        # (0.5 s after the played topic's subscriber has matched: the /clock one too)
        options = PlayOptions(rate=10.0, start_offset_s=2.5, clock=True, clock_rate_hz=5.0,
                              clock_topics=topics, wait_for_subscribers_s=20.0, delay_s=0.5)
        arrivals, clocks, result = _play_timed(bag, options)
        assert result['finished'] and [d for _, d in arrivals] == ['3', '4', '5', '6']
        assert clocks == sorted(clocks) and clocks[-1] == T0 + 11_000_000_000
        assert {T0 + s * 10**9 for s in (3, 5, 7, 11)} <= set(clocks)


def test_stop_event_ends_a_looping_play(tmp_path: Path) -> None:
    bag = tmp_path / 'loop.mcap'
    _synthetic_bag(bag, [0.0, 0.5, 1.0])
    thread, result = _play_in_thread(bag, PlayOptions(rate=5.0, loop=True))
    time.sleep(1.5)  # at least two passes (0.2 s each) have played
    result['stop'].set()
    thread.join(timeout=5)
    assert not thread.is_alive()
    assert result['finished'] is False and result['published'] >= 6


def test_record_all_picks_up_late_topics_and_sigterm_closes(tmp_path: Path) -> None:
    bag = tmp_path / 'all.mcap'
    pub = Ros('test_bag_all')
    try:
        early = pub.node.create_publisher(String, '/test_bag/early', RELIABLE)
        proc = _record(bag, ['--all'], pub, [early])
        late = pub.node.create_publisher(StepCommand, '/test_bag/late', RELIABLE)
        assert pub.spin_until(lambda: late.get_subscription_count() > 0, 20.0)
        for k in range(3):
            early.publish(String(data=str(k)))
            late.publish(StepCommand(step_index=k))
            pub.spin_until(lambda: False, 0.05)
        pub.spin_until(lambda: False, 0.5)
        _stop(proc, signal.SIGTERM)
    finally:
        pub.close()
    with BagReader(bag) as reader:
        counts = {t.name: t.count for t in reader.summary.topics}
    assert counts['/test_bag/early'] == 3 and counts['/test_bag/late'] == 3
    assert '/rosout' in counts  # --all also records the graph's own topics


def test_record_duration_stops_by_itself(tmp_path: Path) -> None:
    bag = tmp_path / 'timed_out.mcap'
    start = time.monotonic()
    proc = subprocess.run(['szn', 'bag', 'record', '-o', str(bag), '--duration', '1.0',
                           '--topics', '/test_bag/nobody'], capture_output=True, text=True,
                          timeout=30)
    assert proc.returncode == 0, proc.stderr
    assert time.monotonic() - start < 15
    assert 'never saw a publisher on /test_bag/nobody' in proc.stderr
    with BagReader(bag) as reader:
        assert reader.summary.message_count == 0


def test_damaged_bags_give_one_clear_error(tmp_path: Path) -> None:
    good = tmp_path / 'good.mcap'
    _synthetic_bag(good, [0.0, 1.0])
    (tmp_path / 'cut.mcap').write_bytes(good.read_bytes()[:-30])
    for command in (['info'], ['play', '--rate', '10']):
        proc = subprocess.run(['szn', 'bag', *command, str(tmp_path / 'cut.mcap')],
                              capture_output=True, text=True, timeout=30)
        assert proc.returncode == 1
        assert 'Traceback' not in proc.stderr
        assert 'truncated or corrupt' in proc.stderr and proc.stderr.count('\n') == 1
    proc = subprocess.run(['szn', 'bag', 'play', str(good), '--topics', '/not/there'],
                          capture_output=True, text=True, timeout=30)
    assert proc.returncode == 1 and '/test_bag/timed' in proc.stderr
    assert 'Traceback' not in proc.stderr


def test_record_use_sim_time_stamps_with_clock(tmp_path: Path) -> None:
    bag = tmp_path / 'sim.mcap'
    pub = Ros('test_bag_sim')
    sim = [1000 * 10**9 + k * 400_000_000 for k in range(4)]  # simulated touchdowns [ns]
    try:
        clock = pub.node.create_publisher(Clock, '/clock', QoSProfile(depth=10))
        chatter = pub.node.create_publisher(String, '/test_bag/sim', RELIABLE)
        proc = _record(bag, ['--use-sim-time', '--topics', '/test_bag/sim'], pub,
                       [clock, chatter])
        chatter.publish(String(data='before any clock'))  # no time on the bag's clock
        # the recorder must have taken it before the first /clock comes (a loaded machine
        # can leave both waiting in its executor, which may then take the clock first)
        pub.spin_until(lambda: False, 1.0)
        for k, t in enumerate(sim):
            clock.publish(Clock(clock=Time(sec=t // 10**9, nanosec=t % 10**9)))
            pub.spin_until(lambda: False, 0.1)
            chatter.publish(String(data=str(k)))
            pub.spin_until(lambda: False, 0.05)
        pub.spin_until(lambda: False, 0.3)
        _, err = _stop(proc, signal.SIGINT)
    finally:
        pub.close()
    assert 'dropped 1 messages received before the first /clock' in err
    with BagReader(bag) as reader:
        got = [(deserialize_message(d, String).data, t) for _, d, t, _ in reader.messages()]
    assert got == [(str(k), t) for k, t in enumerate(sim)]
    again = subprocess.run(['szn', 'bag', 'record', '-o', str(bag), '--topics', '/x'],
                           capture_output=True, text=True, timeout=30)
    assert again.returncode == 2 and 'exists' in again.stderr  # never overwritten silently


def _check_one_bad_topic(tmp_path: Path, topic: str, type_name: str, definition: str,
                         skipped_because: str, refused: str) -> None:
    """A bag with a good /ok topic and one bad ``topic``: playing everything skips the bad
    one (saying ``skipped_because``); asking for it by name is a BagError ``refused``."""
    bag = tmp_path / 'bad_topic.mcap'
    with BagWriter(bag) as writer:
        writer.add_topic('/ok', 'std_msgs/msg/String', message_definition('std_msgs/String'))
        writer.add_topic(topic, type_name, definition)
        writer.write('/ok', serialize_message(String(data='a')), T0)
        writer.write(topic, b'\x00\x01\x00\x00' + bytes(60), T0 + 1)
    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    try:
        with BagReader(bag) as reader:
            player = BagPlayer(reader, PlayOptions(), context=ctx)
            assert list(player.publishers_by_topic) == ['/ok']
            assert skipped_because in player.skipped[topic]
            player.destroy_node()
            with pytest.raises(BagError, match=refused):
                BagPlayer(reader, PlayOptions(topics=[topic]), context=ctx)
    finally:
        rclpy.shutdown(context=ctx)


def test_play_skips_topics_whose_type_is_not_installed(tmp_path: Path) -> None:
    _check_one_bad_topic(tmp_path, '/foreign', 'szn_not_installed_msgs/msg/Thing',
                         'float64 x\n', 'not an interface package', 'cannot play /foreign')


def test_definitions_compare_by_structure_not_by_comments() -> None:
    from szn_util.bag.definitions import definition_mismatch
    installed = message_definition('szn_msgs/LipState')
    assert definition_mismatch('szn_msgs/msg/LipState', installed) == ''
    # comments and spacing do not change the bytes
    reworded = installed.replace('# ', '#  note: ').replace('float64 x', 'float64   x')
    assert definition_mismatch('szn_msgs/LipState', reworded) == ''
    # a field the installed type has and the bag's lacks (LipState before side steps)
    old = '\n'.join(line for line in installed.splitlines()
                    if not line.startswith('float64 lateral_velocity'))
    why = definition_mismatch('szn_msgs/LipState', old)
    assert 'szn_msgs/LipState' in why and "installed has 'float64 lateral_velocity'" in why
    # constants are not in the bytes (PlannerStatus gained two status codes)
    assert definition_mismatch('szn_msgs/LipState', installed.replace(
        'uint8 STANCE_RIGHT = 1', 'uint8 STANCE_RIGHT = 1\nuint8 STANCE_NONE = 2')) == ''
    # a dependency that changed
    header = installed.replace('string frame_id', 'string frame')
    assert 'std_msgs/Header' in definition_mismatch('szn_msgs/LipState', header)


def test_installed_type_hash_is_the_graphs() -> None:
    from szn_util.bag.definitions import installed_type_hash
    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    try:
        node = rclpy.create_node('hash_probe', context=ctx)
        node.create_publisher(StepCommand, '/hash_probe', 1)
        info, = node.get_publishers_info_by_topic('/hash_probe')
        assert installed_type_hash('szn_msgs/msg/StepCommand') == str(info.topic_type_hash)
        assert installed_type_hash('std_msgs/String').startswith('RIHS01_')
        node.destroy_node()
    finally:
        rclpy.shutdown(context=ctx)


def test_play_refuses_topics_recorded_with_another_definition(tmp_path: Path) -> None:
    installed = message_definition('szn_msgs/LipState')
    old = '\n'.join(line for line in installed.splitlines()
                    if not line.startswith('float64 lateral_velocity'))
    _check_one_bad_topic(tmp_path, '/robot/lip_state', 'szn_msgs/msg/LipState', old,
                         'another definition', 'cannot play /robot/lip_state.*migrate')


SHIPPED_BAGS = Path(__file__).resolve().parents[2] / 'szn_bringup' / 'bags'


@pytest.mark.parametrize('bag', sorted(SHIPPED_BAGS.glob('*.mcap')), ids=lambda p: p.name)
def test_shipped_bags_match_the_installed_message_definitions(bag: Path) -> None:
    from szn_util.bag.definitions import definition_mismatch, installed_type_hash
    with BagReader(bag) as reader:
        topics = reader.summary.topics
        assert topics
        for t in topics:
            assert definition_mismatch(t.type, t.definition) == '', (bag.name, t.name)
    # every channel carries the installed type's hash, as rosbag2 writes it
    with bag.open('rb') as f:
        mcap = make_reader(f)
        summary = mcap.get_summary()
        records = [m for m in mcap.iter_metadata() if m.name == 'rosbag2']
    channels = {}
    for channel in summary.channels.values():
        schema = summary.schemas[channel.schema_id]
        assert channel.metadata.get('topic_type_hash') == installed_type_hash(schema.name), \
            (bag.name, channel.topic)
        assert 'reliability: ' in channel.metadata['offered_qos_profiles']
        channels[channel.topic] = (schema.name, summary.statistics.channel_message_counts.get(
            channel.id, 0), channel.metadata['topic_type_hash'])
    # and the rosbag2 record (what `ros2 bag info FILE` reads) lists the same topics,
    # counts and hashes, with the summary's message count, start and duration
    (record,) = records
    info = yaml.safe_load(record.metadata['serialized_metadata'])
    assert (info['version'], info['storage_identifier']) == (9, 'mcap'), bag.name
    listed = {e['topic_metadata']['name']: (
        e['topic_metadata']['type'], e['message_count'],
        e['topic_metadata']['type_description_hash']) for e in info['topics_with_message_count']}
    assert listed == channels, bag.name
    stats = summary.statistics
    assert info['message_count'] == stats.message_count
    assert info['starting_time']['nanoseconds_since_epoch'] == stats.message_start_time
    assert info['duration']['nanoseconds'] == stats.message_end_time - stats.message_start_time
    assert info['relative_file_paths'] == [bag.name]


def test_sigkilled_recorder_leaves_a_recoverable_bag(tmp_path: Path) -> None:
    bag = tmp_path / 'killed.mcap'
    pub = Ros('test_bag_kill')
    try:
        chatter = pub.node.create_publisher(String, '/test_bag/kill', RELIABLE)
        proc = _record(bag, ['--topics', '/test_bag/kill'], pub, [chatter])
        for k in range(4):
            chatter.publish(String(data=str(k)))
            pub.spin_until(lambda: False, 0.05)
        pub.spin_until(lambda: False, 1.6)  # > FLUSH_PERIOD_S: the chunk is on disk
        proc.kill()
        proc.communicate(timeout=20)
    finally:
        pub.close()
    plain = subprocess.run(['szn', 'bag', 'info', str(bag)], capture_output=True, text=True)
    assert plain.returncode == 1 and '--recover' in plain.stderr
    rec = subprocess.run(['szn', 'bag', 'info', '--recover', '--json', str(bag)],
                         capture_output=True, text=True)
    assert rec.returncode == 0 and 'recovered' in rec.stderr
    assert json.loads(rec.stdout)['topics'][0]['count'] == 4


def test_ctrl_c_stops_a_looping_play_cleanly(tmp_path: Path) -> None:
    bag = tmp_path / 'loop.mcap'
    _synthetic_bag(bag, [0.0, 0.1, 0.2])
    sub = Ros('test_bag_loop_listener')
    got: list = []
    sub.node.create_subscription(String, '/test_bag/timed', got.append, SENSOR)
    proc = _szn('bag', 'play', str(bag), '--loop', '--rate', '2')
    try:
        # past its start-up (however long the machine takes), a few passes of 0.1 s
        looped = sub.spin_until(lambda: len(got) >= 4, 60.0, proc)
    finally:
        sub.close()
    assert looped and proc.poll() is None, proc.communicate() if proc.poll() is not None \
        else got
    out, err = _stop(proc, signal.SIGINT)
    assert 'stopped, published' in err
    assert int(err.rsplit('published ', 1)[1].split()[0]) >= 3


def test_a_full_disk_ends_the_bag_readable_at_its_last_chunk(tmp_path: Path) -> None:
    """A file-size limit (as a full disk) while recording: one line, exit 1, and a bag
    that `mcap` and `szn bag info` read to its end without --recover."""
    import resource

    limit = 300_000                                       # [B]
    bag = tmp_path / 'full.mcap'
    pub = Ros('test_bag_full')
    rng = np.random.default_rng(0)
    try:
        chatter = pub.node.create_publisher(String, '/test_bag/full', RELIABLE)
        proc = subprocess.Popen(
            ['szn', 'bag', 'record', '-o', str(bag), '--compression', 'none', '--topics',
             '/test_bag/full'], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
            preexec_fn=lambda: resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit)))
        assert pub.spin_until(lambda: proc.poll() is not None
                              or chatter.get_subscription_count() > 0, 30.0)
        sent = []
        # 4 KB of text 25 times a second: the 1 s chunks fill the limit in about 3 s
        for k in range(250):
            if proc.poll() is not None:
                break
            sent.append(f'{k:05d}' + ''.join(rng.choice(list('abcdefgh'), 4000)))
            chatter.publish(String(data=sent[-1]))
            pub.spin_until(lambda: False, 0.04)
        _, err = proc.communicate(timeout=20)
    finally:
        pub.close()
    assert proc.returncode == 1, err
    assert 'Traceback' not in err
    lines = [line for line in err.splitlines() if line.startswith('szn bag record: error')]
    assert len(lines) == 1 and 'File too large' in lines[0] and 'incomplete' in lines[0], err
    kept = int(lines[0].split(' messages kept')[0].rsplit(' ', 1)[1])
    assert 0 < kept < len(sent)
    assert bag.stat().st_size <= limit
    with open(bag, 'rb') as f:                            # the reference reader, no errors
        got = [m.data for _, _, m in make_reader(f).iter_messages()]
    assert len(got) == kept
    with BagReader(bag) as reader:                        # no --recover needed
        assert reader.summary.message_count == kept
        texts = [deserialize_message(d, String).data for _, d, _, _ in reader.messages()]
    assert texts == sent[:kept]

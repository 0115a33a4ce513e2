"""Every szn_msgs message crosses real rclpy/DDS between two processes unchanged."""
import math
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest
import rclpy
from rclpy.serialization import deserialize_message, serialize_message

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from msg_publisher import QOS  # noqa: E402
from msg_samples import samples  # noqa: E402

MSG_DIR = HERE.parent / 'msg'


def test_every_message_has_a_sample() -> None:
    defined = {p.stem for p in MSG_DIR.glob('*.msg')}
    assert defined == set(samples()), 'add a sample for each new message in msg_samples.py'


@pytest.mark.parametrize('name', sorted(samples()))
def test_cdr_serialization_round_trip(name: str) -> None:
    msg = samples()[name]
    data = serialize_message(msg)
    assert len(data) > 4
    assert deserialize_message(data, type(msg)) == msg


@pytest.fixture(scope='module')
def received() -> dict[str, object]:
    """Start a publisher process and collect one message of each type over DDS."""
    # A private domain keeps parallel test runs on this machine from hearing each other.
    env = dict(os.environ, ROS_DOMAIN_ID=str(100 + os.getpid() % 100),
               ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST')
    os.environ.update(ROS_DOMAIN_ID=env['ROS_DOMAIN_ID'],
                      ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST')
    proc = subprocess.Popen([sys.executable, str(HERE / 'msg_publisher.py'), '--lifetime', '90'],
                            env=env)
    context = rclpy.Context()
    rclpy.init(context=context)
    node = rclpy.create_node('szn_msgs_roundtrip_subscriber', context=context)
    got: dict[str, object] = {}
    expected = samples()
    for name, msg in expected.items():
        node.create_subscription(type(msg), f'roundtrip/{name}',
                                 lambda m, n=name: got.setdefault(n, m), QOS)
    executor = rclpy.executors.SingleThreadedExecutor(context=context)
    executor.add_node(node)
    deadline = time.monotonic() + 60.0
    try:
        while len(got) < len(expected) and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.1)
            assert proc.poll() is None, f'publisher process exited with {proc.returncode}'
    finally:
        proc.terminate()
        proc.wait(timeout=10)
        executor.shutdown()
        node.destroy_node()
        rclpy.shutdown(context=context)
    return got


@pytest.mark.parametrize('name', sorted(samples()))
def test_message_received_over_dds_unchanged(received: dict, name: str) -> None:
    assert name in received, f'{name} was not received over DDS within 60 s'
    assert received[name] == samples()[name]


def test_field_values_survive_transport(received: dict) -> None:
    from szn_msgs.msg import PlannerStatus
    seq = received['ZonotopeSequence']
    assert seq.agent_id == 7 and seq.step_duration == pytest.approx(0.4)
    assert list(seq.zonotopes[1].center) == [1.4, 2.1]
    assert len(seq.zonotopes[0].generators) == 8
    tracks = received['PedestrianTrackArray']
    assert tracks.header.frame_id == 'world'
    assert list(tracks.tracks[0].history_valid)[:2] == [False, True]
    assert tracks.tracks[1].history[0].x == pytest.approx(3.5 - 0.44 * 7)
    status = received['PlannerStatus']
    assert status.status == PlannerStatus.STATUS_TIMEOUT
    assert status.fallback == PlannerStatus.FALLBACK_SHIFTED_PLAN
    assert math.isinf(status.min_pedestrian_clearance)
    assert list(status.cost_term_names) == ['terminal', 'social']
    cmd = received['StepCommand']
    assert (cmd.step_index, cmd.sagittal_velocity, cmd.heading_change) == (32, 0.7, -0.12)
    assert cmd.lip_state_stamp.nanosec == 400_000_000

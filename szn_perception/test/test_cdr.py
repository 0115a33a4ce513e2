"""The fast PoseArray reader agrees with rclpy's serialization, and refuses what it can't read."""
import math

import numpy as np
import pytest
from geometry_msgs.msg import Pose, PoseArray
from rclpy.serialization import serialize_message

from szn_perception.cdr import read_pose_array_xy


def _msg(frame_id: str, xy, sec=1_700_000_123, nanosec=987_654_321) -> PoseArray:
    msg = PoseArray(poses=[Pose() for _ in xy])
    msg.header.stamp.sec, msg.header.stamp.nanosec = sec, nanosec
    msg.header.frame_id = frame_id
    for pose, (x, y) in zip(msg.poses, xy):
        pose.position.x, pose.position.y, pose.position.z = x, y, 0.5
        pose.orientation.w = 1.0
    return msg


@pytest.mark.parametrize('frame_id', ['', 'w', 'wor', 'world', 'abcdefg', 'abcdefgh', 'mocap/'])
@pytest.mark.parametrize('n', [0, 1, 3, 200])
def test_reads_what_rclpy_writes(frame_id: str, n: int) -> None:
    xy = np.random.default_rng(n).normal(0, 5, (n, 2))
    if n:
        xy[0, 0] = math.nan
    got = read_pose_array_xy(serialize_message(_msg(frame_id, xy)))
    assert (got.sec, got.nanosec, got.frame_id) == (1_700_000_123, 987_654_321, frame_id)
    np.testing.assert_array_equal(got.xy, xy.reshape(-1, 2))


def test_refuses_truncated_or_foreign_buffers() -> None:
    data = serialize_message(_msg('world', [(1.0, 2.0), (3.0, 4.0)]))
    assert read_pose_array_xy(data[:-8]) is None                  # truncated
    assert read_pose_array_xy(b'\x00\x00' + data[2:]) is None     # big-endian CDR
    assert read_pose_array_xy(data[:10]) is None
    assert read_pose_array_xy(b'') is None

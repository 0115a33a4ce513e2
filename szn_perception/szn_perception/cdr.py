"""Fast read of a serialized geometry_msgs/PoseArray (CDR, little endian), ROS-free.

At 100 Hz with 30 poses, building the rclpy message objects (a Pose, a Point and a
Quaternion per detection) costs more than the tracking itself; the tracker needs only the
stamp, the frame and the x, y columns, which sit in the CDR buffer at fixed strides. Any
buffer this reader does not understand (another encapsulation, truncation) gives None, and
the caller falls back to rclpy's deserializer.
"""
from __future__ import annotations

import struct
from dataclasses import dataclass

import numpy as np

_CDR_LE = b'\x00\x01'        # encapsulation id of plain CDR, little endian
_POSE_DOUBLES = 7            # position x, y, z, orientation x, y, z, w [m, -]


@dataclass
class PoseArrayXY:
    """The parts of a PoseArray the tracker uses."""

    sec: int                 # header stamp, whole seconds [s]
    nanosec: int             # header stamp, nanoseconds [ns]
    frame_id: str
    xy: np.ndarray           # (n, 2) pose positions x, y [m]


def read_pose_array_xy(buffer: bytes) -> PoseArrayXY | None:
    """Stamp, frame and pose x, y of a serialized PoseArray; None if not plain CDR LE."""
    if len(buffer) < 20 or buffer[:2] != _CDR_LE:
        return None
    data = memoryview(buffer)[4:]      # alignment counts from the end of the 4-byte header
    sec, nanosec, n_chars = struct.unpack_from('<iII', data, 0)
    end = 12 + n_chars                 # the string's length includes its NUL
    if n_chars < 1 or end + 4 > len(data):
        return None
    frame_id = bytes(data[12:end - 1]).decode('utf-8', 'replace')
    offset = (end + 3) & ~3
    (count,) = struct.unpack_from('<I', data, offset)
    offset = (offset + 4 + 7) & ~7     # a Pose starts with a double
    if count == 0:
        return PoseArrayXY(sec, nanosec, frame_id, np.zeros((0, 2)))
    if offset + 8 * _POSE_DOUBLES * count > len(data):
        return None
    poses = np.frombuffer(data, dtype='<f8', count=_POSE_DOUBLES * count, offset=offset)
    return PoseArrayXY(sec, nanosec, frame_id,
                       poses.reshape(count, _POSE_DOUBLES)[:, :2].astype(np.float64))

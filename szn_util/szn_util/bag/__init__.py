"""MCAP bags in the rosbag2 layout, ROS-free: message definitions, QoS metadata, reading,
writing, summaries and playback timing. The rclpy recorder and player live in
``szn_util.bag.ros``; the `szn bag` command in ``szn_cli.bag_cmd``.
"""


class BagError(Exception):
    """A bag cannot be read, written or interpreted; the message says why, for the user."""

"""The robot state of one joint-state and odometry message pair (ROS messages in, the
ROS-free :class:`~szn_description.robot.RobotState` out)."""
from __future__ import annotations

import numpy as np
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState

from szn_description.robot import base_rotation, RobotState
from szn_util.stamps import to_seconds

from .controller import JOINT_NAMES


def robot_state(js: JointState, od: Odometry) -> tuple[RobotState | None, str]:
    """The state of ``js`` and ``od`` when they carry one stamp, and a problem to warn
    about ('' when none): (None, '') for two stamps (the pair is not complete yet), (None,
    why) for missing joints or a non-finite or invalid state."""
    if js.header.stamp != od.header.stamp:
        return None, ''
    try:
        index = {n: i for i, n in enumerate(js.name)}
        order = [index[n] for n in JOINT_NAMES]
        q = np.asarray(js.position, float)[order]
        dq = np.asarray(js.velocity, float)[order]
    except (KeyError, IndexError):
        return None, 'joint_states lacks some joints of the model'
    pose, tw = od.pose.pose, od.twist.twist
    quat = np.array([pose.orientation.w, pose.orientation.x, pose.orientation.y,
                     pose.orientation.z])
    pos = np.array([pose.position.x, pose.position.y, pose.position.z])
    v_body = np.array([tw.linear.x, tw.linear.y, tw.linear.z])
    w_body = np.array([tw.angular.x, tw.angular.y, tw.angular.z])
    values = np.concatenate([q, dq, quat, pos, v_body, w_body])
    if not np.all(np.isfinite(values)) or abs(np.linalg.norm(quat) - 1.0) > 1e-3:
        return None, 'non-finite or invalid robot state: no command sent'
    return RobotState(t=to_seconds(js.header.stamp), base_pos=pos, base_quat=quat,
                      base_linvel=base_rotation(quat) @ v_body, base_angvel=w_body,
                      q=q, dq=dq), ''

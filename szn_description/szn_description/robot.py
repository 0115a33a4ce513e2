"""The Digit-like robot's description (ROS-free): the MuJoCo model (MJCF), its joint, site
and body names in the order every joint array of the stack uses, the standing pose, and
``RobotState``, what the robot's sensors give (joint encoders, torso pose and twist, foot
contact forces), the same from the simulator (``szn_sim.digit_sim``, the ``digit_bridge``
node) and from a real robot's drivers.

As in ROS robot description packages, the model is also installed to
``share/szn_description/models/digit_like.xml`` for tools outside Python.
"""
from __future__ import annotations

import math
import os
from dataclasses import dataclass, field

import mujoco
import numpy as np

MODEL_FILE = os.path.join(os.path.dirname(__file__), 'models', 'digit_like.xml')

# Actuated joints, in the order of every joint array in this stack.
LEG_JOINTS = ('hip_roll', 'hip_yaw', 'hip_pitch', 'knee', 'ankle_pitch', 'ankle_roll')
JOINT_NAMES = tuple(f'{side}_{j}' for side in ('left', 'right') for j in LEG_JOINTS)
FOOT_SITES = ('left_foot', 'right_foot')
FOOT_BODIES = ('left_foot_link', 'right_foot_link')
CONTACT_FORCE_THRESHOLD = 30.0   # [N] normal force above which a foot counts as in contact
STANDING_HIP_HEIGHT = 0.88       # [m] hip pitch axes above the ground when standing
STANCE_WIDTH = 0.40              # [m] lateral foot spacing of the standing pose


def load_model(path: str | None = None) -> mujoco.MjModel:
    """Load the MJCF model (the packaged one by default)."""
    return mujoco.MjModel.from_xml_path(path or MODEL_FILE)


def base_rotation(quat) -> np.ndarray:
    """Rotation matrix of a (w, x, y, z) quaternion (torso to world)."""
    out = np.zeros(9)
    mujoco.mju_quat2Mat(out, np.asarray(quat, float))
    return out.reshape(3, 3)


def standing_joint_positions(hip_height: float = STANDING_HIP_HEIGHT,
                             width: float = STANCE_WIDTH) -> np.ndarray:
    """Joint angles [rad] of a symmetric standing pose with flat feet ``width`` apart."""
    hip_y, thigh, shin, sole = 0.12, 0.45, 0.45, 0.05     # model dimensions [m]
    lateral = width / 2.0 - hip_y
    drop = hip_height - sole
    roll = math.atan2(lateral, drop)
    leg = math.hypot(lateral, drop)
    half = math.acos(min(leg / (thigh + shin), 1.0))     # thigh = shin: symmetric knee
    left = [roll, 0.0, -half, 2.0 * half, -half, -roll]
    right = [-roll, 0.0, -half, 2.0 * half, -half, roll]
    return np.array(left + right)


@dataclass
class RobotState:
    """What the robot's sensors give at one instant (SI units; world frame unless noted)."""

    t: float                      # time [s]
    base_pos: np.ndarray          # torso (base_link) position [m]
    base_quat: np.ndarray         # torso orientation, (w, x, y, z) [-]
    base_linvel: np.ndarray       # torso linear velocity in the world frame [m/s]
    base_angvel: np.ndarray       # torso angular velocity in the base_link frame [rad/s]
    q: np.ndarray                 # joint positions, JOINT_NAMES order [rad]
    dq: np.ndarray                # joint velocities [rad/s]
    foot_force: np.ndarray = field(default_factory=lambda: np.zeros((2, 3)))  # [N], world
    foot_contact: np.ndarray = field(default_factory=lambda: np.zeros(2, bool))

    def qpos(self) -> np.ndarray:
        """MuJoCo qpos (free joint then the joints)."""
        return np.concatenate([self.base_pos, self.base_quat, self.q])

    def qvel(self) -> np.ndarray:
        """MuJoCo qvel (world linear, body angular, joints)."""
        return np.concatenate([self.base_linvel, self.base_angvel, self.dq])

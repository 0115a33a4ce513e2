"""Model-based quantities for the controller, computed with MuJoCo on the controller's own
data (never the simulator's): CoM and centroidal momentum, bias forces, foot Jacobians,
and numerical leg inverse kinematics in the torso frame."""
from __future__ import annotations

import mujoco
import numpy as np

from szn_description.robot import FOOT_SITES, JOINT_NAMES, RobotState, load_model


def quat_to_mat(q) -> np.ndarray:
    """Rotation matrix of a (w, x, y, z) quaternion."""
    out = np.zeros(9)
    mujoco.mju_quat2Mat(out, np.asarray(q, float))
    return out.reshape(3, 3)


def yaw_of(R: np.ndarray) -> float:
    """Heading of a rotation: the angle of its x axis projected on the ground [rad]."""
    return float(np.arctan2(R[1, 0], R[0, 0]))


def rot_z(yaw: float) -> np.ndarray:
    """Rotation about the world z axis."""
    c, s = np.cos(yaw), np.sin(yaw)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def rotation_error(R_target: np.ndarray, R: np.ndarray) -> np.ndarray:
    """Axis-angle vector (frame of R's parent) that rotates R onto R_target."""
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, (R_target @ R.T).reshape(-1))
    vel = np.zeros(3)
    mujoco.mju_quat2Vel(vel, quat, 1.0)
    return vel


class RobotModel:
    """The controller's model of the robot: whole-body terms and leg IK."""

    def __init__(self, model_path: str | None = None):
        self.model = load_model(model_path)
        self.data = mujoco.MjData(self.model)      # mirrors the measured state
        self.ik_data = mujoco.MjData(self.model)   # torso fixed at the origin, for IK
        m = self.model
        self.mass = float(m.body_subtreemass[m.body('base_link').id])
        self.base = m.body('base_link').id
        self.sites = [m.site(s).id for s in FOOT_SITES]
        self.qadr = np.array([m.joint(j).qposadr[0] for j in JOINT_NAMES])
        self.vadr = np.array([m.joint(j).dofadr[0] for j in JOINT_NAMES])
        self.leg_q = [self.qadr[:6], self.qadr[6:]]
        self.leg_v = [self.vadr[:6], self.vadr[6:]]
        self.lower = m.jnt_range[[m.joint(j).id for j in JOINT_NAMES], 0]
        self.upper = m.jnt_range[[m.joint(j).id for j in JOINT_NAMES], 1]
        self.ik_data.qpos[:7] = (0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0)   # torso at the origin
        self._jacp = np.zeros((3, m.nv))
        self._jacr = np.zeros((3, m.nv))
        self.bias = np.zeros(m.nv)

    def update(self, state: RobotState) -> None:
        """Load the measured state and compute positions, CoM, momentum and bias forces."""
        m, d = self.model, self.data
        d.qpos[:] = state.qpos()
        d.qvel[:] = state.qvel()
        mujoco.mj_kinematics(m, d)
        mujoco.mj_comPos(m, d)
        mujoco.mj_comVel(m, d)
        mujoco.mj_subtreeVel(m, d)
        mujoco.mj_rne(m, d, 0, self.bias)     # gravity + Coriolis [N m]

    # measured whole-body quantities (after update)
    def com(self) -> np.ndarray:
        """CoM position [m]."""
        return self.data.subtree_com[self.base].copy()

    def com_vel(self) -> np.ndarray:
        """CoM velocity [m/s]."""
        return self.data.subtree_linvel[self.base].copy()

    def angmom(self) -> np.ndarray:
        """Angular momentum about the CoM [kg m^2/s]."""
        return self.data.subtree_angmom[self.base].copy()

    def foot_pose(self, side: int) -> tuple[np.ndarray, np.ndarray]:
        """World position [m] and rotation of a foot frame (sole, below the ankle)."""
        sid = self.sites[side]
        return self.data.site_xpos[sid].copy(), self.data.site_xmat[sid].reshape(3, 3).copy()

    def foot_jacobian(self, side: int) -> np.ndarray:
        """3 x nv translational Jacobian of a foot frame (world)."""
        mujoco.mj_jacSite(self.model, self.data, self._jacp, None, self.sites[side])
        return self._jacp.copy()

    def leg_ik(self, side: int, p_rel: np.ndarray, R_rel: np.ndarray, q0: np.ndarray,
               v_rel: np.ndarray, w_rel: np.ndarray, iterations: int = 3):
        """Joint positions and velocities of one leg that put its foot frame at (p_rel,
        R_rel) in the torso frame moving at (v_rel, w_rel), by damped Gauss-Newton from q0.

        Returns (q [rad], dq [rad/s], position residual [m])."""
        m, d = self.model, self.ik_data
        qa, va = self.leg_q[side], self.leg_v[side]
        lo, hi = self.lower[6 * side:6 * side + 6], self.upper[6 * side:6 * side + 6]
        d.qpos[qa] = q0
        sid = self.sites[side]
        J = np.zeros((6, 6))
        for _ in range(iterations + 1):
            mujoco.mj_kinematics(m, d)
            mujoco.mj_comPos(m, d)
            err = np.concatenate([p_rel - d.site_xpos[sid],
                                  rotation_error(R_rel, d.site_xmat[sid].reshape(3, 3))])
            mujoco.mj_jacSite(m, d, self._jacp, self._jacr, sid)
            J[:3], J[3:] = self._jacp[:, va], self._jacr[:, va]
            if _ == iterations:
                break
            step = np.linalg.solve(J.T @ J + 1e-4 * np.eye(6), J.T @ err)
            d.qpos[qa] = np.clip(d.qpos[qa] + step, lo, hi)
        dq = np.linalg.solve(J.T @ J + 1e-4 * np.eye(6), J.T @ np.concatenate([v_rel, w_rel]))
        return d.qpos[qa].copy(), dq, float(np.linalg.norm(err[:3]))

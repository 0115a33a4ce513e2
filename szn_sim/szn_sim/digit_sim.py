"""The Digit-like robot's simulation core (ROS-free).

``DigitSim`` owns the physics of the :mod:`szn_description.robot` model (2 kHz) and a
motor-driver-like joint servo: per joint, ``tau = effort + kp (position - q) + kd
(velocity - dq)``, held between commands and clipped to the motor torque limits; its
:meth:`DigitSim.state` is the ``RobotState`` the ``digit_bridge`` node publishes.
"""
from __future__ import annotations

import mujoco
import numpy as np

from szn_description.robot import (CONTACT_FORCE_THRESHOLD, FOOT_BODIES, JOINT_NAMES,
                                   RobotState, STANDING_HIP_HEIGHT, load_model,
                                   standing_joint_positions)

from .spawn import SPAWN_XY, SPAWN_YAW


class DigitSim:
    """MuJoCo physics with a held per-joint torque + PD servo, stepped at the model timestep."""

    def __init__(self, model_path: str | None = None):
        self.model = load_model(model_path)
        self.data = mujoco.MjData(self.model)
        self.n = len(JOINT_NAMES)
        self.dt = float(self.model.opt.timestep)
        self._qadr = np.array([self.model.joint(j).qposadr[0] for j in JOINT_NAMES])
        self._vadr = np.array([self.model.joint(j).dofadr[0] for j in JOINT_NAMES])
        self._act = np.array([self.model.actuator(j).id for j in JOINT_NAMES])
        self.torque_limit = self.model.actuator_ctrlrange[self._act, 1].copy()
        self._base = self.model.body('base_link').id
        self._foot_bodies = [self.model.body(b).id for b in FOOT_BODIES]
        self._push_force = np.zeros(3)
        self._push_until = -1.0
        self.saturated_ticks = 0      # physics ticks where any joint hit its torque limit
        self.ticks = 0
        self.reset()

    # -- commands ---------------------------------------------------------------------
    def reset(self, joint_positions: np.ndarray | None = None) -> None:
        """Standing pose, at rest, soles on the ground; commands cleared (damping only)."""
        mujoco.mj_resetData(self.model, self.data)
        q = standing_joint_positions() if joint_positions is None else joint_positions
        self.data.qpos[:3] = (*SPAWN_XY, STANDING_HIP_HEIGHT)
        # the heading as a quaternion (w, x, y, z) about +z
        self.data.qpos[3:7] = (np.cos(SPAWN_YAW / 2), 0.0, 0.0, np.sin(SPAWN_YAW / 2))
        self.data.qpos[self._qadr] = q
        mujoco.mj_forward(self.model, self.data)
        self.effort = np.zeros(self.n)
        self.position = np.array(q, float)
        self.velocity = np.zeros(self.n)
        self.kp = np.zeros(self.n)
        self.kd = np.full(self.n, 5.0)

    def command(self, effort, position, velocity, kp, kd) -> None:
        """Hold a new joint command (arrays in JOINT_NAMES order; SI units)."""
        arrays = [np.asarray(a, float).reshape(self.n) for a in
                  (effort, position, velocity, kp, kd)]
        if not all(np.all(np.isfinite(a)) for a in arrays):
            raise ValueError('joint command contains NaN or inf')
        self.effort, self.position, self.velocity, self.kp, self.kd = arrays

    def damp(self, kd: float) -> None:
        """Stale-command fallback: pure joint damping [N m s/rad], no torque, no stiffness."""
        self.effort = np.zeros(self.n)
        self.kp = np.zeros(self.n)
        self.velocity = np.zeros(self.n)
        self.kd = np.full(self.n, kd)

    def push(self, impulse, duration: float = 0.1) -> None:
        """Apply ``impulse`` [N s] (world vector) to the torso spread over ``duration`` [s]."""
        self._push_force = np.asarray(impulse, float) / duration
        self._push_until = self.data.time + duration

    # -- physics ----------------------------------------------------------------------
    def step(self, n: int = 1) -> None:
        """Advance ``n`` physics ticks, applying the held servo law at every tick."""
        d = self.data
        for _ in range(n):
            q = d.qpos[self._qadr]
            dq = d.qvel[self._vadr]
            tau = self.effort + self.kp * (self.position - q) + self.kd * (self.velocity - dq)
            if np.any(np.abs(tau) >= self.torque_limit):
                self.saturated_ticks += 1
            d.ctrl[self._act] = np.clip(tau, -self.torque_limit, self.torque_limit)
            d.xfrc_applied[self._base, :3] = (self._push_force if d.time < self._push_until
                                              else 0.0)
            mujoco.mj_step(self.model, d)
            self.ticks += 1

    def foot_forces(self) -> np.ndarray:
        """Total contact force [N] on each foot from the ground, world frame (2 x 3)."""
        m, d = self.model, self.data
        out = np.zeros((2, 3))
        f6 = np.zeros(6)
        for i in range(d.ncon):
            con = d.contact[i]
            for side, body in enumerate(self._foot_bodies):
                b1, b2 = m.geom_bodyid[con.geom1], m.geom_bodyid[con.geom2]
                if body not in (b1, b2):
                    continue
                mujoco.mj_contactForce(m, d, i, f6)
                frame = con.frame.reshape(3, 3)
                f = frame.T @ f6[:3]           # force on geom2 from geom1, world frame
                out[side] += f if body == b2 else -f
        return out

    def state(self) -> RobotState:
        """The sensor view of the current instant."""
        d = self.data
        forces = self.foot_forces()
        return RobotState(
            t=float(d.time), base_pos=d.qpos[:3].copy(), base_quat=d.qpos[3:7].copy(),
            base_linvel=d.qvel[:3].copy(), base_angvel=d.qvel[3:6].copy(),
            q=d.qpos[self._qadr].copy(), dq=d.qvel[self._vadr].copy(),
            foot_force=forces, foot_contact=forces[:, 2] > CONTACT_FORCE_THRESHOLD)

    def com(self) -> tuple[np.ndarray, np.ndarray]:
        """Whole-body CoM position [m] and velocity [m/s] (ground truth)."""
        mujoco.mj_subtreeVel(self.model, self.data)
        return (self.data.subtree_com[self._base].copy(),
                self.data.subtree_linvel[self._base].copy())

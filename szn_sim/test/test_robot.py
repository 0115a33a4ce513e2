"""The DigitSim servo core on the Digit-like model."""
import math

import mujoco
import numpy as np
import pytest

from szn_description.robot import JOINT_NAMES, STANCE_WIDTH, standing_joint_positions
from szn_sim.digit_sim import DigitSim


def test_standing_pose_com_and_feet() -> None:
    sim = DigitSim()
    com, _ = sim.com()
    assert com[2] == pytest.approx(0.95, abs=0.01)        # Digit's standing CoM height
    left = sim.data.site('left_foot').xpos
    right = sim.data.site('right_foot').xpos
    assert left[1] - right[1] == pytest.approx(STANCE_WIDTH, abs=1e-6)
    assert abs(left[2]) < 1e-6 and abs(right[2]) < 1e-6  # soles on the ground
    np.testing.assert_allclose(sim.state().q, standing_joint_positions())


def test_servo_applies_the_held_pd_law_and_clips() -> None:
    sim = DigitSim()
    n = len(JOINT_NAMES)
    q = sim.state().q
    kp = np.zeros(n)
    kp[3] = 100.0                                          # left knee only
    position = q.copy()
    position[3] += 0.1
    effort = np.zeros(n)
    effort[4] = 1000.0                                     # beyond the 42 N m ankle limit
    sim.command(effort, position, np.zeros(n), kp, np.zeros(n))
    sim.step(1)
    ctrl = sim.data.ctrl
    assert ctrl[3] == pytest.approx(100.0 * 0.1, rel=1e-6)
    assert ctrl[4] == pytest.approx(42.0)
    assert sim.saturated_ticks == 1
    sim.step(1)                                            # held between commands
    assert ctrl[4] == pytest.approx(42.0)


def test_servo_refuses_nan_and_damps() -> None:
    sim = DigitSim()
    n = len(JOINT_NAMES)
    bad = np.zeros(n)
    bad[0] = math.nan
    with pytest.raises(ValueError, match='NaN'):
        sim.command(bad, np.zeros(n), np.zeros(n), np.zeros(n), np.zeros(n))
    sim.damp(3.0)
    assert np.all(sim.kp == 0) and np.all(sim.kd == 3.0) and np.all(sim.effort == 0)


def test_push_changes_momentum_by_the_impulse() -> None:
    sim = DigitSim()
    sim.data.qpos[2] += 1.0                                # in the air: only gravity acts
    mujoco.mj_forward(sim.model, sim.data)
    sim.push([6.0, 0.0, 0.0], duration=0.1)
    sim.step(int(0.1 / sim.dt) + 2)
    _, vel = sim.com()
    assert vel[0] * 48.0 == pytest.approx(6.0, rel=0.02)


def test_foot_forces_carry_the_weight() -> None:
    sim = DigitSim()
    n = len(JOINT_NAMES)
    q = sim.state().q
    sim.command(np.zeros(n), q, np.zeros(n), np.full(n, 300.0), np.full(n, 10.0))
    sim.step(200)
    f = sim.foot_forces()
    assert f[:, 2].sum() == pytest.approx(48.0 * 9.81, rel=0.2)
    assert np.all(sim.state().foot_contact)

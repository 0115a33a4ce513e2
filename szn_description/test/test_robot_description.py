"""The Digit-like MJCF model of szn_description: public Digit facts, the joint order every
joint array uses, and the installed copy ROS tools find."""
from pathlib import Path

import mujoco
import pytest

from szn_description.robot import FOOT_SITES, JOINT_NAMES, load_model, MODEL_FILE


def test_model_matches_public_digit_facts() -> None:
    m = load_model()
    assert sum(m.body_mass) == pytest.approx(48.0, abs=0.5)
    assert m.opt.timestep == 0.0005
    assert m.opt.integrator == mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    assert m.opt.solver == mujoco.mjtSolver.mjSOL_NEWTON
    assert m.opt.cone == mujoco.mjtCone.mjCONE_ELLIPTIC
    limits = {m.actuator(i).name: m.actuator_ctrlrange[i, 1] for i in range(m.nu)}
    for side in ('left', 'right'):
        assert limits[f'{side}_hip_roll'] == pytest.approx(126.7)
        assert limits[f'{side}_hip_yaw'] == pytest.approx(79.2)
        assert limits[f'{side}_hip_pitch'] == pytest.approx(216.9)
        assert limits[f'{side}_knee'] == pytest.approx(231.3)
        assert limits[f'{side}_ankle_pitch'] == pytest.approx(42.0)
    # only the sole spheres touch the floor, with torsional friction and mu >= 0.8
    floor = m.geom('floor').id
    ct, ca = m.geom_contype, m.geom_conaffinity
    touching = [g for g in range(m.ngeom) if g != floor
                and (ct[g] & ca[floor] or ct[floor] & ca[g])
                and m.geom_type[g] == mujoco.mjtGeom.mjGEOM_SPHERE]
    assert len(touching) == 8
    assert all(m.geom_condim[g] == 4 and m.geom_friction[g, 0] >= 0.8 for g in touching)


def test_joint_names_are_the_models_actuated_joints_in_order() -> None:
    m = load_model()
    assert tuple(m.joint(i).name for i in range(1, m.njnt)) == JOINT_NAMES
    assert tuple(m.actuator(i).name for i in range(m.nu)) == JOINT_NAMES
    for site in FOOT_SITES:
        m.site(site)                                    # raises if the model lacks it


def test_the_model_is_installed_where_ros_tools_look() -> None:
    from ament_index_python.packages import get_package_share_directory
    share = Path(get_package_share_directory('szn_description'))
    installed = share / 'models' / 'digit_like.xml'
    assert installed.read_bytes() == Path(MODEL_FILE).read_bytes()

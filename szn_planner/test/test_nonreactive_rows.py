"""The nominal plan's first steps clear of where a person goes who ignores the robot
(szn_planner.mpc.nonreactive_rows)."""
import numpy as np
import pytest

from szn_planner.mpc.config import MpcConfig
from szn_planner.mpc.nonreactive_rows import NOMINAL
from szn_planner.mpc.planner import StepPlanner
from szn_planner.mpc.scene import EgoState, Pedestrians, STATUS_OK
from szn_planner.networks.shipped import resolve
from szn_planner.networks.weights import load_weights
from szn_planner.nonreactive import calibrate
from szn_planner.pipeline import robot_lip

GOAL = np.array([8.0, 0.0])
T = 0.4


@pytest.fixture(scope='module')
def nets():
    return load_weights(resolve('esn'))[1], load_weights(resolve('ppn'))[1]


def planner(nets, mode: str, steps: int) -> StepPlanner:
    cfg = MpcConfig(lip=robot_lip('envelope'), mode=mode, time_budget=10.0,
                    route_clearance=0.0, nonreactive_steps=steps)
    return StepPlanner(cfg, nets[0], nets[1])


def crossing() -> Pedestrians:
    """A person 0.9 m ahead and 1.0 m to the right walking left across the robot's line
    at 1.2 m/s, whose predicted (PPN) sets say they yield: they wait 2.3 m to the right."""
    now, velocity = np.array([0.9, -1.0]), np.array([0.0, 1.2])
    hist = now + np.outer(np.arange(-7, 1), velocity) * T
    gens = np.zeros((1, 7, 2, 4))
    gens[..., 0, 0] = gens[..., 1, 1] = 0.2
    centers = np.tile([0.9, -2.3], (7, 1))[None]
    return Pedestrians(np.array([3]), hist[None], centers, gens, centers[:, -1].copy())


def walked_into(plan, peds: Pedestrians, steps: int) -> float:
    """How far the plan's first ``steps`` touchdowns enter the non-reactive discs grown
    by 0.5 m [m] (0: clear)."""
    times = T * np.arange(1, steps + 1)
    centers, radii = NOMINAL.discs(peds.history, times)
    dist = np.linalg.norm(plan.states[1:steps + 1, :2] - centers[0], axis=1)
    return float(np.max(np.maximum(radii + 0.5 - dist, 0.0)))


@pytest.mark.parametrize('mode', ['decoupled', 'dcbf'])
def test_a_person_who_does_not_yield_is_not_walked_into(nets, mode) -> None:
    peds, ego = crossing(), EgoState(0.0, 0.0, 0.6, 0.0)
    trusting = planner(nets, mode, 0).solve(ego, GOAL, peds)
    assert trusting.status == STATUS_OK
    # trusting the sets, the robot walks on into the person's straight walk
    assert walked_into(trusting, peds, 2) > 0.1, trusting.states[:3]
    wary = planner(nets, mode, 2).solve(ego, GOAL, peds)
    assert wary.status == STATUS_OK, wary.message
    # the first step's rows are hard, the second's soft (hard_steps 1): it slows down
    assert walked_into(wary, peds, 1) < 1e-3, wary.states[:3]
    assert walked_into(wary, peds, 2) < 0.5 * walked_into(trusting, peds, 2)
    assert wary.states[2, 2] < trusting.states[2, 2] - 0.2


def test_the_nominal_profile_is_the_90_percent_calibration() -> None:
    from szn_planner.cli.common import default_data_dir
    from szn_planner.data.eth_ucy import load_split
    val, _ = load_split(default_data_dir(), 'univ', 'val')
    assert calibrate(val.past, val.future, 0.9) == NOMINAL

"""A solve's budget (szn_planner.mpc.budget): wall time on the robot, simulated time at the
simulation's pace with use_sim_time (issue 24 item 3: the 0.2 s wall-clock budget timed
out every solve of a lockstep run on a loaded machine), and a stop request that ends a
solve at once (issue 23 item 10: szn_mpc needed SIGKILL at a stop)."""
import math
import time

import numpy as np
import pytest

from szn_planner.mpc.budget import SolveBudget, SolveBudgets, wall_budget
from szn_planner.mpc.config import MpcConfig
from szn_planner.mpc.planner import StepPlanner
from szn_planner.mpc.scene import EgoState, Pedestrians, STATUS_OK, STATUS_TIMEOUT
from szn_planner.networks.shipped import resolve
from szn_planner.networks.weights import load_weights

GOAL = np.array([6.0, 0.0])
EGO = EgoState(0.0, 0.0, 0.3, 0.0)


@pytest.fixture(scope='module')
def esn():
    return load_weights(resolve('esn'))[1]


def test_wall_budget_follows_the_pace_of_the_simulated_step() -> None:
    assert wall_budget(0.2) == 0.2                                  # wall time: itself
    assert wall_budget(0.2, None, None, 5.0) == 0.2                 # no pace measured yet
    assert wall_budget(0.2, 0.4, 0.4, 5.0) == pytest.approx(0.2)    # real time
    assert wall_budget(0.2, 0.4, 2.0, 5.0) == pytest.approx(1.0)    # 5x slower than real
    assert wall_budget(0.2, 0.4, 0.1, 5.0) == 0.2                   # faster: never less
    assert wall_budget(0.2, 0.4, 100.0, 5.0) == 5.0                 # a world that stands
    assert wall_budget(0.2, 0.0, 1.0, 5.0) == 0.2                   # no simulated step
    with pytest.raises(ValueError, match='> 0'):
        SolveBudget(0.0)


def test_budgets_measure_the_pace_between_touchdowns() -> None:
    b = SolveBudgets(sim_time=True)
    assert b.budget(0.2, 5.0).seconds == 0.2
    b.touchdown(3_000_000_000, wall=10.0)
    b.touchdown(3_400_000_000, wall=11.2)        # 0.4 s simulated in 1.2 s of wall time
    assert b.pace == pytest.approx((0.4, 1.2))
    budget = b.budget(0.2, 5.0)
    assert budget.seconds == pytest.approx(0.6)
    assert 'simulated time' in budget.label
    assert SolveBudgets(sim_time=False).budget(0.2, 5.0).seconds == 0.2


def test_a_slow_simulation_gives_the_solve_more_wall_time(esn) -> None:
    # the least budget szn_mpc allows times a wall-clock solve out ...
    p = StepPlanner(MpcConfig(time_budget=1e-3), esn)
    assert p.solve(EGO, GOAL, Pedestrians.empty(),
                   budget=SolveBudgets(sim_time=False).budget(1e-3, 5.0)).status \
        == STATUS_TIMEOUT
    # ... and not a simulated one in a world whose clock has nearly stood still (a
    # lockstep world waiting for the planner): 1 ms simulated in 2 s of wall time
    b = SolveBudgets(sim_time=True)
    b.touchdown(0, wall=0.0)
    b.touchdown(1_000_000, wall=2.0)
    p.reset()
    plan = p.solve(EGO, GOAL, Pedestrians.empty(), budget=b.budget(1e-3, 5.0))
    assert plan.status == STATUS_OK, plan.message


def test_a_stop_request_ends_a_solve_at_its_next_iteration(esn) -> None:
    asked = []

    def stop() -> bool:
        asked.append(time.perf_counter())
        return True

    p = StepPlanner(MpcConfig(time_budget=10.0, max_iterations=100), esn)
    t0 = time.perf_counter()
    plan = p.solve(EGO, GOAL, Pedestrians.empty(), budget=SolveBudget(10.0, stop))
    assert asked and time.perf_counter() - t0 < 5.0
    assert plan.status == STATUS_TIMEOUT and 'stopping' in plan.message, plan.message
    assert all(math.isfinite(v) for v in (plan.next_velocity, plan.heading_change))

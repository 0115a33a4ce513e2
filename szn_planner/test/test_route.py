"""The route around standing pedestrians (szn_planner.mpc.route): stable from one solve to
the next, and a way on from wherever the robot stands."""
from __future__ import annotations

import numpy as np

from szn_planner.mpc.config import MpcConfig
from szn_planner.mpc.route import local_goal, RouteMemory, standing
from szn_planner.mpc.scene import Pedestrians

GOAL = np.array([6.0, 0.0])
GROUP = np.array([[2.0, -0.2], [2.0, 0.2], [2.3, 0.0]])   # straight ahead, symmetric


def people(positions, speeds=None) -> Pedestrians:
    """Pedestrians at ``positions`` (K, 2), predicted to walk +x at ``speeds`` [m/s]."""
    pts = np.asarray(positions, float)
    k = len(pts)
    v = np.zeros(k) if speeds is None else np.asarray(speeds, float)
    centers = pts[:, None] + np.outer(v * 0.4, [1.0, 0.0])[:, None] * np.arange(7)[None, :, None]
    return Pedestrians(np.arange(k), np.repeat(pts[:, None], 8, axis=1), centers,
                       np.zeros((k, 7, 2, 4)), centers[:, -1].copy())


def sides_under_noise(memory: RouteMemory | None, solves: int = 40) -> list[float]:
    """The side (sign of y) of the local goal in consecutive solves from the same start,
    the group's positions with 2 cm of tracking noise."""
    cfg, rng = MpcConfig(), np.random.default_rng(0)
    return [float(np.sign(local_goal(cfg, [0.0, 0.0], GOAL,
                                     people(GROUP + 0.02 * rng.standard_normal(GROUP.shape)),
                                     memory)[1]))
            for _ in range(solves)]


def test_the_route_keeps_its_side_of_a_group_under_tracking_noise() -> None:
    # both ways round the group are equally long: without a memory the noise alone
    # moves the local goal from one side to the other (the robot walked toward one side,
    # then the other, and froze in between); with it, the first side is kept
    alone = sides_under_noise(None)
    assert np.count_nonzero(np.diff(alone)) >= 5
    kept = sides_under_noise(RouteMemory())
    assert np.count_nonzero(np.diff(kept)) == 0 and kept[0] != 0


def test_the_other_way_round_takes_over_once_it_is_clearly_shorter() -> None:
    cfg, memory = MpcConfig(), RouteMemory()
    first = local_goal(cfg, [0.0, 0.0], GOAL, people(GROUP), memory)
    # the group steps toward the chosen side: going round the other side is now much
    # shorter, and the route takes it
    moved = GROUP + [0.0, 0.5 if first[1] > 0 else -0.5]
    second = local_goal(cfg, [0.0, 0.0], GOAL, people(moved), memory)
    assert np.sign(second[1]) == -np.sign(first[1]), (first, second)


def test_a_pedestrian_predicted_near_the_standing_speed_stays_standing() -> None:
    cfg, memory = MpcConfig(), RouteMemory()
    # a standing person whose prediction jitters across route_standing_speed (0.3 m/s)
    speeds = [0.2, 0.35, 0.25, 0.4, 0.3, 0.38]
    held = [len(standing(cfg, people([[2.0, 0.0]], [v]), memory)) for v in speeds]
    assert held == [1] * len(speeds)
    assert [len(standing(cfg, people([[2.0, 0.0]], [v]))) for v in speeds] \
        == [1, 0, 1, 0, 0, 0]                     # without the memory: on and off
    # walking off for real (above 1.5 x 0.3 m/s) ends it, and then 0.35 m/s is walking
    assert len(standing(cfg, people([[2.0, 0.0]], [0.6]), memory)) == 0
    assert len(standing(cfg, people([[2.0, 0.0]], [0.35]), memory)) == 0
    assert memory.standing_ids == set()


def test_a_robot_within_the_clearance_is_routed_out_not_aimed_through_the_group() -> None:
    # the robot 0.55 m behind a group's nearest member (an evasive step put it there):
    # every grid cell next to it is within the 0.8 m clearance. The local goal is
    # beside the group, clear of everyone, not the goal straight through them
    cfg = MpcConfig()
    group = np.array([[2.0, 0.0], [2.3, 0.35], [2.3, -0.35], [2.6, 0.0]])
    start = np.array([1.45, 0.0])
    aim = local_goal(cfg, start, GOAL, people(group), RouteMemory())
    assert not np.array_equal(aim, GOAL)
    assert np.min(np.linalg.norm(group - aim, axis=1)) >= cfg.route_clearance - 1e-9
    assert abs(aim[1]) > 0.6


def test_a_clear_line_to_the_goal_aims_at_the_goal_and_clears_the_path() -> None:
    cfg, memory = MpcConfig(), RouteMemory()
    local_goal(cfg, [0.0, 0.0], GOAL, people(GROUP), memory)
    assert len(memory.path)
    aim = local_goal(cfg, [0.0, 0.0], GOAL, people(GROUP + [0.0, 3.0]), memory)
    np.testing.assert_array_equal(aim, GOAL)
    assert len(memory.path) == 0
    memory.standing_ids.add(7)
    memory.clear()
    assert memory.standing_ids == set()

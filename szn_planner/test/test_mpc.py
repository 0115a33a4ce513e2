"""The step planners: plans are feasible, verified, avoid pedestrians; failures fall back."""
import dataclasses
from types import SimpleNamespace

import numpy as np
import pytest

from szn_planner import lip as cs
from szn_planner.lip import LipParams
from szn_planner.mpc.fallback import clearance
from szn_planner.mpc import budget
from szn_planner.mpc.config import MpcConfig
from szn_planner.mpc.planner import StepPlanner
from szn_planner.lip import toward_goal_controls
from szn_planner.mpc.scene import EgoState, FALLBACK_EVADE, FALLBACK_LEAST_VIOLATION, \
    FALLBACK_NONE, FALLBACK_SHIFTED_PLAN, FALLBACK_STOP, Pedestrians, Plan, STATUS_INFEASIBLE, \
    STATUS_INVALID_INPUT, STATUS_OK, STATUS_TIMEOUT
from szn_planner.networks.shipped import resolve
from szn_planner.networks.weights import load_weights

GOAL = np.array([6.0, 0.0])


@pytest.fixture(scope='module')
def nets():
    return load_weights(resolve('esn'))[1], load_weights(resolve('ppn'))[1]


def planner(nets, **kw) -> StepPlanner:
    # a generous time budget: a loaded CI machine must not turn a test into a timeout
    return StepPlanner(MpcConfig(**{'time_budget': 10.0, **kw}), nets[0], nets[1])


def standing_pedestrian(xy, half_width=0.3) -> Pedestrians:
    """A pedestrian standing at xy, predicted as a box of the given half-width."""
    gens = np.zeros((1, 7, 2, 4))
    gens[..., 0, 0] = gens[..., 1, 1] = half_width
    xy = np.asarray(xy, float)
    return Pedestrians(np.array([7]), np.tile(xy, (1, 8, 1)), np.tile(xy, (1, 7, 1)), gens,
                       xy[None].copy())


def walking_ego() -> EgoState:
    return EgoState(0.0, 0.0, 0.4, 0.0)


@pytest.mark.parametrize('mode', ['decoupled', 'coupled', 'dcbf'])
def test_free_space_plan_is_feasible_and_heads_to_goal(nets, mode) -> None:
    p = planner(nets, mode=mode)
    plan = p.solve(walking_ego(), GOAL, Pedestrians.empty())
    assert plan.status == STATUS_OK and plan.fallback == FALLBACK_NONE, plan.message
    assert plan.states.shape == (5, 5) and plan.controls.shape == (4, 3)
    np.testing.assert_allclose(cs.rollout(p.cfg.lip, plan.states[0], plan.controls),
                               plan.states, atol=1e-12)
    assert cs.kinematic_violation(p.cfg.lip, plan.states, plan.controls) <= 1e-9
    assert plan.states[-1, 0] > 0.5             # walked toward the goal along +x
    assert abs(plan.states[-1, 1]) < 0.2
    assert p.verify(plan, Pedestrians.empty(), GOAL) == []


@pytest.mark.parametrize('mode', ['decoupled', 'coupled', 'dcbf'])
def test_plan_avoids_a_pedestrian_in_the_way(nets, mode) -> None:
    peds = standing_pedestrian([1.0, 0.05])
    p = planner(nets, mode=mode)
    plan = p.solve(walking_ego(), GOAL, peds)
    assert plan.status == STATUS_OK, plan.message
    assert p.verify(plan, peds, GOAL) == []
    assert p.check(plan, peds, GOAL).soft_violation <= 1e-4
    # the blind straight walk through the same scene is caught by the same check (its
    # collision is at a later step: a soft row, reported, not a hard problem)
    U = toward_goal_controls(p.cfg.lip, walking_ego().as_array(), GOAL, 4)
    blind = Plan(cs.rollout(p.cfg.lip, walking_ego().as_array(), U), U, STATUS_OK,
                 FALLBACK_NONE)
    assert p.check(blind, peds, GOAL, check_reach=False).soft_violation > 0.1
    assert plan.min_clearance > np.min(np.linalg.norm(blind.states[1:, :2] - [1.0, 0.05],
                                                      axis=1))


def test_trapped_robot_stops_with_finite_commands(nets) -> None:
    peds = standing_pedestrian([0.2, 0.0], half_width=1.5)   # the robot is inside its set
    p = planner(nets, on_infeasible='stop')
    plan = p.solve(walking_ego(), GOAL, peds)
    assert plan.status != STATUS_OK and plan.fallback == FALLBACK_STOP
    assert np.all(np.isfinite(plan.states)) and np.all(np.isfinite(plan.controls))
    assert plan.next_velocity < walking_ego().v    # slows down
    # no step can get out: the evasive fallback says so and stays finite and in bounds
    p = planner(nets)
    plan = p.solve(walking_ego(), GOAL, peds)
    assert plan.fallback == FALLBACK_EVADE and 'no candidate step is clear' in plan.message
    assert np.all(np.isfinite(plan.states)) and np.all(np.isfinite(plan.controls))
    assert cs.kinematic_violation(p.cfg.lip, plan.states, plan.controls) <= 1e-9


def test_invalid_input_gives_a_stop_step(nets) -> None:
    p = planner(nets)
    plan = p.solve(EgoState(np.nan, 0.0, 0.3, 0.0), GOAL, Pedestrians.empty())
    assert plan.status == STATUS_INVALID_INPUT and plan.fallback == FALLBACK_STOP
    assert np.all(np.isfinite(plan.controls))
    bad = standing_pedestrian([2.0, 0.0])
    bad.centers[0, 0, 0] = np.inf
    plan = p.solve(walking_ego(), GOAL, bad)
    assert plan.status == STATUS_INVALID_INPUT and 'not finite' in plan.message


def test_timeout_falls_back_to_the_shifted_previous_plan(nets, monkeypatch) -> None:
    p = planner(nets)
    first = p.solve(walking_ego(), GOAL, Pedestrians.empty())
    assert first.status == STATUS_OK
    p.cfg = MpcConfig(time_budget=1e-3)          # the least budget szn_mpc allows ...
    # ... spent before the first iteration: the SQP's clock runs a second ahead
    clock = budget.time.perf_counter
    monkeypatch.setattr(budget, 'time', SimpleNamespace(perf_counter=lambda: clock() + 1.0))
    second = p.solve(EgoState(*first.states[1]), GOAL, Pedestrians.empty())
    assert second.status == STATUS_TIMEOUT and second.fallback == FALLBACK_SHIFTED_PLAN
    np.testing.assert_allclose(second.controls[:3], first.controls[1:])


def test_config_rejects_nonsense() -> None:
    with pytest.raises(ValueError, match='mode'):
        MpcConfig(mode='fast')
    with pytest.raises(ValueError, match='dcbf_gamma'):
        MpcConfig(dcbf_gamma=0.0)
    # the szn_mpc parameter's range (mpc.config declares both)
    with pytest.raises(ValueError, match=r'parameter safety_distance: 3.5 is outside \[0, 3\]'):
        MpcConfig(safety_distance=3.5)
    with pytest.raises(ValueError, match='hard_steps'):
        MpcConfig(horizon=2, hard_steps=3)
    with pytest.raises(ValueError, match='ESN'):
        StepPlanner(MpcConfig(), None)


@pytest.mark.parametrize('mode', ['decoupled', 'coupled'])
def test_collision_rows_cover_the_first_collision_steps_steps_only(nets, mode) -> None:
    # the straight walk reaches a standing pedestrian's set at steps 3 and 4 only: the
    # zonotope rows see it there with every step, not when they cover the first two
    from szn_planner.mpc.context import build_context
    ego = walking_ego().as_array()
    peds = standing_pedestrian([1.25, 0.0])
    worst = {}
    for k in (7, 4, 3, 2):                 # 7: the default, every step of any horizon
        p = planner(nets, mode=mode, collision_steps=k)
        U = toward_goal_controls(p.cfg.lip, ego, GOAL, 4)
        X = cs.rollout(p.cfg.lip, ego, U)
        ctx = build_context(p.cfg, p.esn, None, ego, GOAL, peds, X, U, prune=False)
        L = p.problem.layout
        violation = np.zeros(L.n_s)
        p.problem.collision.evaluate(ctx, L, X, False, [], violation)
        worst[k] = violation[L.slacks(p.problem.collision.slack_group)]
    assert worst[4][0] == worst[4][1] == 0.0 and worst[4][2] > 0.05 and worst[4][3] > 0.2
    np.testing.assert_array_equal(worst[7], worst[4])
    np.testing.assert_array_equal(worst[3], [0.0, 0.0, worst[4][2], 0.0])
    np.testing.assert_array_equal(worst[2], [0.0] * 4)
    # a pedestrian the second step reaches is still avoided with two steps
    peds = standing_pedestrian([0.9, 0.0])
    p = planner(nets, mode=mode, collision_steps=2)
    plan = p.solve(walking_ego(), GOAL, peds)
    assert plan.status == STATUS_OK and p.verify(plan, peds, GOAL) == [], plan.message
    assert np.all(p.problem.collision.clearance(
        build_context(p.cfg, p.esn, None, ego, GOAL, peds, plan.states, plan.controls,
                      prune=False), plan.states)[0, :2] >= -1e-6)
    with pytest.raises(ValueError, match='collision_steps'):
        MpcConfig(hard_steps=3, collision_steps=2)
    with pytest.raises(ValueError, match='collision_steps'):
        MpcConfig(collision_steps=8)


def test_least_violation_fallback_sends_a_safe_first_step(nets) -> None:
    # pedestrian zonotopes grow with the horizon: the far steps cannot be cleared, the
    # first one can; with every step hard (the paper's problem) that is infeasible
    peds = standing_pedestrian([1.2, 0.0])
    growing = [0.2, 0.4, 0.9, 1.2, 1.2, 1.2, 1.2]
    peds.generators[0, :, 0, 0] = peds.generators[0, :, 1, 1] = growing
    stop = planner(nets, on_infeasible='stop', hard_steps=4).solve(walking_ego(), GOAL, peds)
    assert stop.fallback == FALLBACK_STOP
    p = planner(nets, on_infeasible='least_violation', hard_steps=4)
    plan = p.solve(walking_ego(), GOAL, peds)
    assert plan.fallback == FALLBACK_LEAST_VIOLATION, plan.message
    assert p.verify(plan, peds, GOAL, check_reach=False, steps=1) == []
    assert p.verify(plan, peds, GOAL, check_reach=False)        # later steps are not


def test_model_error_gp_adds_world_axis_generators(nets) -> None:
    from szn_planner.model_error import load_model_error_gp
    from szn_planner.mpc.planner import gp_model_error
    gp = load_model_error_gp()                                # the shipped one
    calls = []

    def model_error(v, v_next, dtheta):
        calls.append((v, v_next, dtheta))
        return gp_model_error(gp)(v, v_next, dtheta)
    p = StepPlanner(MpcConfig(time_budget=10.0), nets[0], nets[1], model_error)
    plan = p.solve(EgoState(0.0, 0.0, 0.4, 0.7), GOAL, Pedestrians.empty())
    assert plan.status == STATUS_OK, plan.message
    assert len(calls) == 4                                    # once per step, per solve
    G_mu = plan.ego_generators[:, :, -2:]                     # after the personal space
    assert np.all(G_mu[:, 0, 1] == 0) and np.all(G_mu[:, 1, 0] == 0)   # diag, world axes
    assert np.all(G_mu[:, [0, 1], [0, 1]] >= 0) and np.any(G_mu > 1e-4)
    assert p.verify(plan, Pedestrians.empty(), GOAL, G_mu=plan.ego_generators[:, :, -2:]) == []


def test_pedestrians_advanced_by_a_step() -> None:
    peds = standing_pedestrian([2.0, 0.0])
    peds.centers[0] += np.arange(7)[:, None] * [0.4, 0.0]     # walking along +x
    later = peds.advanced()
    np.testing.assert_allclose(later.centers[0, :6], peds.centers[0, 1:])
    np.testing.assert_allclose(later.centers[0, 6], peds.centers[0, 6])
    np.testing.assert_allclose(later.positions[0], peds.centers[0, 0])
    later.validate()
    assert len(Pedestrians.empty().advanced()) == 0


def test_velocity_change_bound_is_kept(nets) -> None:
    import dataclasses
    lip = dataclasses.replace(MpcConfig().lip, velocity_change_bound=0.1)
    p = StepPlanner(MpcConfig(lip=lip, time_budget=10.0), nets[0], nets[1])
    plan = p.solve(EgoState(0.0, 0.0, 0.0, 0.0), GOAL, Pedestrians.empty())
    assert plan.status == STATUS_OK, plan.message
    assert np.max(np.abs(np.diff(plan.states[:, 2]))) <= 0.1 + 1e-6
    free = planner(nets).solve(EgoState(0.0, 0.0, 0.0, 0.0), GOAL, Pedestrians.empty())
    assert np.max(np.abs(np.diff(free.states[:, 2]))) > 0.1      # the bound mattered


def test_plans_keep_the_safety_distance_from_a_covered_pedestrian(nets) -> None:
    # a pedestrian standing just beside the straight line, predicted as a small box: with
    # the personal-space box alone the plan may pass 0.3 m from it; with d = 0.5 m every
    # planned CoM stays more than d from every point of the pedestrian's set
    peds = standing_pedestrian([1.0, 0.35], half_width=0.05)
    # (no route around it: this is about the collision set)
    near = planner(nets, safety_distance=0.0, route_clearance=0.0).solve(
        walking_ego(), GOAL, peds)
    safe_planner = planner(nets, route_clearance=0.0)
    assert safe_planner.cfg.safety_distance == 0.5
    plan = safe_planner.solve(walking_ego(), GOAL, peds)
    assert near.status == STATUS_OK and plan.status == STATUS_OK, (near.message, plan.message)
    assert safe_planner.verify(plan, peds, GOAL) == []
    d_near = np.linalg.norm(near.states[1:, :2] - [1.0, 0.35], axis=1).min()
    d_safe = np.linalg.norm(plan.states[1:, :2] - [1.0, 0.35], axis=1).min()
    assert d_near < 0.5 < d_safe - 0.05 + 1e-9


def test_evasive_fallback_steps_away_from_an_oncoming_pedestrian(nets) -> None:
    # a pedestrian walking at the robot, its sets growing over the horizon: the
    # problem is infeasible; 'stop' stays in its path, 'evade' sends a step inside the
    # bounds, clear at step 1, that keeps more clearance over the horizon than stopping
    xy = np.array([1.4, 0.0])
    gens = np.zeros((1, 7, 2, 4))
    gens[0, :, 0, 0] = gens[0, :, 1, 1] = [0.2, 0.4, 0.9, 1.2, 1.2, 1.2, 1.2]
    centers = (xy - np.outer(np.arange(1, 8), [0.45, 0.0]))[None]
    peds = Pedestrians(np.array([3]), np.tile(xy, (1, 8, 1)), centers, gens, centers[:, -1])
    ego = EgoState(0.0, 0.0, 0.3, 0.0)
    stop = planner(nets, on_infeasible='stop', hard_steps=4).solve(ego, GOAL, peds)
    assert stop.fallback == FALLBACK_STOP
    p = planner(nets, hard_steps=4)
    assert p.cfg.on_infeasible == 'evade'
    plan = p.solve(ego, GOAL, peds)
    assert plan.fallback == FALLBACK_EVADE and 'evasive step' in plan.message, plan.message
    assert np.all(np.isfinite(plan.states)) and np.all(np.isfinite(plan.controls))
    assert cs.kinematic_violation(p.cfg.lip, plan.states, plan.controls) <= 1e-9
    np.testing.assert_allclose(cs.rollout(p.cfg.lip, plan.states[0], plan.controls),
                               plan.states, atol=1e-12)
    clear = np.minimum(clearance(p.cfg, np.stack([plan.states, stop.states]), peds), 0.3)
    assert clear[0, 0] > 0
    assert clear[0].sum() > clear[1].sum() + 0.1


def test_evasive_fallback_without_pedestrians_walks_on_toward_the_goal(nets) -> None:
    p = planner(nets)
    plan = p.evasive_plan(walking_ego(), Pedestrians.empty(), GOAL, STATUS_TIMEOUT, 'budget')
    assert plan.fallback == FALLBACK_EVADE
    assert plan.states[-1, 0] > plan.states[0, 0]
    assert cs.kinematic_violation(p.cfg.lip, plan.states, plan.controls) <= 1e-9


SIDE_STEPPER = LipParams(lateral_velocity_bound=0.4, lateral_step_bound=0.12,
                         lateral_velocity_change_bound=0.3, velocity_change_bound=0.2)


def pedestrian_with_sets(now, centers, half_width) -> Pedestrians:
    """A pedestrian at ``now`` whose 7 predicted boxes are centered at ``centers``."""
    gens = np.zeros((1, 7, 2, 4))
    gens[..., 0, 0] = gens[..., 1, 1] = half_width
    centers = np.asarray(centers, float)[None]
    return Pedestrians(np.array([4]), np.tile(np.asarray(now, float), (1, 8, 1)), centers,
                       gens, centers[:, -1].copy())


def test_the_evasive_step_does_not_approach_a_person_next_to_it_for_clearance() -> None:
    # a person 0.78 m to the front left now, and a wide predicted set to the front right:
    # the step with the most clearance from the set moves 0.06 m toward the person; the
    # fallback steps right instead, deeper into the set (0.40 against 0.33 m), because a
    # millimetre of approach to someone near outweighs a metre of clearance
    from szn_planner.mpc import fallback
    cfg = MpcConfig(lip=SIDE_STEPPER, braking=False, route_clearance=0.0)
    near = pedestrian_with_sets([0.2, 0.75], np.tile([0.2, 0.75], (7, 1)), 0.05)
    wide = pedestrian_with_sets([3.0, -0.6], np.tile([0.6, -0.5], (7, 1)), 0.4)
    peds = Pedestrians(*(np.concatenate([getattr(p, f) for p in (near, wide)])
                         for f in ('ids', 'history', 'centers', 'generators', 'endpoints')))
    plan = fallback.evasive_plan(cfg, walking_ego(), peds, GOAL, STATUS_INFEASIBLE, 'failed')
    assert plan.fallback == FALLBACK_EVADE and 'approaches a person' not in plan.message
    assert fallback.present_approach(cfg, plan.states[None], peds)[0] == 0.0
    assert plan.states[1, 1] < 0.0 and plan.states[1, 4] < 0.0        # stepping right
    clear = fallback.clearance(cfg, plan.states[None], peds)[0, 0]
    assert clear == pytest.approx(-0.40, abs=0.01)
    assert cs.kinematic_violation(cfg.lip, plan.states, plan.controls) <= 1e-9


def test_the_robot_does_not_walk_into_a_person_next_to_it_whatever_the_prediction(nets):
    # a person 0.6 m ahead whose predicted sets are far away (a stale or wrong prediction):
    # the sets alone let the robot walk on at 0.5 m/s into them; the present rows brake
    peds = pedestrian_with_sets([0.6, 0.0], np.tile([5.0, 5.0], (7, 1)), 0.1)
    blind = planner(nets, present_approach_speed=2.0, route_clearance=0.0,
                    braking=False).solve(walking_ego(), GOAL, peds)
    assert blind.status == STATUS_OK and blind.states[1, 0] > 0.15
    p = planner(nets, route_clearance=0.0, braking=False)
    plan = p.solve(walking_ego(), GOAL, peds)
    assert plan.status == STATUS_OK and plan.fallback == FALLBACK_NONE, plan.message
    # from v 0.4 m/s the least forward step ends at the lowest velocity the bounds allow
    lip = p.cfg.lip
    least = lip.step_gain * (0.4 + max(lip.v_bounds[0], 0.4 - lip.velocity_change_bound))
    assert plan.states[1, 0] == pytest.approx(least, abs=1e-3)
    assert p.verify(plan, peds, GOAL) == []
    assert p.verify(blind, peds, GOAL) != []
    # with the braking branch no step can stop 0.5 m short of the person: the step whose
    # branch enters their set least is sent, which these bounds let end at rest or backing
    # away, no farther toward them than the step that stops
    braking = planner(nets, route_clearance=0.0, braking=True).solve(walking_ego(), GOAL, peds)
    assert braking.fallback == FALLBACK_EVADE and 'no first step has a safe stop' in \
        braking.message
    stop = cs.rollout(lip, walking_ego().as_array(), cs.stop_controls(lip, 0.4, 0.0, 1))
    assert braking.states[1, 2] <= 1e-9 and braking.states[1, 0] <= stop[1, 0] + 1e-9


def test_mid_step_positions_are_checked(nets) -> None:
    # a small robot set (no safety disc, a 5 cm personal space) and a pedestrian's set
    # that lies across the middle of a 0.35 m step: both touchdowns are clear of it, the
    # CoM half way between them is not
    cfg = dict(safety_distance=0.0, personal_space=(0.05, 0.05))
    lip = dataclasses.replace(SIDE_STEPPER, dx_bounds=(-0.2, 0.4))
    x0 = np.array([0.0, 0.0, 1.0, 0.0, 0.0])
    U = np.tile([cs.foot_for_velocity(lip, 1.0, 1.0), 0.0, 0.0], (4, 1))
    X = cs.rollout(lip, x0, U)
    mid = 0.5 * (X[0, :2] + X[1, :2])
    # (the person stands far away now: only the predicted sets matter here)
    peds = pedestrian_with_sets([5.0, 5.0], np.tile(mid, (7, 1)), 0.05)
    plan = Plan(X, U, STATUS_OK, FALLBACK_NONE)
    ends_only = StepPlanner(MpcConfig(lip=lip, check_midpoints=False, **cfg), nets[0])
    assert ends_only.verify(plan, peds, GOAL, check_reach=False, steps=1) == []
    full = StepPlanner(MpcConfig(lip=lip, **cfg), nets[0])
    assert any('step 1 inside' in m for m in full.verify(plan, peds, GOAL, check_reach=False))


def test_a_robot_that_can_side_step_gets_out_of_an_oncoming_walk(nets) -> None:
    # a pedestrian walking straight at the robot at 1 m/s: no turn of 15 deg a step gets
    # a 0.2 m-per-step robot out of its sets in time; a side step does
    centers = np.array([1.3, 0.1]) - np.outer(np.arange(1, 8), [0.4, 0.0])
    peds = pedestrian_with_sets([1.3, 0.1], centers, 0.15)
    forward = planner(nets, lip=dataclasses.replace(SIDE_STEPPER, lateral_velocity_bound=0.0))
    plain = forward.solve(walking_ego(), GOAL, peds)
    p = planner(nets, lip=SIDE_STEPPER)
    plan = p.solve(walking_ego(), GOAL, peds)
    assert plan.status == STATUS_OK and p.verify(plan, peds, GOAL) == [], plan.message
    assert np.max(np.abs(plan.states[:, 4])) > 0.2                   # it side-steps
    assert plan.states[-1, 1] < -0.3                                  # away from the walk
    assert cs.kinematic_violation(p.cfg.lip, plan.states, plan.controls) <= 1e-9
    assert plan.soft_violation < plain.soft_violation - 0.1
    assert np.all(plain.states[:, 4] == 0.0)                          # no lateral motion


def test_a_standing_group_in_the_way_is_walked_around_not_stood_before(nets) -> None:
    from szn_planner.mpc.route import local_goal
    # three people standing across the line to the goal, 2 m ahead
    group = [[2.0, -0.3], [2.1, 0.2], [2.3, 0.0]]
    gens = np.zeros((3, 7, 2, 4))
    gens[..., 0, 0] = gens[..., 1, 1] = 0.1
    centers = np.repeat(np.array(group, float)[:, None], 7, axis=1)
    peds = Pedestrians(np.arange(3), np.repeat(centers[:, :1], 8, axis=1), centers, gens,
                       centers[:, -1].copy())
    p = planner(nets, lip=dataclasses.replace(SIDE_STEPPER, dx_bounds=(-0.2, 0.35),
                                              v_bounds=(-0.1, 1.0)))
    aim = local_goal(p.cfg, [0.0, 0.0], GOAL, peds)
    assert abs(aim[1]) > 0.5 and np.linalg.norm(aim) < 3.0       # a point beside the group
    # and the robot walks there: after 12 steps it is past the group, never close to it
    ego = EgoState(0.0, 0.0, 0.0, 0.0)
    for _ in range(12):
        plan = p.solve(ego, GOAL, peds)
        assert p.verify(plan, peds, GOAL) == [], plan.message
        ego = EgoState(*plan.states[1])
        assert np.min(np.linalg.norm(np.array(group) - [ego.x, ego.y], axis=1)) > 0.5
    assert ego.x > 2.6
    # the straight line to the goal being clear, the goal is the goal
    clear = Pedestrians(np.arange(3), np.repeat(centers[:, :1], 8, axis=1) + [0, 3],
                        centers + [0, 3], gens, centers[:, -1] + [0, 3])
    np.testing.assert_array_equal(local_goal(p.cfg, [0.0, 0.0], GOAL, clear), GOAL)


def test_an_infeasible_run_stops_once_its_violation_stops_decreasing(nets) -> None:
    # a pedestrian's set that the first step cannot leave: the hard violation comes down
    # to a plateau; the SQP stops there instead of using up its iterations, with the same
    # verdict and violation as a run without the stall test
    peds = standing_pedestrian([0.7, 0.1], half_width=0.8)
    # (without the braking branch, whose own plateau is reached at once)
    quick = planner(nets, on_infeasible='stop', braking=False).solve(walking_ego(), GOAL, peds)
    slow = planner(nets, on_infeasible='stop', stall_iterations=100, braking=False).solve(
        walking_ego(), GOAL, peds)
    assert quick.status == slow.status == STATUS_INFEASIBLE
    assert 'not decreasing over 2 iterations' in quick.message, quick.message
    assert quick.iterations < slow.iterations
    assert quick.message.split(' m ')[0] == slow.message.split(' m ')[0]   # 'violated by X'


@pytest.mark.parametrize('mode', ['decoupled', 'coupled', 'dcbf'])
def test_the_slack_groups_give_every_mode_the_same_layout(nets, mode) -> None:
    # reach (DCBF: reserved, in no row), collision, present, braking: 2N + 2 slacks in that
    # order, hard as the config says, priced elastic_weight when hard, soft_weight when soft
    p = planner(nets, mode=mode, hard_steps=2, soft_reach=False)
    L, N = p.problem.layout, p.cfg.horizon
    assert [s.slack_group.size for s in L.owners] == [N, N, 1, 1]
    assert L.owners[1] is p.problem.collision and L.n_s == 2 * N + 2
    assert L.owners[3] is p.problem.braking
    np.testing.assert_array_equal(L.hard, [True] * N + [True, True, False, False] + [True] * 2)
    np.testing.assert_array_equal(L.price, np.where(L.hard, 1e4, 1e3))
    assert L.slack(p.problem.collision.slack_group, 0) == L.n_w + N
    p = planner(nets, mode=mode)                     # the defaults: hard step 1, present
    assert np.flatnonzero(p.problem.layout.hard).tolist() == [N, 2 * N, 2 * N + 1]

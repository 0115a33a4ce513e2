"""The braking branch (szn_planner.mpc.braking) and the non-reactive sets it avoids."""
import dataclasses

import numpy as np
import pytest

from szn_planner.lip import kinematic_violation, rollout
from szn_planner.mpc.braking import brake, branch_violation, SCALAR_BATCH
from szn_planner.mpc.config import MpcConfig
from szn_planner.mpc.planner import StepPlanner
from szn_planner.mpc.scene import EgoState, FALLBACK_EVADE, FALLBACK_NONE, Pedestrians, \
    Plan, STATUS_OK
from szn_planner.networks.shipped import resolve
from szn_planner.networks.weights import load_weights
from szn_planner.nonreactive import NonReactiveSets, SHIPPED
from szn_planner.pipeline import robot_lip

GOAL = np.array([8.0, 0.0])
T = 0.4


@pytest.fixture(scope='module')
def nets():
    return load_weights(resolve('esn'))[1], load_weights(resolve('ppn'))[1]


@pytest.fixture(scope='module')
def envelope():
    return robot_lip('envelope')


@pytest.fixture(scope='module')
def slow(envelope):
    """The envelope with 0.2 m/s of speed change per step: a stop from 0.7 m/s takes
    four steps (1.6 s), so a branch reaches people whom the shipped two-step stop clears."""
    return dataclasses.replace(envelope, velocity_change_bound=0.2)


def planner(nets, lip, **kw) -> StepPlanner:
    """A planner with the braking branch as a hard row (``braking``; off by default)."""
    cfg = MpcConfig(**{'lip': lip, 'time_budget': 10.0, 'route_clearance': 0.0,
                       'braking': True, **kw})
    return StepPlanner(cfg, nets[0], nets[1])


def walker(now, velocity, predicted, half_width=0.2, ident=3) -> Pedestrians:
    """A pedestrian who walked at ``velocity`` to ``now`` and whose 7 predicted (PPN)
    sets are boxes around ``predicted`` (where a person who yields would go)."""
    hist = np.asarray(now, float) + np.outer(np.arange(-7, 1), velocity) * T
    gens = np.zeros((1, 7, 2, 4))
    gens[..., 0, 0] = gens[..., 1, 1] = half_width
    centers = np.tile(np.asarray(predicted, float), (7, 1))[None]
    return Pedestrians(np.array([ident]), hist[None], centers, gens, centers[:, -1].copy())


def test_braking_stops_inside_the_envelope_as_fast_as_it_allows(envelope) -> None:
    # the deceleration is the envelope's: from its top speed ceil(v / dv) steps, each a
    # speed change of dv, every step inside the bounds; the float and numpy paths agree
    v = envelope.v_bounds[1]
    b = brake(envelope, [v], [envelope.lateral_velocity_bound])
    dv = envelope.velocity_change_bound
    # (vl toward rest by the envelope's stop bound per step)
    assert b.steps[0] == max(int(np.ceil(v / dv - 1e-9)),
                             int(np.ceil(envelope.lateral_velocity_bound
                                         / envelope.lateral_stop_bound - 1e-9)))
    M = int(b.steps[0])
    x0 = np.array([0.0, 0.0, v, 0.3, envelope.lateral_velocity_bound])
    X = rollout(envelope, x0, b.controls[0, :M])
    assert kinematic_violation(envelope, X, b.controls[0, :M]) <= 1e-9
    assert abs(X[-1, 2]) < 1e-9 and abs(X[-1, 4]) < 1e-9
    assert np.all(np.abs(np.diff(X[:, 2])) <= dv + 1e-9)
    rng = np.random.default_rng(1)
    vs, vls = rng.uniform(-0.3, 0.7, 9), rng.uniform(-0.28, 0.28, 9)
    batch = brake(envelope, vs, vls)
    assert len(vs) > SCALAR_BATCH
    for i in range(len(vs)):
        one = brake(envelope, vs[i:i + 1], vls[i:i + 1])
        np.testing.assert_allclose(one.offsets[0], batch.offsets[i], atol=1e-12)
        assert one.steps[0] == batch.steps[i]


def test_a_faster_envelope_brakes_in_fewer_steps(envelope) -> None:
    # the branch reads the deceleration from the bounds it is given (a new envelope file)
    # (the shipped one stops from 0.7 m/s in two steps; one of 0.2 m/s per step in four)
    slow = dataclasses.replace(envelope, velocity_change_bound=0.2)
    fast = brake(envelope, [0.7], [0.0]).steps[0]
    assert fast == int(np.ceil(0.7 / envelope.velocity_change_bound)) == 2
    assert brake(slow, [0.7], [0.0]).steps[0] == 4


@pytest.mark.parametrize('mode', ['decoupled', 'coupled', 'dcbf'])
def test_the_planner_keeps_a_step_it_can_brake_from(nets, slow, mode) -> None:
    # a person crossing the robot's line at 1.2 m/s whose PPN sets say they yield (wait
    # 3.5 m to the side): without the branch the planner walks on at top speed, a step
    # from which even the hardest braking ends in that person's non-reactive set; with
    # it the planner slows down to a step whose stop stays clear
    peds = walker([1.6, 2.0], [0.0, -1.2], [1.6, 3.5])
    ego = EgoState(0.0, 0.0, 0.6, 0.0)
    cfg = MpcConfig(lip=slow, braking=True)
    old = planner(nets, slow, mode=mode, braking=False).solve(ego, GOAL, peds)
    assert old.status == STATUS_OK and old.fallback == FALLBACK_NONE
    assert branch_violation(cfg, peds, ego.as_array(), old.states[1:2])[0] > 0.05
    new_planner = planner(nets, slow, mode=mode)
    new = new_planner.solve(ego, GOAL, peds)
    assert new.status == STATUS_OK and new.fallback == FALLBACK_NONE, new.message
    assert branch_violation(cfg, peds, ego.as_array(), new.states[1:2])[0] == 0.0
    assert new.states[1, 2] < old.states[1, 2]
    # the plan carries its branch: from x_1 to rest, inside the bounds
    B, U = new.braking_states, new.braking_controls
    np.testing.assert_allclose(B[0], new.states[1])
    assert abs(B[-1, 2]) < 1e-9 and kinematic_violation(slow, B, U) <= 1e-9
    # the independent check rejects the old plan for its branch, and passes the new
    problems = new_planner.verify(old, peds, GOAL, check_reach=False)
    assert any("braking branch enters pedestrian 3's non-reactive set" in p
               for p in problems), problems
    assert new_planner.verify(new, peds, GOAL, check_reach=False) == []


def test_the_check_rejects_a_branch_that_intrudes(nets, slow) -> None:
    # a plan walking at top speed straight at a person walking at the robot, whose PPN
    # sets (far away) it clears: only the braking branch is at fault
    p = planner(nets, slow, mode='dcbf')
    x0 = np.array([0.0, 0.0, 0.7, 0.0, 0.0])
    U = np.tile([0.0, 0.0, 0.0], (4, 1))
    from szn_planner.lip import feasible_controls, foot_for_velocity
    U[:, 0] = foot_for_velocity(slow, 0.7, 0.7)
    U = feasible_controls(slow, U, 0.7)
    plan = Plan(rollout(slow, x0, U), U, STATUS_OK, FALLBACK_NONE)
    peds = walker([2.6, 0.0], [-1.0, 0.0], [2.6, 6.0], half_width=0.1)
    problems = p.verify(plan, peds, GOAL, check_reach=False)
    assert problems and all('braking branch' in m for m in problems), problems
    free = planner(nets, slow, mode='dcbf', braking=False)
    assert free.verify(plan, peds, GOAL, check_reach=False) == []


def test_without_a_safe_stop_the_step_that_brakes_hardest_is_sent(nets, envelope) -> None:
    # a person standing 0.75 m ahead of a robot at top speed: no first step brakes
    # before the robot is within 0.5 m of them; the fallback brakes as hard as the
    # envelope allows, steps aside where that enters the person's set less than braking
    # straight on, and says why
    from szn_planner.lip import step, stop_controls
    peds = walker([0.75, 0.0], [0.0, 0.0], [0.75, 0.0], half_width=0.05)
    ego = EgoState(0.0, 0.0, 0.7, 0.0)
    x0 = ego.as_array()
    cfg = MpcConfig(lip=envelope, braking=True)
    straight = np.array(step(envelope, x0, stop_controls(envelope, 0.7, 0.0, 1)[0]))
    for mode in ('decoupled', 'dcbf'):
        plan = planner(nets, envelope, mode=mode).solve(ego, GOAL, peds)
        assert plan.fallback == FALLBACK_EVADE, plan.message
        assert 'no first step has a safe stop' in plan.message
        # (as hard as the speed-change bound allows; the foot bound, rounded in the file,
        # may hold it a few micrometres per second short)
        assert plan.states[1, 2] == pytest.approx(0.7 - envelope.velocity_change_bound,
                                                  abs=1e-4)
        depth = branch_violation(cfg, peds, x0, plan.states[1:2])[0]
        assert 0.0 < depth <= branch_violation(cfg, peds, x0, straight[None])[0] + 0.005
        assert np.all(np.isfinite(plan.braking_states))


def test_a_person_walking_into_a_robot_at_rest_is_not_its_fault(nets, envelope) -> None:
    # a person walks straight at the robot: a robot that stands has no branch point it
    # moved into; one walking at them (0.3 m/s) has
    from szn_planner.lip import step
    peds = walker([1.2, 0.0], [-1.0, 0.0], [3.0, 3.0], half_width=0.05)
    cfg = MpcConfig(lip=envelope, braking=True)
    rest = np.zeros(5)
    assert branch_violation(cfg, peds, rest, rest[None])[0] == 0.0
    walking = np.array([0.0, 0.0, 0.3, 0.0, 0.0])
    on = np.array(step(envelope, walking, (0.0, 0.0, 0.0)))
    assert branch_violation(cfg, peds, walking, on[None])[0] > 0.0
    # and the planner does not stay in a fallback for it: standing is a safe stop
    plan = planner(nets, envelope).solve(EgoState(0.0, 0.0, 0.0, 0.0), GOAL, peds)
    assert 'no first step has a safe stop' not in plan.message, plan.message


def test_non_reactive_discs_extrapolate_the_observed_track() -> None:
    model = NonReactiveSets(0.1, 0.2, 0.3, 0.9)
    hist = np.array([[[0.0, 0.0]] * 6 + [[0.4, 0.0], [0.8, 0.0]]])      # 1 m/s along +x
    centers, radii = model.discs(hist, [0.4, 0.8])
    np.testing.assert_allclose(centers[0], [[1.2, 0.0], [1.6, 0.0]])
    np.testing.assert_allclose(radii, 0.1 + 0.2 * np.array([0.4, 0.8])
                               + 0.15 * np.array([0.4, 0.8]) ** 2)
    # one step of lead: the last row is a prediction, extrapolate from the row before
    lead = np.concatenate([hist[:, 1:], [[[5.0, 5.0]]]], 1)
    c2, r2 = model.discs(lead, [0.4], lead=1)
    np.testing.assert_allclose(c2[0, 0], [1.6, 0.0])
    np.testing.assert_allclose(r2, model.radius(0.8))
    with pytest.raises(ValueError):
        NonReactiveSets(-0.1, 0.0, 0.0, 0.9)


def test_shipped_non_reactive_sets_are_the_eth_ucy_calibration() -> None:
    # the constants are what the calibration gives on the UNIV validation split, and they
    # hold their coverage on the held-out test split (within 1.5 points at every step)
    from szn_planner.cli.common import default_data_dir
    from szn_planner.data.eth_ucy import load_split
    from szn_planner.nonreactive import calibrate, evaluate
    folder = default_data_dir()
    if not (folder / 'splits.json').is_file():
        pytest.skip(f'no ETH/UCY data in {folder}')
    val, _ = load_split(folder, 'univ', 'val')
    assert calibrate(val.past, val.future, SHIPPED.coverage) == SHIPPED
    test, _ = load_split(folder, 'univ', 'test')
    cov = evaluate(SHIPPED, test.past, test.future)['coverage_per_step']
    assert min(cov) >= SHIPPED.coverage - 0.015, cov


def test_the_evasive_choice_checks_branches_best_first_with_the_full_checks_answer(
        envelope) -> None:
    """fallback.best_with_safe_stop evaluates branches in score order and stops at the
    first safe one: on random crowds and candidates it picks what evaluating every
    branch and taking the best safe score picks (ties: the first), None when none is
    safe, and leaves candidates it did not need unevaluated."""
    from szn_planner.mpc.fallback import best_with_safe_stop, EVADE_BRAKING_BATCH
    cfg = MpcConfig(lip=envelope, braking=True)
    rng = np.random.default_rng(7)
    x0 = np.array([0.0, 0.0, 0.6, 0.0, 0.0])
    outcomes = set()
    for trial in range(40):
        n = int(rng.integers(1, 12))
        peds = [walker(rng.uniform(-2.5, 2.5, 2), rng.uniform(-1.3, 1.3, 2), [9.0, 9.0],
                       ident=i) for i in range(n)]
        peds = Pedestrians(*(np.concatenate([getattr(p, f) for p in peds])
                             for f in ('ids', 'history', 'centers', 'generators', 'endpoints')))
        C = int(rng.integers(1, 4 * EVADE_BRAKING_BATCH))
        X1 = np.column_stack([rng.uniform(0.0, 0.3, C), rng.uniform(-0.15, 0.15, C),
                              rng.uniform(0.0, 0.7, C), rng.uniform(-0.26, 0.26, C),
                              rng.uniform(-0.2, 0.2, C)])
        score = np.round(rng.normal(size=C), 1)          # ties happen
        best, braking = best_with_safe_stop(cfg, peds, x0, X1, score)
        full = branch_violation(cfg, peds, x0, X1)
        safe = full <= cfg.constraint_tolerance
        expect = int(np.argmax(np.where(safe, score, -np.inf))) if safe.any() else None
        assert best == expect, trial
        done = ~np.isnan(braking)
        np.testing.assert_allclose(braking[done], full[done], atol=1e-12)
        outcomes.add('none' if best is None else ('lazy' if not done.all() else 'all'))
    assert {'none', 'lazy'} <= outcomes, outcomes


def test_a_robot_passing_beside_a_disc_moves_toward_its_near_edge(envelope) -> None:
    # a person's disc of 0.5 m, its center 0.9 m to the side of a robot walking at 0.5
    # m/s: the robot does not move toward the center, but toward the disc's points within
    # 0.5 m of it at 0.22 m/s (bearing 64 degrees), so the branch point counts; 0.99 m
    # away, those points lie at 82 degrees (0.07 m/s, under the at-fault speed), though
    # the whole disc spans 30 degrees either side of the center
    # (braking_intrusion 'any'); with 'nearest' only the approach to the disc's nearest
    # point counts, and there is none
    from szn_planner.mpc.braking import branch_clearance
    cfg = MpcConfig(lip=envelope, braking=True, safety_distance=0.5, braking_intrusion='any')
    nearest = dataclasses.replace(cfg, braking_intrusion='nearest')
    disc = NonReactiveSets(0.5, 0.0, 0.0, 0.99)
    point, times = np.zeros((1, 2)), np.array([0.2])
    for y, counted in ((0.9, True), (0.99, False)):
        peds = walker([0.0, y], [0.0, 0.0], [0.0, y])
        clear, _ = branch_clearance(cfg, disc, peds, point, np.array([[0.5, 0.0]]), times)
        assert np.isfinite(clear[0, 0]) == counted, y
        if counted:
            assert clear[0, 0] == pytest.approx(y - 1.0)
        clear, _ = branch_clearance(nearest, disc, peds, point, np.array([[0.5, 0.0]]),
                                    times)
        assert np.isinf(clear[0, 0])
    # walking away from it is never counted; walking at it always is
    peds = walker([0.0, 0.9], [0.0, 0.0], [0.0, 0.9])
    for c in (cfg, nearest):
        away, _ = branch_clearance(c, disc, peds, point, np.array([[0.0, -0.5]]), times)
        at, _ = branch_clearance(c, disc, peds, point, np.array([[0.0, 0.5]]), times)
        assert np.isinf(away[0, 0]) and at[0, 0] == pytest.approx(-0.1)


def test_the_branch_counts_a_point_exactly_where_the_robot_moves_toward_the_disc() -> None:
    # braking_intrusion 'any' against brute force: the fastest the robot moves toward any
    # point of the disc within the safety distance of it, over a dense polar grid
    from szn_planner.mpc.braking import branch_clearance
    rng = np.random.default_rng(4)
    d = 0.5
    cfg = MpcConfig(braking=True, safety_distance=d, braking_intrusion='any')
    rho, phi = np.meshgrid(np.sqrt(np.linspace(0, 1, 120)), np.linspace(0, 2 * np.pi, 720))
    checked = 0
    for _ in range(300):
        r = rng.uniform(0.05, 1.5)
        D = rng.uniform(0.0, r + d)
        velocity = rng.normal(size=2) * rng.uniform(0.0, 0.5)
        disc = NonReactiveSets(r, 0.0, 0.0, 0.99)
        peds = walker([D, 0.0], [0.0, 0.0], [D, 0.0])
        clear, _ = branch_clearance(cfg, disc, peds, np.zeros((1, 2)), velocity[None],
                                    np.array([0.2]))
        p = np.stack([D + r * rho * np.cos(phi), r * rho * np.sin(phi)], -1).reshape(-1, 2)
        dist = np.linalg.norm(p, axis=1)
        p, dist = p[(dist <= d) & (dist > 1e-9)], dist[(dist <= d) & (dist > 1e-9)]
        fastest = float(((p / dist[:, None]) @ velocity).max())
        if abs(fastest - cfg.braking_fault_speed) < 0.01:
            continue                   # the grid's resolution, not the formula's
        checked += 1
        assert np.isfinite(clear[0, 0]) == (fastest > cfg.braking_fault_speed), \
            (r, D, velocity, fastest)
    assert checked > 250


def test_without_a_safe_stop_the_branch_that_intrudes_least_comes_first(envelope) -> None:
    # two braking candidates whose side step sets the same rest count: the faster one
    # moves farther from the person behind the robot and deeper into the set of the one
    # ahead; the fallback takes the shallower intrusion, and only among equal ones the
    # rest count, then the step away
    from szn_planner.mpc.fallback import no_safe_stop_step
    cfg = MpcConfig(lip=envelope, braking=True)
    x0 = np.array([0.0, 0.0, 0.5, 0.0, 0.15])
    X = np.zeros((4, 5, 5))
    X[:, 0] = x0
    vl = 2.5 * envelope.lateral_stop_bound          # three braking steps: more than v's
    X[:, 1] = [[0.12, 0.06, 0.3, 0.0, vl], [0.28, 0.06, 0.7, 0.0, vl]] * 2
    rests = brake(envelope, X[2:, 1, 2], X[2:, 1, 4]).steps
    assert rests[0] == rests[1]                     # the side step's braking sets both
    behind = walker([-0.8, 0.0], [0.0, 0.0], [-0.8, 0.0])
    assert no_safe_stop_step(cfg, x0, X, behind, 2, np.array([0, 0, 0.1, 0.3])) == 2
    assert no_safe_stop_step(cfg, x0, X, behind, 2, np.array([0, 0, 0.3, 0.1])) == 3
    # equal intrusions (to the centimetre): the step farther from the person behind
    assert no_safe_stop_step(cfg, x0, X, behind, 2, np.array([0, 0, 0.2, 0.203])) == 3

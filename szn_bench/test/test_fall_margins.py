"""The fall detector on the MuJoCo robot: no false positives over normal walking in the
envelope, and a pushed-over robot declared fallen in time."""
import pytest

from szn_bench.walking.fall_margins import NORMAL_CONDITIONS, measure
from szn_bench.walking.walk_test import Condition, run_condition
from szn_lowlevel.controller import LEFT, RIGHT
from szn_lowlevel.fall_detector import FallConfig, FallDetector, observe


NAMES = ('v0.7', 'v0.4_turn+0.26_side+0.1', 'v-0.3', 'push_lateral_30')


@pytest.mark.parametrize('name', NAMES)
def test_normal_walking_is_not_a_fall(name) -> None:
    """The envelope's corners and a push the robot recovers from (the whole table of
    ``python -m szn_bench.walking.fall_margins`` runs 40 steps of more conditions)."""
    cond = next(c for c in NORMAL_CONDITIONS if c.name == name)
    if cond.push is not None:
        cond = Condition(cond.name, cond.velocity, push=(4, cond.push[1]))
    m = measure(cond, steps=12)
    assert not m.fell and m.detected == '', m
    c = FallConfig()
    # the margins the defaults are chosen with hold here too
    assert m.min_base_height > c.min_base_height + 0.1
    assert m.max_tilt < 0.5 * c.max_tilt
    assert m.max_no_contact < 0.25 * c.no_contact_duration


def test_a_robot_pushed_over_is_declared_fallen_before_it_hits_the_ground() -> None:
    """A 60 N s lateral push (mid-step 3, over 0.1 s) knocks the walking robot over; the
    detector declares it within 1 s of the push's start and no later than the walk test's
    ground-truth criterion (0.5 rad of roll / pitch or the CoM below 0.6 m)."""
    detector = FallDetector()
    seen = []

    def on_tick(state, ctl) -> None:
        feet = [ctl.model.foot_pose(side)[0] for side in (LEFT, RIGHT)]
        if not detector.fallen and detector.update(
                observe(state.t, state.base_pos, state.base_quat, feet)):
            seen.append(state.t)

    rec = run_condition(Condition('pushed_over', 0.4, steps=10, push=(3, (0.0, 60.0))),
                        on_tick=on_tick)
    push_start = 0.3 + 3 * 0.4 + 0.2       # weight shift, three steps, half a step
    assert rec.fell, 'the push did not knock the robot over'
    assert detector.fallen and 'tilted' in detector.reason
    assert push_start < seen[0] <= min(rec.fall_time, push_start + 1.0)

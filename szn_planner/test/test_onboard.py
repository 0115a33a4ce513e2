"""One touchdown of the onboard pipeline: PPN conditioned on the plan's step for this
touchdown, then the step loop's command for the next step."""
import numpy as np
import pytest

from szn_planner import pipeline
from szn_planner.mpc.scene import EgoState
from szn_planner.onboard import OnboardPipeline
from szn_planner.prediction import TrackInput
from szn_planner.step_loop import Touchdown


def _walker(track_id: int, start, velocity, t: float) -> TrackInput:
    """Eight 0.4 s samples of a pedestrian walking at ``velocity`` up to time ``t``."""
    times = t + 0.4 * np.arange(-7, 1)
    history = np.asarray(start) + np.outer(times, velocity)
    return TrackInput(track_id, history, np.ones(8, bool))


class _Recording:
    """The predictor, remembering the E_next it was conditioned on."""

    def __init__(self, predictor) -> None:
        self.inner, self.ego_next = predictor, []
        self.sensory_radius = predictor.sensory_radius

    def predict(self, position, ego_next, tracks, time):
        self.ego_next.append(np.array(ego_next))
        return self.inner.predict(position, ego_next, tracks, time=time)


@pytest.fixture(scope='module')
def onboard() -> OnboardPipeline:
    values = {'mode': 'dcbf', 'robot': 'paper'}
    loop = pipeline.step_loop(pipeline.load_planner(values), values)
    loop.set_goal((6.0, 0.0))
    predictor = pipeline.load_predictor({'calibration_coverage': 0.0})
    return OnboardPipeline(_Recording(predictor), loop)


def test_the_prediction_is_conditioned_on_the_plan_sent_for_this_step(onboard) -> None:
    walkers = [_walker(7, (3.0, 0.5), (-1.0, 0.0), 0.0), _walker(9, (2.0, -2.0), (0, 1.0), 0.0)]
    first = onboard.on_touchdown(Touchdown(EgoState(0.0, 0.0, 0.0, 0.0, 0.0), 0, 0),
                                 walkers, time=0.0)
    # no plan before the first touchdown: E_next is zero
    assert np.all(onboard.predictor.ego_next[0] == 0.0)
    assert sorted(first.pedestrians.ids) == [7, 9]
    assert first.command.step_index == 1            # the delay-compensated step
    # at the next touchdown the robot is where the plan said: step 1 conditions PPN
    x1 = first.plan.states[0]
    walkers = [_walker(7, (3.0, 0.5), (-1.0, 0.0), 0.4), _walker(9, (2.0, -2.0), (0, 1.0), 0.4)]
    second = onboard.on_touchdown(Touchdown(EgoState(*x1), 1, 1), walkers, time=0.4)
    planned = first.plan.states[1, :2] - first.plan.states[0, :2]
    np.testing.assert_allclose(onboard.predictor.ego_next[1], planned)
    assert np.linalg.norm(planned) > 0.0
    assert second.command.step_index == 2 and sorted(second.pedestrians.ids) == [7, 9]
    # the sets start at the walkers' present positions and move the way they walk
    ids = list(second.pedestrians.ids)
    walked = second.pedestrians.centers[ids.index(7), -1] - walkers[0].history[-1]
    assert walked[0] < -0.5

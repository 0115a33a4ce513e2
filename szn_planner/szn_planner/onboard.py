"""One touchdown of the onboard pipeline, ROS-free: predict the pedestrians, then plan.

At the touchdown that starts step q, PPN predicts the tracked pedestrians conditioned on
the robot's CoM step q as the plan sent at the previous touchdown has it (E_next; zero and
flagged absent before the first plan), and the step loop plans the command from that
prediction (:meth:`StepLoop.on_touchdown`). The ``szn_prediction`` and ``szn_mpc`` nodes
run these two calls on either side of a topic (the prediction node takes E_next from the
published FootstepPlan, which is the same plan); :class:`OnboardPipeline` runs them as one
call for whoever holds both in one process: ``szn bench`` with either robot model and
``tools/measure_latency.py --no-ros``.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from .mpc.scene import Pedestrians, Plan
from .prediction import PedestrianPredictor, TrackInput
from .step_loop import Command, StepLoop, Touchdown


@dataclass
class TouchdownResult:
    """What one touchdown produced: the command for the next step to execute, the plan
    behind it and the prediction it was planned among."""

    command: Command
    plan: Plan
    pedestrians: Pedestrians


class OnboardPipeline:
    """The predictor and the step loop behind :meth:`on_touchdown`."""

    def __init__(self, predictor: PedestrianPredictor, loop: StepLoop) -> None:
        self.predictor = predictor
        self.loop = loop

    def predict(self, touchdown: Touchdown, tracks: Sequence[TrackInput],
                time: float) -> Pedestrians:
        """PPN's sets of ``tracks`` at this touchdown (``time`` [s]: the calibration's
        clock), conditioned on the planned step ``touchdown.step_index``."""
        ego_next, _ = self.loop.conditioning_step(touchdown.step_index)
        position = np.array([touchdown.state.x, touchdown.state.y])
        result = self.predictor.predict(position, ego_next, list(tracks), time=time)
        return Pedestrians.from_predictions(result.predictions,
                                            {t.track_id: t.history for t in tracks})

    def on_touchdown(self, touchdown: Touchdown, tracks: Sequence[TrackInput],
                     time: float) -> TouchdownResult:
        """Predict, then plan: the command for the next step to execute."""
        pedestrians = self.predict(touchdown, tracks, time)
        result = self.loop.on_touchdown(touchdown, pedestrians)
        return TouchdownResult(result.command, result.plan, pedestrians)

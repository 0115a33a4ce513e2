"""The robot-model interface of the trial loop (``szn_bench.episode.run_trial``).

A robot model walks one step per call: :meth:`RobotModel.step` takes the command the
planner sent at a touchdown and returns the next touchdown (the achieved LIP state the
planner sees there) and how the robot moved in between, as the crowd needs it. The trial
loop owns everything else (the crowd, perception, the onboard pipeline, the per-step
metrics), so the ROM robots (``szn_bench.rom_robots``) and the MuJoCo robot
(``szn_bench.mujoco_trial``) meet the same crowd the same way.

Instants are counted in the model's own ticks from the start of step 0 (the ROM: one tick
per step; the MuJoCo robot: its 500 Hz controller ticks), so crowd frames, CoM samples and
touchdowns line up exactly, without floating-point time.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np

from szn_bench import safety
from szn_planner.step_loop import Command, Touchdown


@dataclass(frozen=True)
class RobotTouchdown:
    """A touchdown as the trial loop sees it."""

    tick: int                 # when: model ticks since step 0 started
    time: float               # the same instant [s]
    touchdown: Touchdown      # the planner's view: achieved LIP state (scene frame), q, stance
    step_speed: float = 0.0     # mean CoM speed over the step that ended here (q >= 1) [m/s]
    step_distance: float = 0.0  # distance the CoM covered in that step [m]

    @property
    def position(self) -> np.ndarray:
        """The CoM (x, y) in the scene [m]."""
        return np.array([self.touchdown.state.x, self.touchdown.state.y])

    @property
    def step_index(self) -> int:
        """q, the step that starts here."""
        return self.touchdown.step_index


@dataclass(frozen=True)
class CrowdInput:
    """One crowd sub-step during a walking step: the crowd advances ``dt`` seconds
    (``ticks`` model ticks) from tick ``tick`` around the robot at ``position`` moving at
    ``velocity`` (scene frame)."""

    tick: int
    ticks: int
    dt: float                 # [s]
    position: np.ndarray      # [m]
    velocity: np.ndarray      # [m/s]


@dataclass
class StepMotion:
    """What one walking step produced: the crowd's sub-steps in it (in time order, the
    first at the touchdown it started from) and the touchdown it ended with (None: the
    robot fell, and the trial ends)."""

    crowd_inputs: list[CrowdInput]
    touchdown: RobotTouchdown | None


@dataclass
class CrowdFrame:
    """The crowd at model tick ``tick``."""

    tick: int
    ids: np.ndarray
    positions: np.ndarray


def crowd_between(a: CrowdFrame, b: CrowdFrame, tick: float) -> tuple[np.ndarray, np.ndarray]:
    """Ids and positions at ``tick`` between frames ``a`` and ``b``: the pedestrians in both
    interpolated linearly (the crowd's own resolution), the others as ``a`` has them."""
    i0, i1 = safety.pairs_by_id(a.ids, b.ids)
    s = 0.0 if b.tick == a.tick else (tick - a.tick) / (b.tick - a.tick)
    pos = a.positions.copy()
    pos[i0] = a.positions[i0] + s * (b.positions[i1] - a.positions[i0])
    return a.ids.copy(), pos


class CrowdView(Protocol):
    """What a robot model may read of the crowd at a touchdown (the ORCA floor does)."""

    @property
    def positions(self) -> np.ndarray: ...

    @property
    def velocities(self) -> np.ndarray: ...


class RobotModel(Protocol):
    """A robot the trial loop walks, one step per :meth:`step`."""

    result_type: type         # the trial's result: TrialResult or a subclass with more

    def start(self) -> RobotTouchdown | None:
        """Stand up and reach the touchdown that starts step 0 (None: fell first)."""

    def step(self, command: Command | None, crowd: CrowdView) -> StepMotion:
        """Walk from the last touchdown to the next. ``command``: what the planner sent
        at that touchdown (None: the model walks by itself, as the ROM floors do);
        ``crowd``: the crowd at that touchdown."""

    def judge(self, frames: list[CrowdFrame]) -> safety.SafetyLog:
        """The safety log of the whole walk among the crowd's frames, sampled and judged
        at the model's own resolution."""

    def finish(self, result) -> None:
        """Write what only this model knows into the trial's result (falls, commands)."""

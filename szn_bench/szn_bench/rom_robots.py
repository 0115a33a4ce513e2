"""The ROM-level robot models of ``szn bench`` (paper Experiment 2), ROS-free.

- :class:`LipRobot`: the planner's own LIP with the robot profile's bounds. Each step it
  executes, exactly (x_{q+1} = Phi(x_q, u(command))), the command for that step as the low
  level latches it: the one sent at the previous touchdown under delay compensation, the
  one just sent without it; with none for the step it steps in place.
- :class:`StraightWalker`: the blind floor, a LIP walking straight at the goal.
- :class:`OrcaRobot`: the ORCA floor, a holonomic RVO2 agent among the pedestrians.

One tick is one walking step, so the crowd advances once per step (0.4 s) around the
robot's touchdown position moving at the step's mean velocity, and safety is judged on
the straight line between touchdowns (``szn_bench.safety``).
"""
from __future__ import annotations

import math

import numpy as np

from szn_bench import safety
from szn_bench.trial import TrialResult
from szn_bench.robot_model import CrowdFrame, CrowdInput, CrowdView, RobotTouchdown, StepMotion
from szn_planner.lip import LipParams, rollout, toward_goal_controls
from szn_planner.mpc.scene import EgoState
from szn_planner.step_loop import Command, Touchdown


class _RomRobot:
    """A robot whose state is the LIP's x = (x, y, v, theta, vl), one tick per step."""

    result_type = TrialResult

    def __init__(self, lip: LipParams, start) -> None:
        self.lip = lip
        self.x = np.array([float(start[0]), float(start[1]), 0.0, 0.0, 0.0])
        self.q = 0
        self.samples: list[np.ndarray] = [self.x[:2].copy()]   # the CoM at each touchdown

    def start(self) -> RobotTouchdown:
        return self._touchdown(0.0)

    def _touchdown(self, speed: float) -> RobotTouchdown:
        T = self.lip.step_duration
        return RobotTouchdown(self.q, self.q * T, Touchdown(EgoState(*self.x), self.q,
                                                            self.q % 2),
                              step_speed=speed, step_distance=speed * T)

    def next_state(self, command: Command | None, crowd: CrowdView) -> np.ndarray:
        """x at the next touchdown."""
        raise NotImplementedError

    def step(self, command: Command | None, crowd: CrowdView) -> StepMotion:
        T = self.lip.step_duration
        x_next = self.next_state(command, crowd)
        velocity = (x_next[:2] - self.x[:2]) / T
        motion = CrowdInput(self.q, 1, T, self.x[:2], velocity)
        self.x, self.q = x_next, self.q + 1
        self.samples.append(self.x[:2].copy())
        return StepMotion([motion], self._touchdown(float(np.linalg.norm(velocity))))

    def judge(self, frames: list[CrowdFrame]) -> safety.SafetyLog:
        """Step q: the robot from touchdown q to q + 1 on a straight line, the pedestrians
        between their frames (paired by id); those not in the frame of touchdown q - 1
        (of touchdown 0 for step 0) are unseen (``szn_bench.safety``)."""
        log = safety.SafetyLog()
        for q in range(min(len(frames), len(self.samples)) - 1):
            a, b = frames[q], frames[q + 1]
            seen = frames[max(q - 1, 0)].ids
            log.add(q, self.samples[q], self.samples[q + 1], a.positions, b.positions,
                    self.lip.step_duration, safety.pairs_by_id(a.ids, b.ids),
                    unseen=safety.unseen_rows(a.ids, b.ids, seen))
        return log

    def finish(self, result) -> None:
        """Nothing beyond the common metrics."""


class LipRobot(_RomRobot):
    """The planner's LIP executing the planner's commands, as latched by the low level."""

    def __init__(self, lip: LipParams, start) -> None:
        super().__init__(lip, start)
        self.received: Command | None = None

    def next_state(self, command: Command | None, crowd: CrowdView) -> np.ndarray:
        q = self.q
        if command is not None and command.step_index == q:
            executing = command             # a planner without delay compensation
        elif self.received is not None and self.received.step_index == q:
            executing = self.received       # sent at the previous touchdown for this step
        else:
            executing = Command(q, 0.0, 0.0, 0.0, q % 2)    # none: step in place
        if command is not None:
            self.received = command
        u = executing.control(self.lip, self.x[2], self.x[4])
        return rollout(self.lip, self.x, u[None])[1]


class StraightWalker(_RomRobot):
    """The blind floor: a LIP walking straight at the goal, v_loc 0.5 m/s for the paper's
    0.2 m steps (in proportion for longer ones), whatever the crowd does."""

    def __init__(self, lip: LipParams, start, goal) -> None:
        super().__init__(lip, start)
        self.goal = np.asarray(goal, dtype=float)

    def next_state(self, command: Command | None, crowd: CrowdView) -> np.ndarray:
        u = toward_goal_controls(self.lip, self.x, self.goal, 1,
                                 v_desired=2.5 * self.lip.dx_bounds[1])[0]
        return rollout(self.lip, self.x, u[None])[1]


class OrcaRobot(_RomRobot):
    """The ORCA floor: each step one RVO2 step of a holonomic agent of ``radius`` capped
    at ``max_speed`` among the pedestrians (radius 0.3, their velocities preferred), acting
    on the crowd of the present touchdown (no one-step delay)."""

    def __init__(self, lip: LipParams, start, goal, max_speed: float,
                 radius: float = 0.5) -> None:
        super().__init__(lip, start)
        self.goal = np.asarray(goal, dtype=float)
        self.max_speed, self.radius = max_speed, radius
        self.velocity = np.zeros(2)

    def next_state(self, command: Command | None, crowd: CrowdView) -> np.ndarray:
        T, x = self.lip.step_duration, self.x
        v = orca_velocity(x[:2], self.velocity, self.goal, crowd.positions, crowd.velocities,
                          T, self.max_speed, self.radius)
        x_next = np.array([x[0] + v[0] * T, x[1] + v[1] * T, float(np.linalg.norm(v)),
                           math.atan2(v[1], v[0]) if np.linalg.norm(v) > 1e-6 else x[3], 0.0])
        self.velocity = (x_next[:2] - x[:2]) / T
        return x_next


def orca_velocity(pos, vel, goal, peds_pos, peds_vel, dt: float, v_max: float,
                  radius: float = 0.5) -> np.ndarray:
    """One RVO2 step of a holonomic agent at ``pos`` moving at ``vel`` toward ``goal``:
    its new velocity [m/s]."""
    import pyrvo
    sim = pyrvo.RVOSimulator()
    sim.set_time_step(dt)
    for p, v in zip(peds_pos, peds_vel):
        k = sim.add_agent(tuple(p), 5.0, 10, 2.0, 2.0, 0.3, 1.8, tuple(v))
        sim.set_agent_pref_velocity(k, tuple(v))
    r = sim.add_agent(tuple(pos), 5.0, 10, 2.0, 2.0, radius, v_max, tuple(vel))
    d = np.asarray(goal) - pos
    dist = float(np.linalg.norm(d))
    sim.set_agent_pref_velocity(r, tuple(d / max(dist, 1e-9) * min(v_max, dist / dt)))
    sim.do_step()
    return np.array(sim.get_agent_velocity(r).to_tuple(), dtype=float)

"""The one trial loop (szn_bench.episode.run_trial) and its robot-model interface
(szn_bench.robot_model): whatever a robot model reports of its walk is what the crowd, the
metrics and the safety judgement see, and the planner's commands reach the robot."""
from __future__ import annotations

import numpy as np
import pytest

from szn_bench import safety
from szn_bench.episode import run_trial
from szn_bench.trial import TrialResult, TrialSpec
from szn_bench.robot_model import CrowdFrame, CrowdInput, RobotTouchdown, StepMotion
from szn_planner.mpc.scene import EgoState
from szn_planner.step_loop import Command, Touchdown

SUB_STEPS = 4             # crowd sub-steps per walking step
SPEED = 0.5               # [m/s]


class ScriptedRobot:
    """Walks +x at SPEED whatever it is told, ticks of 0.1 s, and keeps what it was given."""

    result_type = TrialResult

    def __init__(self, start) -> None:
        self.xy = np.asarray(start, dtype=float)
        self.q = 0
        self.commands: list[Command | None] = []
        self.frames: list[CrowdFrame] = []
        self.finished = False

    def _touchdown(self, moved: bool) -> RobotTouchdown:
        state = EgoState(float(self.xy[0]), float(self.xy[1]), SPEED if moved else 0.0, 0.0,
                         0.0)
        return RobotTouchdown(SUB_STEPS * self.q, 0.4 * self.q,
                              Touchdown(state, self.q, self.q % 2),
                              step_speed=SPEED if moved else 0.0,
                              step_distance=0.4 * SPEED if moved else 0.0)

    def start(self) -> RobotTouchdown:
        return self._touchdown(False)

    def step(self, command: Command | None, crowd) -> StepMotion:
        self.commands.append(command)
        v = np.array([SPEED, 0.0])
        inputs = [CrowdInput(SUB_STEPS * self.q + i, 1, 0.1, self.xy + v * 0.1 * i, v)
                  for i in range(SUB_STEPS)]
        self.xy = self.xy + v * 0.4
        self.q += 1
        return StepMotion(inputs, self._touchdown(True))

    def judge(self, frames: list[CrowdFrame]) -> safety.SafetyLog:
        self.frames = frames
        return safety.SafetyLog()

    def finish(self, result) -> None:
        self.finished = True


@pytest.fixture
def head_on(tmp_path):
    """A person on rails from (5.3, 0) toward -x at 1 m/s; the robot starts at (0, 0)."""
    scene = tmp_path / 'head_on.yaml'
    scene.write_text('size: [8.0, 3.0]\norigin: [-1.0, -1.5]\nrobot_start: [0.0, 0.0]\n'
                     'robot_goal: [6.0, 0.0]\non_arrival: stop\ncrowd: kinematic\n'
                     'pedestrians:\n  - {start: [5.3, 0.0], waypoints: [[-5.0, 0.0]], '
                     'speed: 1.0}\n')
    return str(scene)


def test_the_loop_steps_the_crowd_as_the_robot_model_reports_and_hands_it_the_commands(
        head_on) -> None:
    robot = ScriptedRobot((0.0, 0.0))
    spec = TrialSpec('decoupled', 'kinematic', pedestrians=1, visible=False, max_steps=5,
                     scenario=head_on, robot='paper')
    res = run_trial(spec, robot=robot)
    assert robot.finished
    # the metrics are the robot model's reports
    assert res.steps == 5 and not res.reached
    assert res.speeds == [SPEED] * 5
    assert res.path_length == pytest.approx(5 * 0.4 * SPEED)
    # the planner's command of each touchdown q reached the robot (delay compensation:
    # it is for step q + 1)
    assert len(robot.commands) == 5 and len(res.statuses) == 5
    assert [c.step_index for c in robot.commands] == [1, 2, 3, 4, 5]
    # one crowd frame per reported sub-step and the last state: ticks 0..20, the person
    # 0.1 m closer in each
    assert [f.tick for f in robot.frames] == list(range(5 * SUB_STEPS + 1))
    xs = np.array([f.positions[0, 0] for f in robot.frames])
    assert np.allclose(np.diff(xs), -0.1)
    # the touchdown metrics saw the crowd at the touchdown instants
    assert res.touchdown_min_distance == pytest.approx(5.3 - 2.0 - 1.0)


def test_a_floor_gets_no_command_and_the_goal_ends_the_trial(head_on) -> None:
    robot = ScriptedRobot((4.5, 0.0))          # 1.5 m from the goal, 0.2 m per step
    spec = TrialSpec('orca', 'kinematic', pedestrians=1, visible=False, max_steps=20,
                     scenario=head_on, robot='paper')
    res = run_trial(spec, robot=robot)
    assert robot.commands == [None, None, None]
    assert res.reached and res.steps == 3          # 0.9 m from the goal after 3 steps
    assert [f.tick for f in robot.frames][-1] == 3 * SUB_STEPS

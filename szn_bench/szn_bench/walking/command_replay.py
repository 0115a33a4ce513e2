"""A benchmark trial's step commands walked again, open loop, on the MuJoCo robot.

``szn bench --robot-model mujoco --json FILE`` records, per trial, the command the
controller latched for every step. Walking that list again through the same robot model
(:class:`szn_bench.mujoco_trial.MujocoRobot`: the low level's clamp, the ALIP controller,
MuJoCo), without planner or crowd, tells whether a fall comes from the commands alone or
from the closed loop; editing the list in the JSON tells which command causes it
(``szn walk-test --replay FILE``).
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from szn_lowlevel.controller import ControllerParams

MAX_FILE_BYTES = 256 << 20       # a 200-trial JSON of several planners is tens of MB


@dataclass
class ReplayedStep:
    """One touchdown of the replay: the step that ended there and how it was walked."""

    touchdown: int                  # q: this touchdown ends step q - 1 and starts step q
    time: float                     # after step 0 started [s]
    command: tuple[float, float, float]    # (v, dtheta, vl) latched for the step it ends
    velocity: float                 # measured sagittal velocity at the touchdown [m/s]
    lateral_velocity: float         # ... and lateral [m/s]


@dataclass
class Replay:
    """What the robot did with the recorded commands."""

    steps: list[ReplayedStep] = field(default_factory=list)
    fell: bool = False
    fall_time: float = math.nan     # [s], as the benchmark's fall_time


def load_commands(path: Path, planner: str | None, trial: int
                  ) -> tuple[list[tuple[float, float, float]], str, float]:
    """The latched commands (v, dtheta, vl) of trial ``trial`` of ``planner`` (None: the
    file's only planner) in a ``szn bench --json`` file, its robot profile and its
    recorded fall time (NaN: none). ValueError with one line for anything else."""
    try:
        size = path.stat().st_size
    except OSError as exc:
        raise ValueError(f'{path}: {exc.strerror or exc}') from None
    if size > MAX_FILE_BYTES:
        raise ValueError(f'{path}: {size} bytes, more than a benchmark JSON holds')
    try:
        doc = json.loads(path.read_text(encoding='utf-8'))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ValueError(f'{path}: not a szn bench JSON file ({exc})') from None
    trials = doc.get('trials') if isinstance(doc, dict) else None
    if not isinstance(trials, dict) or not trials:
        raise ValueError(f'{path}: no "trials" of a szn bench --json file')
    if planner is None:
        if len(trials) != 1:
            raise ValueError(f'{path} holds planners {", ".join(sorted(trials))}: choose one '
                             'with --replay-planner')
        planner = next(iter(trials))
    if planner not in trials:
        raise ValueError(f'{path}: no planner {planner!r} (it has {", ".join(sorted(trials))})')
    runs = trials[planner]
    if not isinstance(runs, list) or not 0 <= trial < len(runs):
        raise ValueError(f'{path}: planner {planner!r} has {len(runs)} trials, no trial {trial}')
    run = runs[trial]
    commands = run.get('commands') if isinstance(run, dict) else None
    if not isinstance(commands, list) or not commands:
        raise ValueError(f'{path}: trial {trial} of {planner!r} has no step commands (only '
                         '--robot-model mujoco trials record them)')
    out = []
    for i, c in enumerate(commands):
        if (not isinstance(c, list) or len(c) != 3
                or not all(isinstance(x, (int, float)) and math.isfinite(x) for x in c)):
            raise ValueError(f'{path}: command {i} of trial {trial} is not three finite '
                             f'numbers (v, dtheta, vl): {str(c)[:60]}')
        out.append((float(c[0]), float(c[1]), float(c[2])))
    spec = run.get('spec') if isinstance(run.get('spec'), dict) else {}
    robot = spec.get('robot', 'envelope')
    fall = run.get('fall_time')
    recorded = float(fall) if run.get('fell') and isinstance(fall, (int, float)) else math.nan
    return out, str(robot), recorded


def replay(commands: list[tuple[float, float, float]], robot: str = 'envelope',
           hold_steps: int = 3, params: ControllerParams | None = None) -> Replay:
    """Walk ``commands`` (one per step, as the benchmark latched them), then the last
    one ``hold_steps`` steps more, on the MuJoCo robot held to the robot profile
    ``robot``, with the controller's constants ``params`` (default: the node's); stops at
    a fall. (A trial records a step's command at the touchdown that ends it: the step a
    robot fell in has none, and holding the last one walks it.)"""
    commands = list(commands) + list(commands[-1:]) * max(hold_steps, 0)
    from szn_bench.mujoco_trial import MujocoRobot, SceneFrame
    from szn_bench.trial import TrialSpec
    from szn_bench.walking.walk_test import CONTROL_PERIOD
    from szn_planner.step_loop import Command
    model = MujocoRobot(TrialSpec(planner='decoupled', robot=robot), SceneFrame((0.0, 0.0)),
                        params=params)
    out = Replay()
    touchdown = model.start()
    for q, (v, dtheta, vl) in enumerate(commands):
        if touchdown is None:
            break
        touchdown = model.step(Command(q, v, vl, dtheta, 0), None).touchdown
        if touchdown is not None:
            ego = touchdown.touchdown.state
            out.steps.append(ReplayedStep(touchdown.touchdown.step_index, touchdown.time,
                                          tuple(model.commands[-1]), ego.v, ego.vl))
    out.fell = model.fell
    if model.fell:
        out.fall_time = model.fall_tick * CONTROL_PERIOD
    return out

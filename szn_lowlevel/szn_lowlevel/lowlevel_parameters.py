"""The ``lowlevel_controller`` node's parameters (ROS-free): one table, and the settings
that may change while the robot walks (the fall thresholds, the fallen damping and the
two timeouts); the gait (CoM height, step time and width), the model, the envelope and
the rates are fixed at start.

Each parameter is declared once (:func:`szn_util.parameters.param`) on the dataclass
that takes it: the gait on :class:`~szn_lowlevel.controller.ControllerParams`, the fall
thresholds on :class:`~szn_lowlevel.fall_detector.FallConfig`, the other live settings on
:class:`LowLevelSettings` and what only the node reads on :class:`LowLevelNodeSettings`;
``LOWLEVEL_PARAMETERS`` is their table.
"""
from __future__ import annotations

from dataclasses import dataclass

from szn_util.parameters import defaults, from_values, param, table, validate

from .controller import ControllerParams
from .fall_detector import FallConfig


@dataclass(frozen=True)
class LowLevelSettings:
    """What the running controller takes from its live parameters."""

    fall: FallConfig
    fallen_damping: float = param(5.0, 'joint damping once fallen: no torque, no stiffness '
                                  '[N m s/rad]', (0.0, 1e3), live=True)
    command_timeout: float = param(1.0, 'a StepCommand older than this at a touchdown is '
                                   'ignored: step in place [s]', (0.0, 60.0), live=True)
    state_timeout: float = param(2.0, 'no robot state for this long (wall time): status '
                                 'STATE_NO_STATE [s]', (0.01, 600.0), live=True)

    def __post_init__(self) -> None:
        validate(self)


@dataclass(frozen=True)
class LowLevelNodeSettings:
    """The parameters the node reads itself, once at start."""

    control_rate: float = param(500.0, 'highest control rate [Hz]', (1.0, 10000.0))
    physics_timestep: float = param(0.0005, 'simulator tick, to fill JointCommand.tick in '
                                    'lockstep [s]; 0: leave tick 0', (0.0, 1.0))
    model_path: str = param('', 'MJCF file; empty: the packaged digit_like.xml')
    robot: str = param('envelope', "the robot envelope every command is held to: 'envelope' "
                       "(measured, shipped), 'paper' or a YAML file")
    planner_node: str = param('szn_mpc', 'the node whose StepCommands are executed (its '
                              'publisher, paired by GID); others are ignored and reported; '
                              'relative names are in this node\'s namespace')
    state_node: str = param('digit_bridge', 'the node whose joint states and odometry are '
                            'the robot state (the simulator, or the hardware driver); '
                            'others are ignored and reported')
    status_period: float = param(0.5, 'status and /diagnostics at least this often (wall '
                                 'time) [s]', (0.01, 600.0))
    wait_for_step_command: bool = param(
        False, 'lockstep simulation only: hold the state step_command_delay after each '
        'touchdown until the StepCommand answering that touchdown has arrived, so the '
        'simulation waits for the planner')
    step_command_delay: float = param(
        0.1, 'with wait_for_step_command: the command answering a touchdown is applied this '
        'long after it (robot time), not on arrival; at least the mocap period, below the '
        "planner's prediction_timeout [s]", (0.0, 1.0))
    step_command_wait_limit: float = param(10.0, 'with wait_for_step_command: after this '
                                           'much wall time waiting go on without the '
                                           'command [s]', (0.01, 600.0))

    def __post_init__(self) -> None:
        validate(self)


LOWLEVEL_PARAMETERS = table(LowLevelNodeSettings, ControllerParams, FallConfig,
                            LowLevelSettings)


def controller_params(values: dict) -> ControllerParams:
    """The walking controller's constants of parameter values (by name; the rest of
    ControllerParams keeps its defaults)."""
    return from_values(ControllerParams, {**defaults(LOWLEVEL_PARAMETERS), **values})


def lowlevel_settings(values: dict) -> LowLevelSettings:
    """The live settings of parameter values; ValueError when they break a rule."""
    v = {**defaults(LOWLEVEL_PARAMETERS), **values}
    return from_values(LowLevelSettings, v, fall=from_values(FallConfig, v))

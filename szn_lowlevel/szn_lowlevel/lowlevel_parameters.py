"""The ``lowlevel_controller`` node's parameters (ROS-free): one table, and the settings
that may change while the robot walks (the fall thresholds, the fallen damping and the
two timeouts); the gait (CoM height, step time and width), the model, the envelope and
the rates are fixed at start."""
from __future__ import annotations

import math
from dataclasses import dataclass

from szn_util.parameters import defaults, Param

from .fall_detector import FallConfig

_F = FallConfig()

LOWLEVEL_PARAMETERS = (
    Param('control_rate', 500.0, 'highest control rate [Hz]', (1.0, 10000.0)),
    Param('command_timeout', 1.0, 'a StepCommand older than this at a touchdown is '
          'ignored: step in place [s]', (0.0, 60.0), live=True),
    Param('physics_timestep', 0.0005, 'simulator tick, to fill JointCommand.tick in '
          'lockstep [s]; 0: leave tick 0', (0.0, 1.0)),
    Param('com_height', 0.95, 'ALIP H: CoM height [m]', (0.3, 2.0)),
    Param('step_duration', 0.4, 'T [s]', (0.1, 2.0)),
    Param('step_width', 0.4, 'lateral foot spacing W [m]', (0.05, 1.0)),
    Param('swing_clearance', 0.10, 'swing apex above the ground [m]', (0.0, 0.5)),
    Param('model_path', '', 'MJCF file; empty: the packaged digit_like.xml'),
    Param('robot', 'envelope', "the robot envelope every command is held to: 'envelope' "
          "(measured, shipped), 'paper' or a YAML file"),
    Param('fall_min_base_height', _F.min_base_height, 'a pelvis lower than this above the '
          'ground is a fall [m]', (0.01, 5.0), live=True),
    Param('fall_max_tilt', _F.max_tilt, 'a pelvis z axis further than this from the '
          'vertical is a fall [rad]', (0.01, 3.14), live=True),
    Param('fall_contact_height', _F.contact_height, 'a sole within this of the ground '
          'counts as in contact [m]', (1e-3, 1.0), live=True),
    Param('fall_no_contact_duration', _F.no_contact_duration, 'no foot in contact for this '
          'long is a fall [s]', (1e-3, 60.0), live=True),
    Param('fall_confirm_time', _F.confirm_time, 'height or tilt beyond its bound for this '
          'long is a fall [s]', (0.0, 10.0), live=True),
    Param('ground_height', _F.ground_height, 'world z of the ground [m]', (-1e3, 1e3),
          live=True),
    Param('fallen_damping', 5.0, 'joint damping once fallen: no torque, no stiffness '
          '[N m s/rad]', (0.0, 1e3), live=True),
    Param('state_timeout', 2.0, 'no robot state for this long (wall time): status '
          'STATE_NO_STATE [s]', (0.01, 600.0), live=True),
    Param('status_period', 0.5, 'status and /diagnostics at least this often (wall time) '
          '[s]', (0.01, 600.0)),
    Param('wait_for_step_command', False, 'lockstep simulation only: hold the state '
          'step_command_delay after each touchdown until the StepCommand answering that '
          'touchdown has arrived, so the simulation waits for the planner'),
    Param('step_command_delay', 0.1, 'with wait_for_step_command: the command answering a '
          'touchdown is applied this long after it (robot time), not on arrival; at least '
          "the mocap period, below the planner's prediction_timeout [s]", (0.0, 1.0)),
    Param('step_command_wait_limit', 10.0, 'with wait_for_step_command: after this much wall '
          'time waiting go on without the command [s]', (0.01, 600.0)),
)


@dataclass(frozen=True)
class LowLevelSettings:
    """What the running controller takes from its live parameters."""

    fall: FallConfig
    fallen_damping: float          # [N m s/rad]
    command_timeout: float         # [s]
    state_timeout: float           # [s]


def lowlevel_settings(values: dict) -> LowLevelSettings:
    """The live settings of parameter values; ValueError when they break a rule."""
    v = {**defaults(LOWLEVEL_PARAMETERS), **values}
    fall = FallConfig(min_base_height=v['fall_min_base_height'], max_tilt=v['fall_max_tilt'],
                      contact_height=v['fall_contact_height'],
                      no_contact_duration=v['fall_no_contact_duration'],
                      confirm_time=v['fall_confirm_time'], ground_height=v['ground_height'])
    if not (math.isfinite(v['fallen_damping']) and v['fallen_damping'] >= 0.0):
        raise ValueError(f"fallen_damping must be finite and >= 0, not {v['fallen_damping']}")
    return LowLevelSettings(fall, v['fallen_damping'], v['command_timeout'], v['state_timeout'])

"""The low level's ``robot/lowlevel_status`` (szn_msgs/LowLevelStatus) and the same facts
as ``/diagnostics`` (diagnostic_msgs/DiagnosticArray), with a level that standard tools
(rqt_robot_monitor, the aggregator) show."""
from __future__ import annotations

import math

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue

from szn_msgs.msg import LowLevelStatus

from .command_ledger import CommandLedger
from .fall_detector import FallDetector


STATE_WORDS = {LowLevelStatus.STATE_WALKING: 'walking', LowLevelStatus.STATE_FALLEN: 'fallen',
               LowLevelStatus.STATE_NO_STATE: 'no robot state'}
COMMAND_WORDS = {LowLevelStatus.COMMAND_NONE: 'none', LowLevelStatus.COMMAND_ACCEPTED: 'accepted',
                 LowLevelStatus.COMMAND_CLAMPED: 'clamped',
                 LowLevelStatus.COMMAND_REFUSED: 'refused',
                 LowLevelStatus.COMMAND_BRAKING: 'braking branch'}


def diagnostics(status: LowLevelStatus, name: str, hardware_id: str,
                sources: str = '') -> DiagnosticArray:
    """``status`` as a one-entry DiagnosticArray: ERROR when fallen, WARN without a robot
    state, with a clamped or refused command or with ``sources`` (the note on publishers
    other than the trusted ones of the command and state topics), OK otherwise."""
    if status.state == LowLevelStatus.STATE_FALLEN:
        level = DiagnosticStatus.ERROR
    elif status.state == LowLevelStatus.STATE_NO_STATE or sources or status.command in (
            LowLevelStatus.COMMAND_CLAMPED, LowLevelStatus.COMMAND_REFUSED,
            LowLevelStatus.COMMAND_BRAKING):
        level = DiagnosticStatus.WARN
    else:
        level = DiagnosticStatus.OK
    state, command = STATE_WORDS[status.state], COMMAND_WORDS[status.command]
    values = {'state': state, 'command': command, 'step_index': status.step_index,
              'base_height [m]': f'{status.base_height:.3f}', 'tilt [rad]': f'{status.tilt:.3f}',
              'clamped_commands': status.clamped_commands,
              'refused_commands': status.refused_commands,
              'braking_steps': status.braking_steps,
              'foreign publishers': sources or 'none'}
    entry = DiagnosticStatus(level=level, name=name, hardware_id=hardware_id,
                             message=status.message or f'{state}, command {command}',
                             values=[KeyValue(key=k, value=str(v)) for k, v in values.items()])
    out = DiagnosticArray(status=[entry])
    out.header.stamp = status.header.stamp
    return out


def status_message(state: int, ledger: CommandLedger, detector: FallDetector, step_index: int,
                   wait_note: str = '', sources: str = '') -> LowLevelStatus:
    """The status (header left to the caller): ``state`` (STATE_*), what ``ledger`` did
    with the newest command, ``detector``'s last observation and fall, the lockstep wait's
    ``wait_note`` and the ``sources`` note on foreign publishers ('' when none)."""
    obs = detector.last
    msg = LowLevelStatus(state=state, command=ledger.action, step_index=step_index,
                         base_height=obs.base_height if obs else math.nan,
                         tilt=obs.tilt if obs else math.nan,
                         clamped_commands=ledger.clamped, refused_commands=ledger.refused,
                         braking_steps=ledger.braking_steps)
    if state == LowLevelStatus.STATE_FALLEN:
        msg.message = (f'{detector.reason} at t = {detector.fall_time:.3f} s; '
                       f'joints damped, StepCommands refused')
    elif state == LowLevelStatus.STATE_NO_STATE:
        msg.message = 'no valid robot state: no joint command sent'
    else:
        msg.message = '; '.join(m for m in ('lockstep: ' + wait_note if wait_note else '',
                                            ledger.message, sources) if m)
    return msg

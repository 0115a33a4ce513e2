"""How close normal walking in the robot envelope comes to the fall detector's thresholds.

``python -m szn_bench.walking.fall_margins [--steps N]`` walks the conditions of
:data:`NORMAL_CONDITIONS` in-process (the walking controller on the MuJoCo model, no ROS)
and prints, per condition, the lowest pelvis height, the largest pelvis tilt, the highest
the lower sole rose and the longest time without a foot in contact, next to the
:class:`~szn_lowlevel.fall_detector.FallConfig` defaults, and whether the detector fired.
The defaults' docstring quotes its numbers.
"""
from __future__ import annotations

import argparse
import math
import sys
from dataclasses import dataclass

from szn_bench.walking.walk_test import PUSH_IMPULSE, Condition, run_condition
from szn_lowlevel.controller import LEFT, RIGHT
from szn_lowlevel.fall_detector import FallConfig, FallDetector, observe

# Normal walking: the envelope's corners (speed -0.3..0.7 m/s, 0.26 rad turns, 0.1 m side
# steps), 1.0 m/s straight (walk-tested, beyond the envelope's bound), the walk test's
# 6 N s pushes and the largest pushes found that the robot still recovers from.
NORMAL_CONDITIONS = (
    Condition('v-0.3', -0.3),
    Condition('v0.0', 0.0),
    Condition('v0.4', 0.4),
    Condition('v0.7', 0.7),
    Condition('v1.0', 1.0),
    Condition('turn+0.26', 0.4, 0.26),
    Condition('turn-0.26', 0.4, -0.26),
    Condition('v0.0_side+0.1', 0.0, lateral_step=0.1),
    Condition('v0.4_side-0.1', 0.4, lateral_step=-0.1),
    Condition('v0.4_turn+0.26_side+0.1', 0.4, 0.26, lateral_step=0.1),
    Condition('push_forward', 0.4, push=(10, (PUSH_IMPULSE, 0.0))),
    Condition('push_lateral', 0.4, push=(10, (0.0, PUSH_IMPULSE))),
    Condition('push_lateral_30', 0.4, push=(10, (0.0, 30.0))),
    Condition('push_forward_40', 0.4, push=(10, (40.0, 0.0))),
)


@dataclass
class Margins:
    """Extremes of one walk (see the module docstring)."""

    name: str
    min_base_height: float = math.inf     # [m]
    max_tilt: float = 0.0                 # [rad]
    max_lower_sole: float = 0.0           # [m]
    max_no_contact: float = 0.0           # [s]
    fell: bool = False                    # the walk test's ground truth
    detected: str = ''                    # the detector's reason, empty when it did not fire


def measure(cond: Condition, steps: int, config: FallConfig | None = None) -> Margins:
    """Walk ``cond`` for ``steps`` steps and record its extremes."""
    config = config or FallConfig()
    detector = FallDetector(config)
    out = Margins(cond.name)
    contact = {'at': None}

    def on_tick(state, ctl) -> None:
        feet = [ctl.model.foot_pose(side)[0] for side in (LEFT, RIGHT)]
        obs = observe(state.t, state.base_pos, state.base_quat, feet, config.ground_height)
        out.min_base_height = min(out.min_base_height, obs.base_height)
        out.max_tilt = max(out.max_tilt, obs.tilt)
        lower = min(obs.foot_heights)
        out.max_lower_sole = max(out.max_lower_sole, lower)
        if contact['at'] is None or lower <= config.contact_height:
            contact['at'] = obs.t
        out.max_no_contact = max(out.max_no_contact, obs.t - contact['at'])
        if detector.update(obs) and not out.detected:
            out.detected = detector.reason

    cond = Condition(cond.name, cond.velocity, cond.heading_change, steps, cond.push,
                     cond.lateral_step)
    out.fell = run_condition(cond, on_tick=on_tick).fell
    return out


def main(argv: list[str] | None = None) -> int:
    """Print the margins table; exit 1 when the detector fired on a walk that did not fall."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--steps', type=int, default=40, help='steps per condition')
    args = parser.parse_args(argv)
    c = FallConfig()
    print(f'{"condition":26s} {"min h [m]":>9s} {"max tilt":>9s} {"sole [m]":>9s} '
          f'{"no contact":>10s}  detector')
    print(f'{"(thresholds)":26s} {c.min_base_height:9.3f} {c.max_tilt:9.3f} '
          f'{c.contact_height:9.3f} {c.no_contact_duration:10.3f}')
    false_positive = False
    for cond in NORMAL_CONDITIONS:
        m = measure(cond, args.steps, c)
        false_positive |= bool(m.detected) and not m.fell
        print(f'{m.name:26s} {m.min_base_height:9.3f} {m.max_tilt:9.3f} '
              f'{m.max_lower_sole:9.3f} {m.max_no_contact:10.3f}  '
              f'{m.detected or "-"}{"  (fell)" if m.fell else ""}', flush=True)
    return 1 if false_positive else 0


if __name__ == '__main__':
    sys.exit(main())

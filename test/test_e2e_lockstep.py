"""End to end: two lockstep runs of one scene walk identically (issue 14, item 6).

The full graph under `szn launch` (MuJoCo bridge in lockstep, the low level, a visible
ORCA crowd of five, tracker, prediction, planner; `test/data/lockstep_replay.yaml`) runs
twice for 6 s of simulated time (about 15 steps, 25-40 s of wall time each here). Before
the low level waited for the planner at a fixed instant of each step, the crowd stepped
on its timer and the tracker gave up on late mocap after 20 ms, the two runs differed
from the second step on (paths by up to 7.6 cm); now every touchdown's LipState and every
StepCommand answer the same touchdowns and detections, with equal values. About one pair
of runs in three used to differ by 1e-15 (the tracker's first tracks born otherwise: the
crowd's first frames went out once the launcher's monitor had subscribed, sometimes before
the tracker had); the lockstep crowd now waits for the tracker (``mocap_wait_for_node``)
and 6 of 6 runs gave bit-identical predictions. The values are still compared to the
SQP's step tolerance (1e-3 m, m/s, rad; a last-bit difference can stop one run's SQP an
iteration earlier), far below what the runs differed by before.
"""
from __future__ import annotations

import json
from pathlib import Path

from test_e2e import DATA, domain, launch, read_bag, sec, step_tolerance

SCENE = DATA / 'lockstep_replay.yaml'


def _run(tmp_path: Path, name: str) -> tuple[dict, dict, str]:
    bag, summary = tmp_path / f'{name}.mcap', tmp_path / f'{name}.json'
    p = launch([str(SCENE), '--domain-id', str(domain()), '--record', str(bag),
                '--summary', str(summary), '--duration', '6', '--timeout', '120',
                '--headless'])
    out, _ = p.communicate(timeout=180)
    assert p.returncode in (0, 1), out[-3000:]          # goal reached or duration over
    assert json.loads(summary.read_text())['fell'] is False, out[-3000:]
    msgs = read_bag(bag, ['/robot/lip_state', '/planner/step_command',
                          '/prediction/pedestrians'])
    lips = {m.step_index: (m.x, m.y, m.sagittal_velocity, m.lateral_velocity, m.heading,
                           sec(m.header.stamp)) for m in msgs['/robot/lip_state']}
    commands = {sec(c.lip_state_stamp): (c.step_index, c.sagittal_velocity,
                                         c.lateral_velocity, c.heading_change,
                                         sec(c.detection_stamp))
                for c in msgs['/planner/step_command']}
    assert any(p.predictions for p in msgs['/prediction/pedestrians']), out[-3000:]
    return lips, commands, out


def _equal(a: tuple, b: tuple) -> bool:
    """Equal to the SQP's step tolerance (see the module docstring)."""
    tol = step_tolerance()
    return all(abs(x - y) <= tol for x, y in zip(a, b))


def test_two_lockstep_runs_of_a_scene_give_identical_trajectories(tmp_path: Path) -> None:
    lips_a, cmds_a, out_a = _run(tmp_path, 'a')
    lips_b, cmds_b, out_b = _run(tmp_path, 'b')
    for out in (out_a, out_b):
        # a wait that ran out of wall time would make the runs differ for a known reason
        assert 'lockstep: no StepCommand' not in out, out[-3000:]
    # the recorder starts on the first /clock and may miss the first touchdown, and the
    # stop at 6 s of graph time may come before or after the last one is recorded; every
    # touchdown between (steps 1..13, at 0.7..5.5 s) must be in both bags
    between = set(range(1, 14))
    assert between <= set(lips_a) and between <= set(lips_b), \
        (sorted(lips_a), sorted(lips_b))
    for q in sorted(set(lips_a) & set(lips_b)):
        assert _equal(lips_a[q][:5], lips_b[q][:5]) and lips_a[q][5] == lips_b[q][5], \
            (q, lips_a[q], lips_b[q])
    answered = {lips_a[q][5] for q in between}           # the touchdowns' stamps
    assert answered <= set(cmds_a) and answered <= set(cmds_b)
    for t in sorted(set(cmds_a) & set(cmds_b)):
        a, b = cmds_a[t], cmds_b[t]
        assert (a[0], a[4]) == (b[0], b[4]) and _equal(a[1:4], b[1:4]), (t, a, b)
    # the robot walked toward the goal 3 m ahead, among people who react to it
    assert lips_a[13][0] > 0.2 and max(c[1] for c in cmds_a.values()) > 0.2

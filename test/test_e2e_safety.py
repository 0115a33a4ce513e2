"""End to end: scripted, non-reactive hardware-like scenes through the full graph meet the
navigation targets, and the safety metrics of `szn launch --summary` (about a minute a
scene).

`szn_bringup/scenes/hw_oncoming_pair.yaml` runs crowd_sim with the kinematic crowd: the pair must
keep its lines however close the MuJoCo robot comes, and the summary's safety metrics
(continuous min distance, at-fault / passive intrusions, freezing, fallback rate) must be
there and agree with each other and with the run's bag. Each scene must reach its goal
within 40 s without an at-fault intrusion, a fall or a stop longer than 2 s.
"""
from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path
from domains import domain

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
ENV = {**os.environ, 'OMP_NUM_THREADS': '1'}


def _sec(stamp) -> float:
    return stamp.sec + 1e-9 * stamp.nanosec


def assert_navigation_targets(p: subprocess.CompletedProcess, s: dict) -> None:
    """The navigation issue's targets for a hardware-like scene through the full graph:
    the goal within the scene's 40 s, no at-fault intrusion, no fall, no stop > 2 s."""
    assert p.returncode == 0, p.stdout[-3000:]          # 0: reached (3: fell, 4: a node)
    assert s['reached_goal'] and s['reached_at_s'] <= 40.0, s
    assert not s['fell'], s
    assert s['at_fault_intrusions'] == 0, s
    assert s['longest_stop_s'] <= 2.0, s


def run_scene(name: str | Path, tmp_path: Path, record: bool = False) -> tuple:
    """``szn launch szn_bringup/scenes/<name>.yaml`` (or the scene file ``name``)
    headless on its own domain (a wall limit of 300 s: the lockstep world runs slower on
    a loaded machine); the process, the summary and the bag path."""
    bag, summary = tmp_path / 'run.mcap', tmp_path / 'summary.json'
    scene = name if isinstance(name, Path) else ROOT / 'szn_bringup' / 'scenes' / f'{name}.yaml'
    p = subprocess.run(
        ['szn', 'launch', str(scene), '--domain-id',
         str(domain()), '--summary', str(summary), '--timeout', '300',
         '--headless', '--color', 'never'] + (['--record', str(bag)] if record else []),
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=ENV, timeout=360)
    assert summary.is_file(), p.stdout[-3000:]
    return p, json.loads(summary.read_text()), bag


def test_oncoming_pair_walks_its_lines_and_the_summary_has_the_safety_metrics(
        tmp_path: Path) -> None:
    from szn_util.bag.mcap_io import BagReader
    from szn_util.bag.ros import decoded_messages

    p, s, bag = run_scene('hw_oncoming_pair', tmp_path, record=True)
    assert_navigation_targets(p, s)
    assert s['steps'] >= 10, s
    # about 20 mocap frames per second of the graph clock were evaluated
    assert s['mocap_frames'] >= 15 * s['graph_time_s'], s
    md = s['min_pedestrian_distance_m']
    assert md is not None and 0.0 <= md < 3.0 and s['safe'] == (md >= 0.5)
    # closer than 0.5 m at some instant <=> some step counted an intrusion
    intrusions = s['at_fault_intrusions'] + s['passive_intrusions']
    assert (intrusions > 0) == (md < 0.5), s
    assert intrusions <= s['touchdowns'] + 1 and 0 <= s['freezing_steps'] <= s['steps']
    assert s['fallback_rate'] == s['fallbacks'] / s['solves'], s
    assert f"{s['at_fault_intrusions']} / {s['passive_intrusions']} steps" in p.stdout

    frames, lips = [], []
    with BagReader(bag) as reader:
        for topic, msg, _ in decoded_messages(reader, ['/mocap/pedestrians',
                                                       '/robot/lip_state']):
            if topic == '/mocap/pedestrians':
                frames.append((_sec(msg.header.stamp),
                               np.array([(q.position.x, q.position.y) for q in msg.poses])))
            else:
                lips.append((_sec(msg.header.stamp), msg.x, msg.y))
    # non-reactive: every detection stays on the pair's lines y = +-0.35 m (1 cm noise)
    ys = np.concatenate([xy[:, 1] for _, xy in frames if len(xy)])
    assert np.all(np.abs(np.abs(ys) - 0.35) < 0.06), np.abs(np.abs(ys) - 0.35).max()
    # the summary's distance (odometry, continuous) is the bag's CoM-at-touchdowns one,
    # interpolated to each frame, within the gait's sway and the touchdown interpolation
    t, x, y = (np.array(v) for v in zip(*lips))
    d = min(float(np.min(np.linalg.norm(xy - [np.interp(ft, t, x), np.interp(ft, t, y)],
                                        axis=1)))
            for ft, xy in frames if len(xy) and t[0] <= ft <= t[-1])
    assert abs(d - md) < 0.1, (d, md)


def test_standing_group_beside_an_oncoming_pair_is_passed_without_freezing(
        tmp_path: Path) -> None:
    # the scene the robot used to stop in front of for 50+ steps: the route around the
    # standing group, then the pair at 1.1 m/s
    p, s, _ = run_scene('hw_standing_group_and_oncoming_pair', tmp_path)
    assert_navigation_targets(p, s)


def test_a_standing_group_beside_the_line_to_the_goal_does_not_freeze_the_robot(
        tmp_path: Path) -> None:
    # issue 22.5: three people standing 1.3 m beside the line to the goal, a pair walking
    # at the robot along it; after the pair, the robot once wandered toward the group and
    # stood still 4 m short of the goal. The route around standing people holds its side
    p, s, _ = run_scene('hw_group_beside_line', tmp_path)
    assert_navigation_targets(p, s)
    assert s['freezing_steps'] <= 2, s

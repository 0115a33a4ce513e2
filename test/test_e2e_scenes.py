"""End to end: the short lockstep scene through the whole graph (`szn launch`, the MuJoCo
robot in lockstep, an ORCA crowd of three that sees the robot, the low level, tracker,
prediction, planner), each graph on a ROS domain of its own:

- the robot reaches a goal 3 m away past three pedestrians and no pedestrian comes closer
  than 0.5 m; `szn plot` draws the bag;
- the same scene as the simulator and onboard process groups, two launchers joined only
  by the DDS domain, reaches the goal too, and walks exactly as the one launcher did;
- killing the planner mid-run: the launcher respawns it and meanwhile the low level keeps
  stepping, in place once the last command is older than its timeout.

These are the CPU-bound graphs (the world runs as fast as the planner answers);
`test/test_e2e.py` holds the replays of the shipped mocap bag, which run in real time.
"""
from __future__ import annotations

import json
import math
import os
import re
import signal
import subprocess
import threading
import time
from dataclasses import dataclass
from pathlib import Path

import pytest
from domains import domain
from test_e2e import CommandProbe, DATA, ENV, launch, read_bag, sec, step_tolerance

# Wall-time limit of one run of the scene (25 s of simulated time). The lockstep world
# runs as fast as the machine lets it: about 90 s here at load 2-3, but 12.5 s of
# simulated time took 100 s with a second test stream on the other core (load about 8)
WALL_TIMEOUT = 300


@dataclass
class SceneRun:
    """One run of the short lockstep scene: the launcher's output and exit code (of the
    onboard group for a split run, with the simulator group's output beside it), the
    recorded bag and the summary."""

    out: str
    returncode: int
    bag: Path
    summary: dict
    simulator_out: str = ''
    simulator_returncode: int = 0


@pytest.fixture(scope='module')
def scene_runs(tmp_path_factory) -> tuple[SceneRun, SceneRun]:
    """The short lockstep scene twice, each recorded: under one launcher, and as the
    simulator group (crowd, MuJoCo bridge) and the onboard group (low level, tracker,
    prediction, planner) in two launchers joined only by the DDS domain. The lockstep
    world waits for the planner, so the two must walk alike (test below)."""
    tmp = tmp_path_factory.mktemp('scene')
    scene = str(DATA / 'e2e_launch.yaml')
    bag, summary = tmp / 'one.mcap', tmp / 'one.json'
    p = launch([scene, '--domain-id', str(domain()), '--record', str(bag), '--summary',
                str(summary), '--timeout', str(WALL_TIMEOUT), '--headless'])
    out, _ = p.communicate(timeout=WALL_TIMEOUT + 60)
    one = SceneRun(out, p.returncode, bag,
                   json.loads(summary.read_text()) if summary.is_file() else {})
    d = str(domain())
    sim_side = ['crowd_sim', 'digit_bridge']
    bag, summary = tmp / 'groups.mcap', tmp / 'groups.json'
    common = [scene, '--domain-id', d, '--timeout', str(WALL_TIMEOUT)]
    onboard = launch([*common, '--exclude', *sim_side, '--record', str(bag), '--summary',
                      str(summary)])
    simulator = launch([*common, '--only', *sim_side, '--headless'])
    out_onboard, _ = onboard.communicate(timeout=WALL_TIMEOUT + 60)
    out_sim, _ = simulator.communicate(timeout=60)
    groups = SceneRun(out_onboard, onboard.returncode, bag,
                      json.loads(summary.read_text()) if summary.is_file() else {},
                      out_sim, simulator.returncode)
    return one, groups


def test_short_lockstep_scene_reaches_the_goal_keeping_distance(
        scene_runs, tmp_path: Path) -> None:
    run = scene_runs[0]
    assert run.returncode == 0, run.out[-3000:]
    s = run.summary
    assert s['reached_goal'] and s['steps'] >= 5
    # judged by the planner's navigate_to_goal result (the launcher runs the planner)
    assert s['goal_outcome'] == 'reached' and s['reached_by'].startswith('navigate_to_goal')
    assert s['min_pedestrian_distance_m'] >= 0.5, s
    msgs = read_bag(run.bag, ['/planner/step_command', '/robot/lip_state', '/goal_pose'])
    cmds, lips = msgs['/planner/step_command'], msgs['/robot/lip_state']
    assert len(cmds) >= 5 and len(lips) >= 5 and msgs['/goal_pose']
    assert all(math.isfinite(c.sagittal_velocity) and math.isfinite(c.heading_change)
               for c in cmds)
    # the walk went toward the goal (3, 0): the CoM at the last touchdown is near it
    assert math.hypot(lips[-1].x - 3.0, lips[-1].y) < 0.8
    png = tmp_path / 'story.png'
    plot = subprocess.run(['szn', 'plot', str(run.bag), '-o', str(png)], capture_output=True,
                          text=True, env=ENV, timeout=60)
    assert plot.returncode == 0, plot.stderr
    assert png.stat().st_size > 10_000 and 'min distance' in plot.stdout


def test_simulator_and_onboard_process_groups_joined_by_the_dds_domain(scene_runs) -> None:
    run = scene_runs[1]
    assert run.returncode == 0, run.out[-3000:]
    assert run.simulator_returncode == 0, run.simulator_out[-3000:]
    assert 'started digit_bridge' in run.simulator_out
    assert 'started digit_bridge' not in run.out
    assert 'started szn_mpc' in run.out and 'started szn_mpc' not in run.simulator_out
    assert 'reached goal: yes' in run.out.splitlines()[-1]
    # the onboard group (it runs the planner) by the action's result, the simulator group
    # by the planner's rule on the touchdowns
    assert run.summary['reached_by'].startswith('navigate_to_goal'), run.summary
    assert 'goal reached (touchdown CoM)' in run.simulator_out


def _touchdowns(bag: Path) -> tuple[dict, dict]:
    """{step: LipState values + stamp} and {touchdown stamp: StepCommand values} of a run."""
    msgs = read_bag(bag, ['/robot/lip_state', '/planner/step_command'])
    lips = {m.step_index: (m.x, m.y, m.sagittal_velocity, m.lateral_velocity, m.heading,
                           sec(m.header.stamp)) for m in msgs['/robot/lip_state']}
    commands = {sec(c.lip_state_stamp): (c.step_index, c.sagittal_velocity,
                                         c.lateral_velocity, c.heading_change,
                                         sec(c.detection_stamp))
                for c in msgs['/planner/step_command']}
    return lips, commands


def test_two_lockstep_runs_of_a_scene_give_identical_trajectories(scene_runs) -> None:
    """The world waits for the planner, the crowd steps on the lockstep odometry's
    stamps (and its first frame waits for the tracker), a tracker snapshot waits for its
    touchdown's detections and the planner's solves end at the iteration limit: every
    touchdown's LipState and every StepCommand of the two runs (one launcher, two process
    groups) answer the same touchdowns and detections with equal values. Values are
    compared to the SQP's step tolerance (1e-3 m, m/s, rad: a last-bit difference can
    stop one run's SQP an iteration earlier), far below what unsynchronised runs differed
    by (paths up to 7.6 cm from the second step on; docs/experiments)."""
    (lips_a, cmds_a), (lips_b, cmds_b) = (_touchdowns(r.bag) for r in scene_runs)
    for run in scene_runs:
        # a wait that ran out of wall time would make the runs differ for a known reason
        assert 'lockstep: no StepCommand' not in run.out, run.out[-3000:]
    # the recorders start on the first /clock and may miss the first touchdown; the runs
    # end at the goal, at the same touchdown
    common = sorted(set(lips_a) & set(lips_b))
    assert len(common) >= 10 and max(lips_a) == max(lips_b), (sorted(lips_a), sorted(lips_b))
    tol = step_tolerance()
    for q in common:
        a, b = lips_a[q], lips_b[q]
        assert all(abs(x - y) <= tol for x, y in zip(a[:5], b[:5])) and a[5] == b[5], (q, a, b)
    answered = {lips_a[q][5] for q in common[:-1]}       # the touchdowns' stamps
    assert answered <= set(cmds_a) and answered <= set(cmds_b)
    for stamp in sorted(set(cmds_a) & set(cmds_b)):
        a, b = cmds_a[stamp], cmds_b[stamp]
        assert (a[0], a[4]) == (b[0], b[4]), (stamp, a, b)
        assert all(abs(x - y) <= tol for x, y in zip(a[1:4], b[1:4])), (stamp, a, b)


def test_killed_planner_is_respawned_while_the_low_level_steps_in_place(
        tmp_path: Path) -> None:
    bag, d = tmp_path / 'run.mcap', domain()
    probe = CommandProbe(d, use_sim_time=False)
    p = launch([str(DATA / 'e2e_respawn.yaml'), '--domain-id', str(d), '--record',
                str(bag), '--timeout', str(WALL_TIMEOUT)])
    lines: list[str] = []
    pids: list[int] = []

    def watch() -> None:
        for line in p.stdout:
            lines.append(line)
            m = re.search(r'started szn_mpc \(pid (\d+)\)', line)
            if m:
                pids.append(int(m.group(1)))

    reader = threading.Thread(target=watch, daemon=True)
    reader.start()
    try:
        # kill the planner once it has been commanding the robot for three steps
        deadline = time.monotonic() + 90
        while len(probe.commands) < 3 and time.monotonic() < deadline and p.poll() is None:
            time.sleep(0.05)
        assert len(probe.commands) >= 3 and pids, ''.join(lines)[-3000:]
        os.kill(pids[0], signal.SIGKILL)
        p.wait(timeout=WALL_TIMEOUT + 60)
    finally:
        probe.close()
    reader.join(timeout=5)
    out = ''.join(lines)
    assert re.search(r'szn_mpc exited with -9; respawning', out), out[-3000:]
    assert len(pids) == 2 and pids[0] != pids[1], out[-3000:]
    assert p.returncode == 0, out[-3000:]          # and the robot still got to the goal
    msgs = read_bag(bag, ['/planner/step_command', '/robot/lip_state'])
    cmd_t = sorted(sec(c.header.stamp) for c in msgs['/planner/step_command'])
    gaps = [(b - a, a, b) for a, b in zip(cmd_t, cmd_t[1:])]
    gap, t_last, t_next = max(gaps)
    assert gap > 1.5, gaps                          # the planner was gone for a while
    lips = msgs['/robot/lip_state']
    during = [m for m in lips if t_last < sec(m.header.stamp) < t_next]
    steps = [m.step_index for m in during]
    assert len(during) >= 3 and steps == list(range(steps[0], steps[0] + len(steps)))
    # one command timeout (0.5 s here) after the last command the robot steps in place
    idle = [m for m in during if sec(m.header.stamp) > t_last + 0.5 + 0.8]
    assert idle, [sec(m.header.stamp) for m in during]
    # (the low level's own test bound: in place the speed at a touchdown stays under
    # 0.25 m/s while the walk's 0.4-0.5 m/s dies out)
    v = [abs(m.sagittal_velocity) for m in idle]
    assert max(v) < 0.25 and sum(v) / len(v) < 0.15, v
    assert all(m.x < 3.0 for m in idle)             # still short of the goal: not done

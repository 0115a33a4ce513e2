"""`szn bench --robot-model mujoco`: the benchmark trial with the MuJoCo robot and the ALIP
low level in-process (szn_bench.mujoco_trial)."""
import argparse
import math
from dataclasses import replace

import numpy as np
import pytest

from szn_bench import mujoco_trial
from szn_bench.mujoco_trial import SceneFrame, gait_velocity, run_trial, safety_log
from szn_bench.robot_model import CrowdFrame
from szn_lowlevel.controller import ControllerParams, Gains
from szn_description.robot_envelope import PAPER
from szn_bench import bench_cmd
from szn_bench.trial import TrialSpec
from szn_bench.summary import summarize

# the planner keeps the paper's bounds (v up to 1.0 m/s, no speed-change bound); the low
# level holds its commands to a tighter envelope, so that the clamp has work to do
TIGHT = replace(PAPER, name='tight', sagittal_velocity=(-0.1, 0.4), velocity_change=0.15)


def test_a_short_mujoco_trial_walks_toward_the_goal_within_the_envelope() -> None:
    spec = TrialSpec('decoupled', pedestrians=5, seed=3, max_steps=12, robot='paper',
                     keep_frames=True)
    res = run_trial(spec, envelope=TIGHT)
    assert not res.fell and math.isnan(res.fall_time)
    assert res.steps == 12 and not res.reached          # 12 steps do not reach the goal
    # planned at every touchdown 0..11 (a storyboard frame each, and one of the last
    # touchdown), one speed per step walked
    assert len(res.solve_times) == len(res.statuses) == len(res.frames) - 1 == 12
    assert len(res.speeds) == len(res.commands) == 12
    assert all(np.isfinite(res.solve_times)) and min(res.solve_times) > 0
    assert all(np.isfinite(res.speeds))
    assert math.isfinite(res.min_distance) and math.isfinite(res.touchdown_min_distance)
    # the 50 Hz CoM samples include the touchdown instants: the continuous minimum is at
    # most the touchdowns' one
    assert res.min_distance <= res.touchdown_min_distance + 1e-9
    assert res.sim_time == pytest.approx(12 * 0.4, abs=1e-6)
    # walked toward the goal (with 0.4 m/s at most, ramped by 0.15 m/s per step)
    goal = np.array(res.goal)
    path = np.array([f['robot'][:2] for f in res.frames])
    assert res.frames[0]['robot'][:2] == pytest.approx(res.start, abs=0.05)
    assert np.linalg.norm(path[0] - goal) - np.linalg.norm(path[-1] - goal) > 0.8
    # every command the controller latched was inside the envelope, and the clamp acted
    cmds = np.array(res.commands)
    assert np.all(cmds[:, 0] >= TIGHT.sagittal_velocity[0] - 1e-12)
    assert np.all(cmds[:, 0] <= TIGHT.sagittal_velocity[1] + 1e-12)
    assert np.all(np.abs(np.diff(np.r_[0.0, cmds[:, 0]])) <= TIGHT.velocity_change + 1e-9)
    assert np.all(np.abs(cmds[:, 1]) <= TIGHT.heading_change + 1e-12)
    assert np.all(cmds[:, 2] == 0.0)                     # no side steps in this envelope
    assert res.clamped > 0 and cmds[:, 0].max() == pytest.approx(0.4)
    s = summarize([res])
    assert s['fall_rate'] == 0.0 and s['safe_rate'] == float(res.min_distance >= 0.5)
    assert res.to_json()['fell'] is False


def test_the_planners_commands_never_trigger_the_low_levels_guard() -> None:
    # planner and low level on the shipped envelope: the planner plans from the robot's
    # measured touchdowns (which lag its commands), yet inside the bounds the guard holds
    # each command to against the one before, so the guard never clamps
    spec = TrialSpec('decoupled', pedestrians=8, seed=4, max_steps=14)
    res = run_trial(spec)
    assert not res.fell and res.steps == 14
    assert res.clamped == 0
    cmds = np.array(res.commands)
    assert cmds[:, 0].max() > 0.3                     # it walked, speeding up


def test_a_fall_ends_the_trial_unsafe_and_unreached() -> None:
    # a swing leg with almost no stiffness cannot place its foot: a fall in the first
    # steps (the stance leg's feed-forward carries the weight whatever its stiffness)
    weak = ControllerParams(swing=Gains(kp=(5.0,) * 6, kd=(0.5,) * 6))
    res = run_trial(TrialSpec('decoupled', pedestrians=5, seed=3, max_steps=12,
                              robot='paper'), params=weak)
    assert res.fell and 0.0 <= res.fall_time < 12 * 0.4
    assert not res.safe and not res.reached and res.steps < 12
    assert res.to_json()['safe'] is False
    assert summarize([res])['fall_rate'] == 1.0


def test_the_scene_frame_maps_the_robot_origin_to_the_start() -> None:
    f = SceneFrame((1.0, 2.0), math.pi / 2)
    assert f.point((0.0, 0.0)) == pytest.approx([1.0, 2.0])
    assert f.point((1.0, 0.0)) == pytest.approx([1.0, 3.0])     # robot +x is scene +y
    assert f.vector((0.5, 0.0)) == pytest.approx([0.0, 0.5])
    assert f.angle(math.pi) == pytest.approx(-math.pi / 2)


def test_gait_velocity_removes_the_sway() -> None:
    t = np.arange(0, 4.0, 0.02)
    # 0.3 m/s forward plus a +-0.05 m lateral sway of a 0.8 s gait cycle
    xy = np.c_[0.3 * t, 0.05 * np.sin(2 * math.pi * t / 0.8)]
    assert gait_velocity(t, xy, 2.0) == pytest.approx([0.3, 0.0], abs=1e-3)


def test_the_safety_log_interpolates_the_crowd_and_judges_fault() -> None:
    ticks = list(range(0, 201, 10))                      # 0.4 s of 50 Hz samples
    # a robot standing at the origin; one pedestrian walks past it 0.3 m away, another
    # stands 2 m off
    samples = np.zeros((len(ticks), 2))
    frames = [CrowdFrame(k, np.array([4, 7]),
                         np.array([[-0.6 + 1.2 * k / 200, 0.3], [2.0, 0.0]]))
              for k in range(0, 201, 50)]
    log = safety_log(ticks, samples, frames, [0])
    assert log.min_distance == pytest.approx(0.3, abs=1e-9)
    assert log.passive_intrusions == 1 and log.at_fault_intrusions == 0
    # now the robot walks at 1 m/s at a standing one: its fault
    samples = np.c_[np.array(ticks) * 0.002, np.zeros(len(ticks))]
    frames = [CrowdFrame(k, np.array([7]), np.array([[0.8, 0.0]])) for k in range(0, 201, 50)]
    log = safety_log(ticks, samples, frames, [0])
    assert log.min_distance == pytest.approx(0.8 - 0.4, abs=1e-9)
    assert log.at_fault_intrusions == 1
    # the same person in a replay whose track begins at 0.1 s, after the touchdown the
    # step's command was decided at (tick 0): unseen, not at fault
    late = [CrowdFrame(k, np.array([7] if k else [], dtype=np.int64),
                       np.array([[0.8, 0.0]] if k else np.zeros((0, 2))))
            for k in range(0, 201, 50)]
    log = safety_log(ticks, samples, late, [0])
    assert log.at_fault_intrusions == 0 and log.unseen_intrusions == 1
    # with touchdowns at ticks 100 and 150, step 1 (within 0.5 m from tick 150 on) was
    # decided without them, step 2 with them: at fault
    log = safety_log(ticks, samples, late, [0, 100, 150])
    assert log.at_fault_steps == {2} and log.unseen_steps == {1}


def test_bench_refuses_an_unknown_robot_model_and_finds_mujoco(capsys) -> None:
    parser = argparse.ArgumentParser()
    bench_cmd.add_arguments(parser)
    args = parser.parse_args(['--robot-model', 'nosuch', '--trials', '1'])
    assert bench_cmd.run(args) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "no robot model 'nosuch'" in err
    assert bench_cmd.robot_model_trial('mujoco') is mujoco_trial.run_trial


def test_the_rom_floors_are_refused() -> None:
    with pytest.raises(ValueError, match='ROM-level floor'):
        run_trial(TrialSpec('orca', pedestrians=5, robot='paper'))

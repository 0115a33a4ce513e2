"""The storyboard of a bag, from duck-typed messages (no ROS): frames, distance, drawing."""
from pathlib import Path
from types import SimpleNamespace as NS

import numpy as np
import pytest

from szn_sim.storyboard import collect, draw, min_distance, pick_steps


def stamp(t: float) -> NS:
    return NS(sec=int(t), nanosec=int(round((t % 1.0) * 1e9)))


def pose(x: float, y: float) -> NS:
    return NS(position=NS(x=x, y=y))


def zono(cx: float, cy: float) -> NS:
    return NS(center=[cx, cy], generators=[0.2, 0.0, 0.0, 0.1])


def messages() -> list:
    out = [('/goal_pose', NS(pose=pose(4.0, 0.0)), 0)]
    for k in range(5):                      # the robot walks along x at 0.5 m/s
        t = 0.4 * k
        head = NS(stamp=stamp(t))
        out.append(('/mocap/pedestrians', NS(header=NS(stamp=stamp(t - 0.05)),
                                             poses=[pose(2.0, 1.0), pose(9.0, 9.0)]), 0))
        out.append(('/robot/lip_state', NS(header=head, x=0.2 * k, y=0.0, heading=0.0,
                                           step_index=k), 0))
        out.append(('/robot/footsteps', NS(position=NS(x=0.2 * k, y=0.1), step_index=k), 0))
        plan = NS(header=head, com_waypoints=[NS(x=0.2 * (k + q), y=0.0) for q in range(3)],
                  footsteps=[NS(position=NS(x=0.2 * (k + q), y=0.1)) for q in range(2)])
        out.append(('/planner/footstep_plan', plan, 0))
        out.append(('/planner/social_zonotopes', NS(header=head, zonotopes=[
            zono(0.2 * k + 0.2, 0.0)]), 0))
        out.append(('/prediction/pedestrians', NS(header=head, predictions=[
            NS(zonotopes=[zono(2.0, 1.0), zono(2.0, 0.9)])]), 0))
        out.append(('/planner/status', NS(status=0, solve_time=0.01 * (k + 1)), 0))
    return out


def test_frames_carry_the_touchdown_plans_and_detections(tmp_path: Path) -> None:
    run = collect(messages())
    assert [f.step for f in run.frames] == [0, 1, 2, 3, 4] and run.goal == (4.0, 0.0)
    f = run.frames[2]
    np.testing.assert_allclose(f.robot, [0.4, 0.0])
    assert f.plan.shape == (3, 2) and f.planned_feet.shape == (2, 2)
    assert len(f.social) == 1 and len(f.predictions) == 1 and len(f.predictions[0]) == 2
    assert f.pedestrians.shape == (2, 2)           # the detections just before the touchdown
    assert run.solve_times == pytest.approx([0.01, 0.02, 0.03, 0.04, 0.05])
    assert run.feet.shape == (5, 3)
    # the closest approach: pedestrian at (2, 1), robot at x = 0.8 at t = 1.55 (interp.)
    assert min_distance(run) == pytest.approx(np.hypot(2.0 - 0.775, 1.0))
    assert pick_steps(run, 3) == [0, 2, 4]
    png = tmp_path / 'story.png'
    draw(run, [0, 4], png, title='test')
    assert png.stat().st_size > 10_000
    with pytest.raises(ValueError, match='no touchdown with step index'):
        draw(run, [9], png)

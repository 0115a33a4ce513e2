"""The storyboard of a recorded run (the paper's snapshot figure) from a bag's messages.

:func:`collect` turns decoded messages (``szn_util.bag.ros.decoded_messages``) into one
:class:`Frame` per touchdown: the robot's CoM, the footsteps taken so far, the planner's
CoM plan, planned footsteps and social zonotopes for that step, PPN's zonotopes of the
pedestrians and the mocap detections at the touchdown. :func:`draw` plots chosen frames.
No ROS import: messages are duck-typed.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

TOPICS = ('/robot/lip_state', '/robot/footsteps', '/mocap/pedestrians', '/goal_pose',
          '/planner/footstep_plan', '/planner/social_zonotopes', '/prediction/pedestrians',
          '/planner/status', '/planner/step_command')


def stamp_ns(stamp) -> int:
    """builtin_interfaces/Time -> ns."""
    return int(stamp.sec) * 1_000_000_000 + int(stamp.nanosec)


def _zonotope(z) -> tuple[np.ndarray, np.ndarray]:
    """szn_msgs/Zonotope -> (center (2,), generators (2, m))."""
    return np.asarray(z.center, float), np.asarray(z.generators, float).reshape(-1, 2).T


@dataclass
class Frame:
    """Everything drawn for one touchdown (positions in world [m])."""

    step: int
    t: float                                   # touchdown time [s]
    robot: np.ndarray                          # CoM (x, y)
    heading: float                             # [rad]
    pedestrians: np.ndarray                    # mocap detections at the touchdown (N, 2)
    plan: np.ndarray | None = None             # planned CoM waypoints (N+1, 2)
    planned_feet: np.ndarray | None = None     # planned footsteps (N, 2)
    social: list = field(default_factory=list)         # [(center, generators)]
    predictions: list = field(default_factory=list)    # per pedestrian [(c, G)] per step


@dataclass
class Run:
    """A recorded run: frames in step order, footsteps taken, goal, solve times."""

    frames: list[Frame]
    feet: np.ndarray                           # (K, 3): x, y, step index
    goal: tuple[float, float] | None
    solve_times: list[float]
    statuses: list[int]
    mocap: list[tuple[float, np.ndarray]]      # (stamp [s], detections (N, 2))


def collect(messages) -> Run:
    """Frames from (topic, message, log time) tuples in log-time order."""
    lips, feet, mocap = [], [], []
    plans, social, preds = {}, {}, {}
    goal, solve_times, statuses = None, [], []
    for topic, msg, _ in messages:
        if topic == '/robot/lip_state':
            lips.append(msg)
        elif topic == '/robot/footsteps':
            feet.append((msg.position.x, msg.position.y, float(msg.step_index)))
        elif topic == '/mocap/pedestrians':
            xy = np.array([(p.position.x, p.position.y) for p in msg.poses], float)
            mocap.append((stamp_ns(msg.header.stamp) * 1e-9, xy.reshape(-1, 2)))
        elif topic == '/goal_pose':
            goal = (msg.pose.position.x, msg.pose.position.y)
        elif topic == '/planner/footstep_plan':
            plans[stamp_ns(msg.header.stamp)] = msg
        elif topic == '/planner/social_zonotopes':
            social[stamp_ns(msg.header.stamp)] = [_zonotope(z) for z in msg.zonotopes]
        elif topic == '/prediction/pedestrians':
            preds[stamp_ns(msg.header.stamp)] = [[_zonotope(z) for z in seq.zonotopes]
                                                 for seq in msg.predictions]
        elif topic == '/planner/status':
            statuses.append(int(msg.status))
            if msg.status not in (5, 6, 7) and math.isfinite(msg.solve_time):
                solve_times.append(float(msg.solve_time))
    mocap.sort(key=lambda m: m[0])
    mocap_t = np.array([m[0] for m in mocap])
    frames = []
    for lip in sorted(lips, key=lambda m: m.step_index):
        ns = stamp_ns(lip.header.stamp)
        t = ns * 1e-9
        i = int(np.searchsorted(mocap_t, t, side='right')) - 1
        peds = mocap[i][1] if i >= 0 else np.zeros((0, 2))
        f = Frame(int(lip.step_index), t, np.array([lip.x, lip.y]), float(lip.heading), peds)
        plan = plans.get(ns)
        if plan is not None:
            f.plan = np.array([(p.x, p.y) for p in plan.com_waypoints]).reshape(-1, 2)
            f.planned_feet = np.array([(s.position.x, s.position.y)
                                       for s in plan.footsteps]).reshape(-1, 2)
        f.social = social.get(ns, [])
        f.predictions = preds.get(ns, [])
        frames.append(f)
    return Run(frames, np.array(feet, float).reshape(-1, 3), goal, solve_times, statuses,
               mocap)


def robot_track(run: Run) -> tuple[np.ndarray, np.ndarray]:
    """(touchdown times [s], CoM positions (K, 2)) of the run."""
    return (np.array([f.t for f in run.frames]),
            np.array([f.robot for f in run.frames]).reshape(-1, 2))


def min_distance(run: Run) -> float:
    """Smallest distance between a mocap detection and the robot's CoM, interpolated
    linearly between touchdowns, over the detections within the touchdowns' span [m]."""
    t, xy = robot_track(run)
    best = math.inf
    if len(t) < 2:
        return best
    for ts, peds in run.mocap:
        if not (t[0] <= ts <= t[-1]) or not len(peds):
            continue
        r = np.array([np.interp(ts, t, xy[:, 0]), np.interp(ts, t, xy[:, 1])])
        d = np.hypot(*(peds[np.all(np.isfinite(peds), axis=1)] - r).T)
        if d.size:
            best = min(best, float(d.min()))
    return best


def pick_steps(run: Run, panels: int) -> list[int]:
    """``panels`` step indices spread evenly over the run (first to last)."""
    steps = [f.step for f in run.frames]
    if not steps:
        return []
    idx = np.linspace(0, len(steps) - 1, min(panels, len(steps))).round().astype(int)
    return [steps[i] for i in dict.fromkeys(idx)]


def draw(run: Run, steps: list[int], path: Path, sensory_radius: float = 4.0,
         title: str = '') -> None:
    """One panel per chosen step: robot path and footsteps so far (cyan, black marks),
    the CoM plan (blue) and planned footsteps (x), the robot's social zonotopes (red),
    pedestrians (green; faded beyond the sensory radius) with PPN's zonotopes."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    from matplotlib.patches import Circle, Polygon

    from szn_planner.zonotope_vertices import vertices

    by_step = {f.step: f for f in run.frames}
    missing = [s for s in steps if s not in by_step]
    if missing:
        raise ValueError(f'no touchdown with step index {missing} in the bag '
                         f'(steps {run.frames[0].step}..{run.frames[-1].step})'
                         if run.frames else 'the bag has no /robot/lip_state')
    _, track = robot_track(run)
    pts = [track]
    if run.goal is not None:
        pts.append(np.array([run.goal]))
    pts += [m[1] for m in run.mocap[::10] if len(m[1])]
    allp = np.vstack(pts)
    allp = allp[np.all(np.isfinite(allp), axis=1)]
    lo, hi = allp.min(axis=0) - 1.0, allp.max(axis=0) + 1.0
    fig, axes = plt.subplots(1, len(steps), figsize=(4.2 * len(steps), 4.6), squeeze=False)
    for ax, step in zip(axes[0], steps):
        f = by_step[step]
        upto = np.array([g.robot for g in run.frames if g.step <= step])
        ax.plot(upto[:, 0], upto[:, 1], color='tab:cyan', lw=1.5, label='robot CoM path')
        taken = run.feet[run.feet[:, 2] <= step]
        ax.plot(taken[:, 0], taken[:, 1], 's', color='k', ms=2.5, alpha=0.6,
                label='footsteps taken')
        near = np.hypot(*(f.pedestrians - f.robot).T) <= sensory_radius \
            if len(f.pedestrians) else np.zeros(0, bool)
        ax.scatter(*f.pedestrians[near].T, s=22, color='tab:green', label='pedestrian')
        ax.scatter(*f.pedestrians[~near].T, s=22, color='tab:green', alpha=0.3)
        ax.add_patch(Circle(tuple(f.robot), sensory_radius, fill=False, ls='--',
                            color='grey', lw=0.8))
        for seq in f.predictions:
            for k, (c, g) in enumerate(seq[:4]):
                ax.add_patch(Polygon(vertices(c, g), fill=False, color='tab:green',
                                     lw=0.7, alpha=1.0 - 0.2 * k))
        for k, (c, g) in enumerate(f.social):
            ax.add_patch(Polygon(vertices(c, g), fill=False, color='tab:red', lw=0.8,
                                 alpha=1.0 - 0.1 * k, label='social zonotope' if k == 0
                                 else None))
        if f.plan is not None:
            ax.plot(f.plan[:, 0], f.plan[:, 1], 'o-', color='tab:blue', ms=3, lw=0.8,
                    label='CoM plan')
            ax.plot(f.planned_feet[:, 0], f.planned_feet[:, 1], 'x', color='tab:blue',
                    ms=5, label='planned footsteps')
        ax.scatter(*f.robot, s=60, color='tab:cyan', edgecolor='k', zorder=5)
        ax.arrow(f.robot[0], f.robot[1], 0.4 * math.cos(f.heading),
                 0.4 * math.sin(f.heading), width=0.03, color='k', zorder=6)
        if run.goal is not None:
            ax.plot(*run.goal, '*', color='gold', ms=14, mec='k')
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
        ax.set_aspect('equal')
        ax.set_title(f'step {step} (t = {f.t:.1f} s)')
        ax.set_xlabel('x [m]')
    axes[0][0].set_ylabel('y [m]')
    axes[0][0].legend(fontsize=7, loc='best')
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)

"""Draw the storyboard of a recorded run (the paper's snapshot figure) from an MCAP bag.

  szn plot out/demo/paper_scene.mcap                      # 4 steps spread over the run
  szn plot szn_bringup/bags/demo_paper_scene.mcap --steps 10 30 50 70 -o out/plots/story.png

Each panel shows, at one touchdown: the robot's CoM path and the footsteps taken so far,
its CoM plan and planned footsteps, its social zonotopes (red), the pedestrians (green,
faded beyond the sensory radius) with PPN's predicted zonotopes, and the goal. Needs the
topics that `szn launch --record` records (/robot/lip_state, /robot/footsteps,
/mocap/pedestrians, /planner/*, /prediction/pedestrians, /goal_pose). Also prints the
run's one-line summary; the distance to the nearest pedestrian uses the CoM interpolated
between touchdowns (the launcher's live summary uses odometry).
"""
from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

HELP = 'draw the storyboard of a recorded run (robot, footsteps, zonotopes) from a bag'


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of `szn plot`."""
    parser.add_argument('bag', type=Path, help='the .mcap file')
    parser.add_argument('-o', '--output', type=Path, default=None,
                        help='PNG file (default: out/plots/<bag name>_storyboard.png)')
    parser.add_argument('--steps', type=int, nargs='+', default=None, metavar='K',
                        help='step indices to draw (default: --panels spread evenly)')
    parser.add_argument('--panels', type=int, default=4, help='panels without --steps')
    parser.add_argument('--sensory-radius', type=float, default=4.0, metavar='M',
                        help='radius drawn around the robot [m] (default 4)')
    parser.add_argument('--json', type=Path, default=None, help='write the summary as JSON')
    parser.add_argument('--recover', action='store_true',
                        help='read a bag that was not closed (recorder killed)')


def summary(run) -> dict:
    """The run's summary from its bag (reached goal by the last touchdown's position)."""
    import numpy as np
    from szn_msgs.msg import PlannerStatus
    from szn_sim.storyboard import min_distance
    last = run.frames[-1].robot if run.frames else None
    goal_d = (math.hypot(last[0] - run.goal[0], last[1] - run.goal[1])
              if last is not None and run.goal is not None else None)
    md = min_distance(run)
    st = np.asarray(run.solve_times)
    steps = run.frames[-1].step - run.frames[0].step if run.frames else 0
    return {'steps': steps, 'final_goal_distance_m': goal_d,
            'goal_reached_status': PlannerStatus.STATUS_GOAL_REACHED in run.statuses,
            'min_pedestrian_distance_m': None if math.isinf(md) else md,
            'solve_time_median_s': float(np.median(st)) if len(st) else None,
            'solve_time_p99_s': float(np.percentile(st, 99)) if len(st) else None,
            'solves': int(len(st))}


def run(args: argparse.Namespace) -> int:
    """Read, draw, print the summary."""
    from szn_util.bag import BagError
    from szn_util.bag.mcap_io import BagReader
    from szn_util.bag.ros import decoded_messages
    from szn_sim.storyboard import TOPICS, collect, draw, pick_steps

    try:
        with BagReader(args.bag, recover=args.recover) as reader:
            present = {t.name for t in reader.summary.topics}
            run_ = collect(decoded_messages(reader, [t for t in TOPICS if t in present]))
    except BagError as exc:
        print(f'szn plot: error: {exc}', file=sys.stderr)
        return 1
    if not run_.frames:
        print(f'szn plot: error: {args.bag} has no /robot/lip_state messages',
              file=sys.stderr)
        return 1
    steps = args.steps or pick_steps(run_, args.panels)
    out = args.output or Path('out') / 'plots' / f'{args.bag.stem}_storyboard.png'
    try:
        draw(run_, steps, out, args.sensory_radius, title=str(args.bag.name))
    except ValueError as exc:
        print(f'szn plot: error: {exc}', file=sys.stderr)
        return 1
    s = summary(run_)
    if args.json is not None:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(s, indent=2) + '\n')
    md, st, gd = s['min_pedestrian_distance_m'], s['solve_time_median_s'], \
        s['final_goal_distance_m']
    print(f'storyboard: {out} (steps {", ".join(map(str, steps))})')
    print(f"bag summary: steps: {s['steps']} | min distance: "
          f"{'-' if md is None else f'{md:.2f} m'} | median solve: "
          f"{'-' if st is None else f'{1e3 * st:.1f} ms'} | final goal distance: "
          f"{'-' if gd is None else f'{gd:.2f} m'}")
    return 0

"""`szn render`: a recorded run re-played in MuJoCo offscreen and written as a video.

  szn render out/demo/paper_scene.mcap --out out/demo/demo.mp4
  szn render run.mcap --gif --size 640x240 --fps 10 --speed 2      # run.gif, 2x speed
  szn render run.mcap --view track --overlays goal,footsteps --start 5 --duration 10
  szn render run.mcap --strip docs/frames.png --strip-frames 3      # also a PNG strip

Each frame shows the MuJoCo robot posed from the bag's odometry (base pose) and joint
states, the pedestrians of /mocap/pedestrians as capsules coloured by identity
(nearest-neighbour association, ``szn_sim.render.run_data``), and the overlays: the
newest plan's footsteps (blue), the robot's social zonotopes (the ESN path, red), the
predicted zonotopes of the nearest pedestrians (their colour), the goal (gold) and the
path walked (cyan); a tracking camera and an orthographic top view side by side, the
simulation time and the planner's status burned in. The bags `szn launch` records have
what it needs (szn_bringup/scenes/paper_scene.yaml's `record` list); a bag without the robot's or
the pedestrians' topics is one error line naming them.
"""
from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

HELP = 'render a recorded run in MuJoCo offscreen to an MP4 or GIF video'
VIEWS = ('both', 'track', 'top')


def _size(text: str) -> tuple[int, int]:
    try:
        w, h = (int(v) for v in text.lower().split('x'))
    except ValueError:
        raise argparse.ArgumentTypeError(f'{text!r} is not WIDTHxHEIGHT, e.g. 1280x480')
    if not (16 <= w <= 7680 and 16 <= h <= 4320):
        raise argparse.ArgumentTypeError(f'{text}: width 16..7680, height 16..4320')
    return w, h


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of `szn render`."""
    parser.add_argument('bag', type=Path, help='the .mcap file')
    parser.add_argument('--out', type=Path, default=None,
                        help='video file, .mp4 (H.264) or .gif (default: '
                             'out/render/<bag name>.mp4)')
    parser.add_argument('--gif', action='store_true',
                        help='write a GIF (the --out name with .gif) instead of an MP4')
    parser.add_argument('--fps', type=float, default=30.0, help='frames per second of '
                        'video (default 30)')
    parser.add_argument('--size', type=_size, default=(1280, 480), metavar='WxH',
                        help='frame size in pixels (default 1280x480; with --view both '
                             'each view is half as wide)')
    parser.add_argument('--view', choices=VIEWS, default='both',
                        help='tracking camera, top view or both side by side (default)')
    parser.add_argument('--speed', type=float, default=1.0,
                        help='seconds of the run per second of video (default 1)')
    parser.add_argument('--start', type=float, default=0.0, metavar='S',
                        help="start S seconds after the robot's first recorded state")
    parser.add_argument('--duration', type=float, default=None, metavar='S',
                        help='render S seconds of the run (default: to the end)')
    parser.add_argument('--overlays', default='all',
                        help='all, none, or a comma-separated subset of footsteps, social, '
                             'predictions, goal, trail (default all)')
    parser.add_argument('--nearest', type=int, default=3, metavar='N',
                        help='draw the predicted zonotopes of the N nearest pedestrians')
    parser.add_argument('--azimuth', type=float, default=None, metavar='DEG',
                        help='tracking camera direction [deg, 0 = looking along +x] '
                             '(default: from the start toward the goal)')
    parser.add_argument('--shadows', action='store_true',
                        help='render shadows (about 2.5x slower without a GPU)')
    parser.add_argument('--strip', type=Path, default=None, metavar='PNG',
                        help='also write a PNG of --strip-frames frames spread over the '
                             'video, one above the other')
    parser.add_argument('--strip-frames', type=int, default=3, metavar='N')
    parser.add_argument('--strip-width', type=int, default=800, metavar='PX',
                        help="the strip's width (frames scaled to it; default 800)")
    parser.add_argument('--recover', action='store_true',
                        help='read a bag that was not closed (recorder killed)')
    parser.add_argument('--quiet', action='store_true', help='no progress bar')


def read_run(path: Path, recover: bool = False):
    """The RecordedRun of a bag; BagError or IncompleteRun say what is wrong with it."""
    from szn_util.bag.mcap_io import BagReader
    from szn_util.bag.ros import decoded_messages
    from szn_sim.render.run_data import (TOPICS, IncompleteRun, collect, describe_missing,
                                         missing_topics)
    with BagReader(path, recover=recover) as reader:
        counts = {t.name: t.count for t in reader.summary.topics}
        # a recovered bag's counts are those of the readable part: check them all the same
        lacking = missing_topics(counts)
        if lacking:
            raise IncompleteRun(describe_missing(lacking))
        return collect(decoded_messages(reader, [t for t in TOPICS if t in counts]))


def top_bounds(run, margin: float = 1.0, reach: float = 4.0) -> tuple[float, ...]:
    """The top view's box: the robot's path and the goal, grown by ``margin`` [m] and by
    the pedestrians within ``reach`` [m] of that (far-away ones would shrink the robot)."""
    import numpy as np
    pts = run.base_pos[:, :2]
    if run.goal is not None:
        pts = np.vstack([pts, run.goal])
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    peds = np.vstack([xy for xy in run.pedestrians.xy if len(xy)] or [np.zeros((0, 2))])
    near = peds[np.all((peds >= lo - reach) & (peds <= hi + reach), axis=1)]
    if len(near):
        lo, hi = np.minimum(lo, near.min(axis=0)), np.maximum(hi, near.max(axis=0))
    return (lo[0] - margin, hi[0] + margin, lo[1] - margin, hi[1] + margin)


def default_azimuth(run) -> float:
    """Degrees from the first base position toward the goal (else the last position):
    the tracking camera looks the way the robot is going."""
    x0, y0 = run.base_pos[0, :2]
    x1, y1 = run.goal if run.goal is not None else run.base_pos[-1, :2]
    if math.hypot(x1 - x0, y1 - y0) < 1e-3:
        return 0.0
    return math.degrees(math.atan2(y1 - y0, x1 - x0))


class Film:
    """Draws the frames of a RecordedRun: one call per instant."""

    def __init__(self, run, width: int, height: int, view: str = 'both', overlays=None,
                 azimuth: float | None = None, shadows: bool = False) -> None:
        from szn_sim.render.scene import Overlays, SceneRenderer, top_camera
        from szn_sim.render.video import CameraFollower
        self.run, self.view = run, view
        self.overlays = overlays or Overlays()
        if view == 'both' and width % 4:
            raise ValueError(f'with --view both the width must be a multiple of 4, '
                             f'not {width}')
        self.view_w = width // 2 if view == 'both' else width
        self.height = height
        self.scene = SceneRenderer(self.view_w, height, shadows=shadows)
        self.azimuth = default_azimuth(run) if azimuth is None else azimuth
        self.follow = CameraFollower()
        self.top, self.top_height = top_camera(top_bounds(run), self.view_w / height)
        self.last_views: dict[str, object] = {}   # the cameras of the last frame, by view

    def geoms(self, t: float, qpos):
        """The decorations at time t."""
        import numpy as np

        from szn_sim.render.scene import scene_geoms
        run = self.run
        ids, xy = run.pedestrians.at(t)
        trail = np.vstack([run.base_track(t), qpos[None, :2]])
        return scene_geoms(ids, xy, qpos[:2], self.overlays, run.goal, run.plan_at(t),
                           run.social_at(t), run.predictions_at(t), trail)

    def frame(self, t: float, geoms=None):
        """The frame at time t, (height, width, 3) uint8."""
        import numpy as np

        from szn_sim.render.scene import burn_text, tracking_camera
        q = self.run.qpos(t)
        self.scene.pose(q)
        geoms = self.geoms(t, q) if geoms is None else geoms
        target = self.follow.update(t, q[:2])
        views = []
        if self.view in ('both', 'track'):
            img = self.scene.render(tracking_camera(target, self.azimuth), geoms)
            views.append(burn_text(img, ['tracking camera'], 'bottom-left'))
        if self.view in ('both', 'top'):
            img = self.scene.render(self.top, geoms, ortho_height=self.top_height)
            views.append(burn_text(img, ['top view'], 'bottom-left'))
        status = self.run.status_at(t)
        lines = [f't = {t:6.2f} s' + (f'   step {status.step}' if status else '')]
        lines.append(status.text() if status else 'planner: no status yet')
        return burn_text(np.hstack(views), lines)


def write_strip(frames: list, path: Path, width: int) -> None:
    """Frames one above the other, scaled to ``width``, as a 256-colour PNG (small
    enough to commit)."""
    from PIL import Image
    ims = [Image.fromarray(f) for f in frames]
    ims = [im.resize((width, round(im.height * width / im.width)), Image.LANCZOS)
           for im in ims]
    strip = Image.new('RGB', (width, sum(im.height for im in ims) + 4 * (len(ims) - 1)),
                      (255, 255, 255))
    y = 0
    for im in ims:
        strip.paste(im, (0, y))
        y += im.height + 4
    path.parent.mkdir(parents=True, exist_ok=True)
    strip.quantize(256, method=Image.Quantize.MEDIANCUT).save(path, optimize=True)


def run(args: argparse.Namespace) -> int:
    """Read the bag, render every frame, write the video (and the strip)."""
    from szn_sim.render.scene import headless_gl
    headless_gl()                    # before anything imports MuJoCo

    import mujoco

    from szn_util.bag import BagError
    from szn_sim.render.run_data import IncompleteRun
    from szn_sim.render.scene import Overlays
    from szn_sim.render.video import VideoError, VideoWriter

    def fail(text: str) -> int:
        print(f'szn render: error: {text}', file=sys.stderr)
        return 1

    out = args.out or Path('out') / 'render' / f'{args.bag.stem}.mp4'
    if args.gif:
        out = out.with_suffix('.gif')
    if args.fps <= 0 or args.speed <= 0:
        return fail('--fps and --speed must be positive')
    try:
        overlays = Overlays.parse(args.overlays, args.nearest)
    except ValueError as exc:
        return fail(str(exc))
    started = time.monotonic()
    try:
        run_ = read_run(args.bag, args.recover)
    except (BagError, IncompleteRun) as exc:
        return fail(f'{args.bag} cannot be rendered: {exc}' if isinstance(exc, IncompleteRun)
                    else str(exc))
    t0, t1 = run_.span
    t0 += max(args.start, 0.0)
    if args.duration is not None:
        t1 = min(t1, t0 + args.duration)
    if t1 < t0:
        return fail(f'{args.bag}: the robot\'s states end at {run_.span[1]:.2f} s, before '
                    f'the start {t0:.2f} s')
    dt = args.speed / args.fps
    n = int(math.floor((t1 - t0) / dt + 1e-9)) + 1
    try:
        film = Film(run_, *args.size, view=args.view, overlays=overlays,
                    azimuth=args.azimuth, shadows=args.shadows)
    except ValueError as exc:
        return fail(str(exc))
    except (mujoco.FatalError, RuntimeError, ImportError, OSError) as exc:
        return fail(f'cannot open an offscreen OpenGL context ({exc}); MUJOCO_GL=egl '
                    'needs libEGL (apt install libegl1)')
    strip_at = set()
    if args.strip is not None and n:
        k = max(1, min(args.strip_frames, n))
        strip_at = {round(i * (n - 1) / max(k - 1, 1)) for i in range(k)}
    strip = []
    from tqdm import tqdm
    try:
        with VideoWriter(out, args.fps, *args.size) as writer:
            for i in tqdm(range(n), desc=f'szn render {out.name}', unit='frame',
                          disable=args.quiet, file=sys.stderr):
                img = film.frame(t0 + i * dt)
                writer.write(img)
                if i in strip_at:
                    strip.append(img)
    except VideoError as exc:
        return fail(str(exc))
    if strip:
        write_strip(strip, args.strip, args.strip_width)
    took = time.monotonic() - started
    print(f'szn render: wrote {out} ({n} frames, {args.size[0]}x{args.size[1]}, '
          f'{args.fps:g} fps, {t1 - t0:.1f} s of the run) in {took:.1f} s'
          + (f'; strip {args.strip}' if strip else ''))
    return 0

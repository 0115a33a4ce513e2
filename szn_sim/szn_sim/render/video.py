"""Video files from rendered frames (PyAV, FFmpeg's libraries in the wheel), and
``LiveRecorder``, which films a running MuJoCo simulation (the bridge's ``record_video``).

MP4 (also .mkv, .mov) is H.264 in yuv420p, which every player and browser plays; GIF
gets a 256-colour palette made from its first frame (FFmpeg's palettegen / paletteuse
filters), in which the pedestrians' colours keep their hues.
"""
from __future__ import annotations

import atexit
import math
from fractions import Fraction
from pathlib import Path

import numpy as np

VIDEO_SUFFIXES = ('.mp4', '.mkv', '.mov')


class VideoError(RuntimeError):
    """A video cannot be written; the text says why."""


class VideoWriter:
    """Frames (height, width, 3) uint8 RGB appended to a video file at ``fps``.

    ``fragmented`` MP4 writes its index with every key frame instead of at close, so a
    recording whose process is killed stays playable up to the last fragment."""

    def __init__(self, path: str | Path, fps: float, width: int, height: int,
                 crf: int = 23, fragmented: bool = False) -> None:
        import av
        self.path = Path(path)
        self.width, self.height = int(width), int(height)
        suffix = self.path.suffix.lower()
        self.gif = suffix == '.gif'
        if not self.gif and suffix not in VIDEO_SUFFIXES:
            raise VideoError(f'{self.path}: unknown video type {suffix or "(none)"} (use '
                             f'{", ".join(VIDEO_SUFFIXES)} or .gif)')
        if not self.gif and (self.width % 2 or self.height % 2):
            raise VideoError(f'H.264 needs an even frame size, not {width}x{height}')
        rate = Fraction(fps).limit_denominator(1001)
        options = {'movflags': 'frag_keyframe+empty_moov'} if fragmented else {}
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            self.container = av.open(str(self.path), 'w', options=options)
        except (OSError, av.FFmpegError) as exc:
            raise VideoError(f'cannot write {self.path}: {exc}') from None
        self.frames = 0
        self._graph = self._source = None      # GIF: made at the first frame
        self._time_base = 1 / rate
        if self.gif:
            self.stream = self.container.add_stream('gif', rate=rate)
            self.stream.pix_fmt = 'pal8'
        else:
            self.stream = self.container.add_stream('libx264', rate=rate)
            self.stream.pix_fmt = 'yuv420p'
            self.stream.options = {'crf': str(int(crf)), 'preset': 'veryfast'}
        self.stream.width, self.stream.height = self.width, self.height
        self._closed = False

    def _palette_graph(self, av, first):
        """The GIF's filter graph: one palette, made from the first frame (palettegen),
        for every frame (paletteuse with ordered dithering). A palette of its own per
        frame would keep more colours but triple the file: the GIF encoder stores only
        what changed from the previous frame, which needs one palette."""
        gen = av.filter.Graph()
        src = gen.add_buffer(width=self.width, height=self.height, format='rgb24',
                             time_base=self._time_base)
        pg = gen.add('palettegen', 'stats_mode=full')
        sink = gen.add('buffersink')
        src.link_to(pg)
        pg.link_to(sink)
        gen.configure()
        gen.push(first)
        gen.push(None)
        palette = gen.pull()
        g = av.filter.Graph()
        frames = g.add_buffer(width=self.width, height=self.height, format='rgb24',
                              time_base=self._time_base)
        pal = g.add_buffer(width=palette.width, height=palette.height,
                           format=palette.format.name, time_base=self._time_base)
        use = g.add('paletteuse', 'dither=bayer:bayer_scale=3')
        sink = g.add('buffersink')
        frames.link_to(use, 0, 0)
        pal.link_to(use, 0, 1)
        use.link_to(sink)
        g.configure()
        palette.pts = 0
        pal.push(palette)
        pal.push(None)                  # paletteuse keeps using the last palette
        return g, frames

    def _encode(self, frame) -> None:
        for packet in self.stream.encode(frame):
            self.container.mux(packet)

    def _drain(self) -> None:
        import av
        while True:
            try:
                out = self._graph.pull()
            except (av.BlockingIOError, av.EOFError):
                return
            self._encode(out)

    def write(self, image: np.ndarray) -> None:
        """Append one frame."""
        import av
        img = np.ascontiguousarray(image, dtype=np.uint8)
        if img.shape != (self.height, self.width, 3):
            raise VideoError(f'frame of shape {img.shape}, expected '
                             f'({self.height}, {self.width}, 3)')
        frame = av.VideoFrame.from_ndarray(img, format='rgb24')
        frame.pts = self.frames
        self.frames += 1
        if not self.gif:
            self._encode(frame)
            return
        if self._graph is None:
            self._graph, self._source = self._palette_graph(av, frame)
        self._source.push(frame)
        self._drain()

    def close(self) -> None:
        """Flush the encoder and finish the file; idempotent."""
        if self._closed:
            return
        self._closed = True
        try:
            if self._source is not None:
                self._source.push(None)
                self._drain()
            self._encode(None)
        finally:
            self.container.close()

    def __enter__(self) -> 'VideoWriter':
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class LiveRecorder:
    """Films a running simulation from a tracking camera: :meth:`record` after every
    physics advance renders a frame each 1/fps of simulation time, with the time burned
    in. ``attach(node)`` adds the pedestrians a node hears on /mocap/pedestrians. The
    file is fragmented MP4 (playable even if the process is killed) and is closed at
    interpreter exit, or by :meth:`close`.

    Rendering costs about 25 ms of CPU per frame under software EGL: a lockstep
    simulation filmed at 30 fps runs about 0.75 s of wall time slower per simulated
    second."""

    def __init__(self, path: str | Path, model_path: str | None = None, fps: float = 30.0,
                 width: int = 640, height: int = 480) -> None:
        from szn_sim.render.scene import SceneRenderer
        self.scene = SceneRenderer(width, height, model_path)
        self.writer = VideoWriter(path, fps, width, height, fragmented=True)
        self.period = 1.0 / fps
        self.next_t = -math.inf
        self.ped_xy = np.zeros((0, 2))
        self.follow = CameraFollower()
        atexit.register(self.close)

    def attach(self, node, topic: str = '/mocap/pedestrians') -> None:
        """Show the pedestrians ``node`` receives (geometry_msgs/PoseArray) from now on."""
        from geometry_msgs.msg import PoseArray

        def on_poses(msg) -> None:
            xy = np.array([(p.position.x, p.position.y) for p in msg.poses], float)
            xy = xy.reshape(-1, 2)
            self.ped_xy = xy[np.all(np.isfinite(xy), axis=1)]
        node.create_subscription(PoseArray, topic, on_poses, 10)

    def record(self, data) -> bool:
        """Render and write a frame of ``data`` (the simulation's MjData) if one is due;
        whether one was written."""
        from szn_sim.render.scene import burn_text, scene_geoms, tracking_camera
        t = float(data.time)
        if t < self.next_t:
            return False
        # frames on a fixed grid of the simulation clock (a late call skips the missed ones)
        self.next_t = t + self.period if self.next_t == -math.inf else self.next_t
        while self.next_t <= t:
            self.next_t += self.period
        self.scene.set_data(data)
        base = np.asarray(data.qpos[:2], float)
        # colours by index: crowd_sim lists its pedestrians in a fixed order (a detection
        # dropout shifts the colours for that message)
        geoms = scene_geoms(np.arange(len(self.ped_xy)), self.ped_xy)
        img = self.scene.render(tracking_camera(self.follow.update(t, base), 60.0), geoms)
        self.writer.write(burn_text(img, [f't = {t:6.2f} s']))
        return True

    def close(self) -> None:
        """Finish the file; idempotent."""
        self.writer.close()


class CameraFollower:
    """A camera target that follows a point with first-order lag (time constant ``tau``
    [s] of the run's clock), so the gait's sway does not shake the picture."""

    def __init__(self, tau: float = 0.8) -> None:
        self.tau = tau
        self.t: float | None = None
        self.xy = np.zeros(2)

    def update(self, t: float, xy) -> np.ndarray:
        """The target at time t for the followed point at xy."""
        xy = np.asarray(xy, float)[:2]
        if self.t is None:
            self.xy = xy.copy()
        elif t > self.t:
            self.xy = self.xy + (1.0 - math.exp(-(t - self.t) / self.tau)) * (xy - self.xy)
        if self.t is None or t > self.t:
            self.t = t
        return self.xy.copy()

"""One video frame of a run, drawn offscreen with ``mujoco.Renderer`` (ROS-free).

The robot is the description's MuJoCo model posed by a qpos (no physics: kinematics
only). Everything else is a decoration added to the renderer's ``MjvScene`` after
``update_scene``, so the model is never modified: pedestrians as capsules in an id
colour, and flat ground overlays (planned footsteps, the robot's social zonotopes, the
nearest pedestrians' predicted zonotopes, the goal, the path walked). :func:`scene_geoms`
builds those from arrays; :class:`SceneRenderer` renders them from a camera and
projects world points to pixels with the same camera (what the tests check against).

MuJoCo chooses its OpenGL backend from ``MUJOCO_GL`` when it is first imported; a
headless machine needs EGL. :func:`headless_gl` sets it when nothing imported MuJoCo yet
(`szn render`); in a process that imported it before with the default glfw backend (the
bridge, whose simulation imports MuJoCo at import) and has no display,
:class:`SceneRenderer` creates its renderer with MuJoCo's EGL context class.
"""
from __future__ import annotations

import colorsys
import math
import os
import sys
from contextlib import contextmanager
from dataclasses import dataclass, field

import numpy as np

PEDESTRIAN_RADIUS = 0.2          # [m] capsule radius (shoulder half-width)
PEDESTRIAN_HEIGHT = 1.7          # [m]
FOOT_HALF_SIZE = (0.1175, 0.04)  # [m] the model's sole, half length and half width
TRAIL_SPACING = 0.1              # [m] between the path's drawn points
LINE_WIDTH = 0.05                # [m] ground lines
# Opaque: MuJoCo draws a translucent geom twice (back faces, then front), and software
# rendering pays for every pass.
SOCIAL_RGBA = (0.85, 0.1, 0.1, 1.0)
FOOTSTEP_RGBA = (0.15, 0.35, 0.95, 1.0)
TRAIL_RGBA = (0.0, 0.75, 0.85, 1.0)
GOAL_RGBA = (1.0, 0.75, 0.0, 1.0)
MAX_GEOMS = 3000                 # model geoms + decorations per frame


def headless_gl() -> None:
    """Choose MuJoCo's EGL backend (offscreen, no display needed) unless MUJOCO_GL is set
    or MuJoCo was imported already (then its backend is fixed: see SceneRenderer)."""
    if 'mujoco' not in sys.modules:
        os.environ.setdefault('MUJOCO_GL', 'egl')


@contextmanager
def _egl_when_headless():
    """Within: ``mujoco.Renderer`` opens an EGL context if MuJoCo's backend is glfw (the
    default when MUJOCO_GL was unset at its import) and there is no display, where glfw
    cannot open one. MuJoCo looks the class up in this module attribute when a renderer
    is created; it is restored after."""
    import mujoco
    from mujoco.rendering.classic import gl_context
    backend = getattr(mujoco, 'GLContext', None)
    if backend is None or not backend.__module__.startswith('mujoco.glfw') \
            or os.environ.get('DISPLAY') or os.environ.get('WAYLAND_DISPLAY'):
        yield
        return
    from mujoco.egl import GLContext
    saved = gl_context.GLContext
    gl_context.GLContext = GLContext
    try:
        yield
    finally:
        gl_context.GLContext = saved


def id_colour(k: int) -> tuple[float, float, float, float]:
    """A distinct, saturated colour per pedestrian id (golden-ratio hue steps; never the
    robot's grey-blue or the floor's grey)."""
    h = (0.07 + 0.618033988749895 * int(k)) % 1.0
    r, g, b = colorsys.hsv_to_rgb(h, 0.75, 0.95)
    return (r, g, b, 1.0)


@dataclass
class Geom:
    """A decoration: a MuJoCo geom at ``pos`` with rotation ``mat`` (3x3), or, when
    ``end`` is set, a ``kind`` connector of radius ``size[0]`` from ``pos`` to ``end``."""

    kind: str                               # 'capsule', 'box', 'cylinder', 'sphere'
    pos: tuple[float, float, float]
    size: tuple[float, float, float]
    rgba: tuple[float, float, float, float]
    mat: np.ndarray = field(default_factory=lambda: np.eye(3))
    end: tuple[float, float, float] | None = None


def _yaw_mat(yaw: float) -> np.ndarray:
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def polyline(points: np.ndarray, rgba, z: float, closed: bool = False,
             width: float = LINE_WIDTH) -> list[Geom]:
    """Ground line segments through points (N, 2) at height z, as flat boxes ``width``
    [m] wide (a box is 12 triangles, a capsule hundreds: software rendering pays per
    triangle)."""
    pts = np.asarray(points, float).reshape(-1, 2)
    if closed and len(pts) > 2:
        pts = np.vstack([pts, pts[:1]])
    out = []
    for a, b in zip(pts[:-1], pts[1:]):
        d = b - a
        length = float(np.hypot(*d))
        if length > 1e-6:
            mid = (a + b) / 2
            size = (length / 2 + width / 2, width / 2, 0.002)
            out.append(Geom('box', (mid[0], mid[1], z), size, rgba,
                            mat=_yaw_mat(math.atan2(d[1], d[0]))))
    return out


def zonotope_outline(center, generators, rgba, z: float,
                     width: float = LINE_WIDTH) -> list[Geom]:
    """The outline of the 2-D zonotope Z(c, G) on the ground."""
    from szn_planner.zonotope_vertices import vertices
    return polyline(vertices(np.asarray(center, float), np.asarray(generators, float)),
                    rgba, z, closed=True, width=width)


def thin_path(points: np.ndarray, spacing: float = TRAIL_SPACING) -> np.ndarray:
    """The points of a path at least ``spacing`` apart, first and last kept."""
    pts = np.asarray(points, float).reshape(-1, 2)
    if len(pts) < 3:
        return pts
    out = [pts[0]]
    for p in pts[1:-1]:
        if np.hypot(*(p - out[-1])) >= spacing:
            out.append(p)
    out.append(pts[-1])
    return np.array(out)


@dataclass
class Overlays:
    """Which overlays :func:`scene_geoms` draws."""

    footsteps: bool = True      # the newest plan's footsteps
    social: bool = True         # the robot's social zonotopes (ESN path)
    predictions: bool = True    # PPN zonotopes of the nearest pedestrians
    goal: bool = True
    trail: bool = True          # the path the base walked
    nearest: int = 3            # pedestrians whose predictions are drawn

    NAMES = ('footsteps', 'social', 'predictions', 'goal', 'trail')

    @classmethod
    def parse(cls, text: str, nearest: int = 3) -> 'Overlays':
        """'all', 'none' or a comma-separated subset of NAMES."""
        words = {w.strip() for w in text.split(',') if w.strip()}
        if words == {'all'}:
            words = set(cls.NAMES)
        elif words == {'none'}:
            words = set()
        bad = words - set(cls.NAMES)
        if bad:
            raise ValueError(f'unknown overlay {", ".join(sorted(bad))} (choose from '
                             f'{", ".join(cls.NAMES)}, all, none)')
        return cls(**{n: n in words for n in cls.NAMES}, nearest=nearest)


def scene_geoms(ped_ids: np.ndarray, ped_xy: np.ndarray, robot_xy=None,
                overlays: Overlays | None = None, goal=None, footsteps=None,
                social=(), predictions=(), trail=None) -> list[Geom]:
    """The decorations of one frame: pedestrians (ids (N,), positions (N, 2)) and the
    enabled overlays (footsteps (n, 3: x, y, yaw); zonotopes as (center, generators);
    predictions one list of zonotopes per pedestrian; trail (M, 2))."""
    ov = overlays or Overlays()
    out: list[Geom] = []
    half = (PEDESTRIAN_HEIGHT - 2 * PEDESTRIAN_RADIUS) / 2
    ped_xy = np.asarray(ped_xy, float).reshape(-1, 2)
    for k, (x, y) in zip(ped_ids, ped_xy):
        out.append(Geom('capsule', (x, y, PEDESTRIAN_RADIUS + half),
                        (PEDESTRIAN_RADIUS, half, 0.0), id_colour(int(k))))
    if ov.trail and trail is not None and len(trail) > 1:
        out += polyline(thin_path(trail), TRAIL_RGBA, 0.006, width=0.04)
    if ov.goal and goal is not None:
        out.append(Geom('cylinder', (goal[0], goal[1], 0.004), (0.3, 0.004, 0.0), GOAL_RGBA))
        out.append(Geom('cylinder', (goal[0], goal[1], 0.75), (0.025, 0.75, 0.0), GOAL_RGBA))
    if ov.footsteps and footsteps is not None:
        for x, y, yaw in np.asarray(footsteps, float).reshape(-1, 3):
            out.append(Geom('box', (x, y, 0.008), (*FOOT_HALF_SIZE, 0.004), FOOTSTEP_RGBA,
                            mat=_yaw_mat(yaw)))
    if ov.social:
        for c, G in social:
            out += zonotope_outline(c, G, SOCIAL_RGBA, 0.012)
    if ov.predictions and predictions and robot_xy is not None and ov.nearest > 0:
        firsts = [(i, seq[0][0]) for i, seq in enumerate(predictions) if seq]
        firsts.sort(key=lambda it: float(np.hypot(*(it[1] - robot_xy[:2]))))
        for i, c0 in firsts[:ov.nearest]:
            rgba = (0.5, 0.5, 0.5, 1.0)
            if len(ped_xy):          # the predicted person's colour: the nearest detection
                j = int(np.argmin(np.hypot(*(ped_xy - c0).T)))
                if np.hypot(*(ped_xy[j] - c0)) < 1.0:
                    rgba = id_colour(int(ped_ids[j]))
            for c, G in predictions[i]:
                out += zonotope_outline(c, G, rgba, 0.010, width=0.03)
    return out


def tracking_camera(target, azimuth: float, distance: float = 5.0,
                    elevation: float = -30.0):
    """A free camera looking at ``target`` (x, y) 0.8 m up, from ``azimuth`` [deg]
    (0: looking along +x; MuJoCo's convention) and ``elevation`` [deg]."""
    import mujoco
    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_FREE
    cam.lookat[:] = (float(target[0]), float(target[1]), 0.8)
    cam.distance, cam.azimuth, cam.elevation = distance, azimuth, elevation
    return cam


def top_camera(bounds, aspect: float, margin: float = 1.1):
    """An orthographic camera looking straight down at the box (xmin, xmax, ymin, ymax)
    [m], +x to the right and +y up in the image; returns (camera, the image's height in
    metres: what :meth:`SceneRenderer.render` takes as ``ortho_height``). Orthographic, so
    a capsule's top covers its foot and positions read as on a map."""
    import mujoco
    xmin, xmax, ymin, ymax = bounds
    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_FREE
    cam.orthographic = 1
    cam.lookat[:] = ((xmin + xmax) / 2, (ymin + ymax) / 2, 0.0)
    cam.distance, cam.azimuth, cam.elevation = 20.0, 90.0, -90.0
    return cam, margin * max(ymax - ymin, (xmax - xmin) / aspect)


class SceneRenderer:
    """The robot model and its decorations rendered offscreen at width x height pixels."""

    def __init__(self, width: int, height: int, model_path: str | None = None,
                 shadows: bool = False) -> None:
        headless_gl()
        import mujoco

        from szn_description.robot import JOINT_NAMES, load_model
        self.model = load_model(model_path)
        g = self.model.vis.global_
        g.offwidth, g.offheight = max(g.offwidth, width), max(g.offheight, height)
        self.data = mujoco.MjData(self.model)
        mujoco.mj_forward(self.model, self.data)     # lights and bodies placed: drawable
        self.width, self.height = width, height
        # shadows triple the time of a frame under software EGL (llvmpipe); the floor's
        # reflection doubles it and is barely visible at the model's 0.05 reflectance
        self.shadows = shadows
        with _egl_when_headless():
            self.renderer = mujoco.Renderer(self.model, height, width, max_geom=MAX_GEOMS)
        # coarser capsules and cylinders than the viewer's (28 slices): a frame of 30
        # pedestrians costs a third of the time under software EGL, and looks the same
        self.model.vis.quality.numslices = 16
        self.model.vis.quality.numstacks = 6
        # the model's lights are for the viewer; a brighter headlight shows the top view
        self.model.vis.headlight.ambient[:] = 0.35
        self.model.vis.headlight.diffuse[:] = 0.55
        self._qadr = np.array([self.model.joint(j).qposadr[0] for j in JOINT_NAMES])
        self._types = {'capsule': mujoco.mjtGeom.mjGEOM_CAPSULE,
                       'box': mujoco.mjtGeom.mjGEOM_BOX,
                       'cylinder': mujoco.mjtGeom.mjGEOM_CYLINDER,
                       'sphere': mujoco.mjtGeom.mjGEOM_SPHERE}
        self.dropped = 0              # decorations beyond MAX_GEOMS, not drawn

    def pose(self, qpos: np.ndarray) -> None:
        """Place the robot: qpos is base position, base quaternion, joints (19,)."""
        import mujoco
        q = np.asarray(qpos, float)
        self.data.qpos[:7] = q[:7]
        self.data.qpos[self._qadr] = q[7:]
        mujoco.mj_kinematics(self.model, self.data)

    def set_data(self, data) -> None:
        """Show the state of a running simulation (an MjData of the same model)."""
        self.data = data

    def render(self, camera, geoms: list[Geom] = (), ortho_height: float | None = None
               ) -> np.ndarray:
        """The image (height, width, 3) uint8 of the posed robot and ``geoms``;
        ``ortho_height`` [m] is an orthographic camera's view height."""
        import mujoco
        r = self.renderer
        g = self.model.vis.global_
        fovy = g.fovy
        if ortho_height is not None:    # MuJoCo reads a free orthographic camera's height
            g.fovy = ortho_height       # from the model's fovy, in metres
        try:
            r.update_scene(self.data, camera)
        finally:
            g.fovy = fovy
        scn = r.scene
        scn.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = int(self.shadows)
        scn.flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = 0
        for g in geoms:
            if scn.ngeom >= scn.maxgeom:
                self.dropped += 1
                continue
            geom = scn.geoms[scn.ngeom]
            kind = self._types[g.kind]
            rgba = np.asarray(g.rgba, np.float32)
            if g.end is not None:
                mujoco.mjv_initGeom(geom, kind, np.zeros(3), np.zeros(3), np.eye(3).ravel(),
                                    rgba)
                mujoco.mjv_connector(geom, kind, g.size[0], np.asarray(g.pos, float),
                                     np.asarray(g.end, float))
            else:
                mujoco.mjv_initGeom(geom, kind, np.asarray(g.size, float),
                                    np.asarray(g.pos, float),
                                    np.asarray(g.mat, float).ravel(), rgba)
            scn.ngeom += 1
        return r.render()

    def project(self, points) -> np.ndarray:
        """Pixel coordinates (column, row) of world points (N, 3) in the last rendered
        image, through the camera MuJoCo rendered it with; NaN behind the camera."""
        import mujoco
        scn = self.renderer.scene
        cam = mujoco.mjv_averageCamera(scn.camera[0], scn.camera[1])
        pos, fwd, up = (np.asarray(cam.pos, float), np.asarray(cam.forward, float),
                        np.asarray(cam.up, float))
        right = np.cross(fwd, up)
        d = np.asarray(points, float).reshape(-1, 3) - pos
        x, y, z = d @ right, d @ up, d @ fwd
        near, top, bottom = cam.frustum_near, cam.frustum_top, cam.frustum_bottom
        half_h = (top - bottom) / 2
        # mjr_render fits the frustum's width to the viewport's aspect when it is 0
        half_w = cam.frustum_width or half_h * self.width / self.height
        with np.errstate(divide='ignore', invalid='ignore'):
            xn, yn = (x, y) if cam.orthographic else (x * near / z, y * near / z)
            col = (xn - (cam.frustum_center - half_w)) / (2 * half_w) * self.width
            row = (top - yn) / (top - bottom) * self.height
        out = np.stack([col, row], axis=1)
        out[z <= 0] = np.nan
        return out

    def close(self) -> None:
        """Free the GL context."""
        self.renderer.close()


def burn_text(image: np.ndarray, lines: list[str], corner: str = 'top-left',
              size: int | None = None) -> np.ndarray:
    """``image`` with ``lines`` written on a dark translucent box in a corner."""
    from PIL import Image, ImageDraw, ImageFont
    h = image.shape[0]
    font = ImageFont.load_default(size=size or max(11, h // 26))
    im = Image.fromarray(image).convert('RGBA')
    layer = Image.new('RGBA', im.size, (0, 0, 0, 0))
    draw = ImageDraw.Draw(layer)
    boxes = [draw.textbbox((0, 0), ln, font=font) for ln in lines]
    line_h = max((b[3] for b in boxes), default=0) + 4
    w = max((b[2] for b in boxes), default=0) + 12
    total = line_h * len(lines) + 8
    x0 = 6 if 'left' in corner else im.size[0] - w - 6
    y0 = 6 if 'top' in corner else h - total - 6
    draw.rectangle((x0, y0, x0 + w, y0 + total), fill=(0, 0, 0, 140))
    for i, ln in enumerate(lines):
        draw.text((x0 + 6, y0 + 4 + i * line_h), ln, font=font, fill=(255, 255, 255, 255))
    return np.asarray(Image.alpha_composite(im, layer).convert('RGB'))

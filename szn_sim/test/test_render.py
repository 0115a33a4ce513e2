"""`szn render` and szn_sim.render: the qpos a bag gives, pedestrian ids, frames that show
the robot and the pedestrians where the bag says they are, the video files, the one-line
errors for bags that lack what a frame needs, and the live recorder the bridge uses."""
import argparse
import os
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace as NS

import numpy as np
import pytest

from szn_description.robot import JOINT_NAMES
from szn_sim.render.run_data import IncompleteRun, associate, collect

DATA = Path(__file__).resolve().parent / 'data'
SHORT_BAG = DATA / 'render_short.mcap'    # 1.2 s of a paper_scene run (tools/trim_bag.py)
DEMO_BAG = Path(__file__).resolve().parents[2] / 'szn_bringup' / 'bags' / 'demo_paper_scene.mcap'


def stamp(t: float) -> NS:
    return NS(sec=int(t), nanosec=int(round((t % 1.0) * 1e9)))


def odom(t: float, pos, quat) -> tuple:
    p = NS(x=pos[0], y=pos[1], z=pos[2])
    q = NS(w=quat[0], x=quat[1], y=quat[2], z=quat[3])
    pose = NS(pose=NS(position=p, orientation=q))
    return ('/robot/odom', NS(header=NS(stamp=stamp(t)), pose=pose), 0)


def joints(t: float, q, names=JOINT_NAMES) -> tuple:
    return ('/robot/joint_states', NS(header=NS(stamp=stamp(t)), name=list(names),
                                      position=list(q)), 0)


def mocap(t: float, xy) -> tuple:
    poses = [NS(position=NS(x=x, y=y)) for x, y in xy]
    return ('/mocap/pedestrians', NS(header=NS(stamp=stamp(t)), poses=poses), 0)


def test_odometry_and_joint_states_are_the_full_qpos() -> None:
    """The bridge's odometry (base pose) and joint states (JOINT_NAMES order) hold every
    qpos entry of the model, so a bag of both poses the robot exactly."""
    from szn_sim.digit_sim import DigitSim
    sim = DigitSim()
    sim.damp(5.0)
    sim.step(400)                            # 0.2 s sagging under damping: not the default
    s = sim.state()
    assert sim.model.nq == 7 + len(JOINT_NAMES)
    np.testing.assert_array_equal(s.qpos(), sim.data.qpos)
    # joint states in another order than the stack's: collect reorders them by name
    perm = np.random.default_rng(0).permutation(len(JOINT_NAMES))
    msgs = [odom(s.t, s.base_pos, s.base_quat),
            joints(s.t, s.q[perm], [JOINT_NAMES[i] for i in perm]), mocap(s.t, [(1.0, 2.0)])]
    run = collect(msgs)
    np.testing.assert_allclose(run.qpos(s.t), sim.data.qpos, atol=1e-12)


def test_qpos_is_interpolated_between_the_thinned_samples() -> None:
    q0, q1 = np.zeros(12), np.linspace(0.0, 1.1, 12)
    c, s = np.cos(0.2), np.sin(0.2)
    run = collect([odom(0.0, (0, 0, 0.9), (1, 0, 0, 0)), odom(1.0, (1.0, 2.0, 0.9), (c, 0, 0, s)),
                   joints(0.0, q0), joints(0.5, q1), mocap(0.0, [])])
    q = run.qpos(0.5)
    np.testing.assert_allclose(q[:3], (0.5, 1.0, 0.9))
    np.testing.assert_allclose(q[3:7], (np.cos(0.1), 0, 0, np.sin(0.1)), atol=1e-3)
    np.testing.assert_allclose(q[7:], q1)
    np.testing.assert_allclose(run.qpos(0.25)[7:], q1 / 2)
    assert run.span == (0.0, 0.5)


def test_association_keeps_each_pedestrian_its_id() -> None:
    """Two people walk past each other; the messages list them in changing orders, and one
    of them is missing from two messages (a dropout): each keeps one id."""
    times = np.arange(20) * 0.05
    dets = []
    for k, t in enumerate(times):
        a, b = (1.2 * t, 0.0), (1.0 - 1.2 * t, 0.3)
        rows = [b, a] if k % 3 else [a, b]
        if k in (8, 9):
            rows = [b]
        dets.append(np.array(rows))
    ids = associate(times, dets)
    for k, (row, det) in enumerate(zip(ids, dets)):
        for i, xy in zip(row, det):
            assert i == (0 if xy[1] == 0.0 else 1), (k, xy, row)


def test_missing_topics_and_joints_are_named() -> None:
    with pytest.raises(IncompleteRun, match='/robot/joint_states'):
        collect([odom(0.0, (0, 0, 1), (1, 0, 0, 0)), mocap(0.0, [])])
    with pytest.raises(IncompleteRun, match='lacks the joints left_knee'):
        collect([odom(0.0, (0, 0, 1), (1, 0, 0, 0)), mocap(0.0, []),
                 joints(0.0, np.zeros(11), [n for n in JOINT_NAMES if n != 'left_knee'])])


def _bag_truth(t: float):
    """From the bag's own messages, read here without szn_sim.render: the base position
    at t (odometry interpolated) and the detections of the mocap message stamped t."""
    from szn_util.bag.mcap_io import BagReader
    from szn_util.bag.ros import decoded_messages
    base_t, base, peds = [], [], None
    with BagReader(SHORT_BAG) as reader:
        for topic, msg, _ in decoded_messages(reader, ['/robot/odom', '/mocap/pedestrians']):
            ts = msg.header.stamp.sec + 1e-9 * msg.header.stamp.nanosec
            if topic == '/robot/odom':
                p = msg.pose.pose.position
                base_t.append(ts)
                base.append((p.x, p.y, p.z))
            elif abs(ts - t) < 1e-6:
                peds = np.array([(p.position.x, p.position.y) for p in msg.poses])
    base = np.array(base)
    return np.array([np.interp(t, base_t, base[:, i]) for i in range(3)]), peds


def _differs(img: np.ndarray, empty: np.ndarray, col: float, row: float) -> bool:
    """Whether the 3 x 3 pixels around (col, row) differ from the empty floor's."""
    c, r = int(round(col)), int(round(row))
    a = img[r - 1:r + 2, c - 1:c + 2].astype(int)
    b = empty[r - 1:r + 2, c - 1:c + 2].astype(int)
    return np.abs(a - b).sum(axis=2).mean() > 30


@pytest.fixture(scope='module')
def film():
    from szn_sim.render.cmd import Film, read_run
    from szn_sim.render.scene import Overlays
    run = read_run(SHORT_BAG)
    # no overlays: the pixels at a pedestrian's foot must be the pedestrian's
    f = Film(run, 640, 240, overlays=Overlays.parse('none'))
    yield f
    f.scene.close()


@pytest.mark.parametrize('view', ['track', 'top'])
def test_frames_show_the_robot_and_pedestrians_where_the_bag_says(film, view) -> None:
    from szn_sim.render.scene import scene_geoms, tracking_camera
    run = film.run
    t = float(run.pedestrians.t[len(run.pedestrians.t) // 2])      # a mocap stamp
    base, peds = _bag_truth(t)
    assert peds is not None and len(peds) >= 20
    sc = film.scene
    q = run.qpos(t)
    if view == 'track':
        cam, ortho = tracking_camera(q[:2], film.azimuth), None
    else:
        cam, ortho = film.top, film.top_height
    ids, xy = run.pedestrians.at(t)
    np.testing.assert_allclose(np.sort(xy, axis=0), np.sort(peds, axis=0))
    sc.pose(q)
    img = sc.render(cam, scene_geoms(ids, xy), ortho_height=ortho)
    far = q.copy()
    far[:3] = (1e4, 1e4, 0.9)                  # the robot out of sight: the empty floor
    sc.pose(far)
    empty = sc.render(cam, [], ortho_height=ortho)
    h, w = img.shape[:2]
    # the robot: its torso (0.25 m above base_link) and its pelvis
    torso = sc.project([base + (0, 0, 0.25)])[0]
    assert 0 <= torso[0] < w and 0 <= torso[1] < h, torso
    assert _differs(img, empty, *torso), f'no robot at {torso} ({view})'
    # every pedestrian inside the picture: its capsule's middle (track), top (top view)
    z = 0.85 if view == 'track' else 1.69
    px = sc.project(np.column_stack([peds, np.full(len(peds), z)]))
    inside = [p for p in px if 2 <= p[0] < w - 2 and 2 <= p[1] < h - 2]
    assert len(inside) >= (4 if view == 'track' else 20), (view, len(inside))
    for p in inside:
        assert _differs(img, empty, *p), f'no pedestrian at {p} ({view})'
    # the control: floor pixels away from the robot's and every pedestrian's silhouette
    # (their projected upright segments; in perspective a person hides the floor behind)
    # look like the empty floor
    bodies = [(base[:2], 1.5)] + [(p, 1.7) for p in peds]
    segs = [(sc.project([(*xy, 0.0)])[0], sc.project([(*xy, top)])[0]) for xy, top in bodies]
    grid = np.array([(x, y, 0.0) for x in np.arange(-2, 16, 0.5)
                     for y in np.arange(-2, 16, 0.5)])
    floor = [p for p in sc.project(grid) if 2 <= p[0] < w - 2 and 2 <= p[1] < h - 2
             and min(_to_segment(p, a, b) for a, b in segs) > 25]
    assert len(floor) >= 5, (view, len(floor))
    assert not any(_differs(img, empty, *p) for p in floor)


def _to_segment(p, a, b) -> float:
    """Pixel distance from p to the segment a-b."""
    d = b - a
    s = 0.0 if not d.any() else float(np.clip(np.dot(p - a, d) / np.dot(d, d), 0.0, 1.0))
    return float(np.hypot(*(p - a - s * d)))


def _args(**kw) -> argparse.Namespace:
    from szn_sim.render import cmd
    parser = argparse.ArgumentParser()
    cmd.add_arguments(parser)
    argv = [str(kw.pop('bag'))]
    for k, v in kw.items():
        argv += [f'--{k.replace("_", "-")}'] + ([] if v is True else [str(v)])
    return parser.parse_args(argv + ['--quiet'])


@pytest.mark.parametrize('suffix', ['.mp4', '.gif'])
def test_szn_render_writes_the_video(tmp_path: Path, suffix: str) -> None:
    import av

    from szn_sim.render import cmd
    out = tmp_path / f'run{suffix}'
    strip = tmp_path / 'strip.png'
    assert cmd.run(_args(bag=SHORT_BAG, out=out, fps=5, size='320x120', strip=strip,
                         strip_frames=2, strip_width=200)) == 0
    with av.open(str(out)) as c:
        frames = [f.to_ndarray(format='rgb24') for f in c.decode(video=0)]
    # a frame every 0.2 s over the span where both odometry and joint states exist
    t0, t1 = cmd.read_run(SHORT_BAG).span
    assert 1.0 < t1 - t0 < 1.2
    assert len(frames) == int((t1 - t0) / 0.2) + 1 and frames[0].shape == (120, 320, 3)
    assert np.abs(frames[0].astype(int) - frames[-1].astype(int)).mean() > 1  # it moves
    from PIL import Image
    assert Image.open(strip).size[0] == 200


def test_an_incomplete_bag_is_one_line_naming_what_is_missing(tmp_path: Path) -> None:
    # the shipped demo bag predates the recording of the robot's joint states and odometry
    r = subprocess.run(['szn', 'render', str(DEMO_BAG), '--out', str(tmp_path / 'x.mp4')],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 1
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1, r.stderr
    assert lines[0].startswith('szn render: error: ')
    assert '/robot/joint_states' in lines[0] and '/robot/odom' in lines[0]
    assert '/mocap/pedestrians' not in lines[0]
    assert not (tmp_path / 'x.mp4').exists()
    # a file that is not a bag
    bad = tmp_path / 'bad.mcap'
    bad.write_bytes(b'not an mcap file at all')
    r = subprocess.run(['szn', 'render', str(bad)], capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 1 and len(r.stderr.strip().splitlines()) == 1, r.stderr


def test_a_bag_without_pedestrians_is_named(tmp_path: Path) -> None:
    from szn_util.bag.mcap_io import BagReader
    from szn_util.bag.mcap_writer import BagWriter
    from szn_sim.render import cmd
    cut = tmp_path / 'robot_only.mcap'
    with BagReader(SHORT_BAG) as reader, BagWriter(cut) as writer:
        infos = {t.name: t for t in reader.summary.topics}
        for name in ('/robot/odom', '/robot/joint_states'):
            i = infos[name]
            writer.add_topic(name, i.type, i.definition, i.offered_qos, i.type_hash)
        for topic, data, log_ns, _ in reader.messages(['/robot/odom', '/robot/joint_states']):
            writer.write(topic, data, log_ns)
    with pytest.raises(IncompleteRun, match=r'no /mocap/pedestrians \(the pedestrians\)$'):
        cmd.read_run(cut)


def test_live_recorder_films_a_running_simulation(tmp_path: Path) -> None:
    """What the bridge's record_video does: a frame per 1/fps of simulation time."""
    import av

    from szn_sim.digit_sim import DigitSim
    from szn_sim.render.video import LiveRecorder
    sim = DigitSim()
    rec = LiveRecorder(tmp_path / 'live.mp4', fps=10, width=160, height=120)
    rec.ped_xy = np.array([[1.0, 0.0]])
    written = 0
    for _ in range(250):                     # 0.5 s in control periods of 2 ms
        sim.step(4)
        written += rec.record(sim.data)
    rec.close()
    assert written == 5
    with av.open(str(tmp_path / 'live.mp4')) as c:
        frames = [f.to_ndarray(format='rgb24') for f in c.decode(video=0)]
    assert len(frames) == 5 and frames[0].shape == (120, 160, 3)


def test_renders_where_mujoco_was_imported_without_a_backend() -> None:
    """The bridge imports MuJoCo (its simulation) before a recorder exists, with MUJOCO_GL
    unset and no display: the renderer still opens an (EGL) context and draws."""
    unset = ('MUJOCO_GL', 'DISPLAY', 'WAYLAND_DISPLAY')
    env = {k: v for k, v in os.environ.items() if k not in unset}
    code = ('import mujoco\n'
            'from szn_sim.render.scene import SceneRenderer, tracking_camera\n'
            'r = SceneRenderer(64, 48)\n'
            'img = r.render(tracking_camera((0, 0), 0.0))\n'
            'print(mujoco.GLContext.__module__, img.shape, int(img.max()))\n')
    r = subprocess.run([sys.executable, '-c', code], env=env, capture_output=True,
                       text=True, timeout=120)
    assert r.returncode == 0, r.stderr[-2000:]
    assert r.stdout.strip().splitlines()[-1].startswith('mujoco.glfw (48, 64, 3)')
    assert int(r.stdout.split()[-1]) > 50, r.stdout


def test_the_bridge_films_with_record_video(tmp_path: Path) -> None:
    """digit_bridge's record_video parameter: every advance offers the recorder the
    simulation, which writes a frame per 1/30 s of simulated time."""
    import av
    import rclpy
    from rclpy.parameter import Parameter

    from szn_sim.bridge_node import DigitBridge
    context = rclpy.Context()
    rclpy.init(context=context)
    try:
        out = tmp_path / 'live.mp4'
        bridge = DigitBridge(context=context, namespace=f'/render_test_{os.getpid()}',
                             parameter_overrides=[Parameter('record_video', value=str(out))])
        for _ in range(100):                 # 0.2 s of control periods
            bridge.advance()
        bridge.video.close()
        bridge.destroy_node()
    finally:
        rclpy.shutdown(context=context)
    with av.open(str(out)) as c:
        frames = [f.to_ndarray(format='rgb24') for f in c.decode(video=0)]
    # the first frame at the first advance (2 ms), then one every 1/30 s: 6 in 0.2 s
    assert len(frames) == 6 and frames[0].shape == (480, 640, 3)

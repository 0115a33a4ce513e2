"""The PPN predictor core and the szn_prediction node."""
import time

import numpy as np
import pytest
import rclpy
from geometry_msgs.msg import Point
from rclpy.parameter import Parameter

from szn_msgs.msg import FootstepPlan, LipState, PedestrianPredictionArray, PedestrianTrack, \
    PedestrianTrackArray
from szn_planner.networks.weights import init_params, save_weights
from szn_planner.prediction import conservative_sets, PedestrianPredictor, TrackInput, \
    YoungTracks
from szn_planner.set_calibration import distance_to_zonotope, OnlineSetCalibration
from szn_planner.zonotope_vertices import vertices


@pytest.fixture(scope='module')
def weights(tmp_path_factory):
    path = tmp_path_factory.mktemp('w') / 'ppn.npz'
    save_weights(path, 'ppn', init_params('ppn', 0), {})
    return path


def _walker(tid, start, step=(0.4, 0.0)):
    hist = np.array(start) + np.arange(-7, 1)[:, None] * np.array(step)
    return TrackInput(tid, hist, np.ones(8, bool))


def test_predictor_filters_and_orders(weights) -> None:
    # young tracks (fewer than 4 observed samples) only within 1 m
    pred = PedestrianPredictor(weights, sensory_radius=4.0, max_pedestrians=2,
                               young=YoungTracks(radius=1.0))
    bad = TrackInput(9, np.full((8, 2), np.nan), np.ones(8, bool))
    short = TrackInput(8, np.zeros((3, 2)), np.ones(3, bool))
    unseen = TrackInput(7, np.zeros((8, 2)) + 1.0, np.zeros(8, bool))
    tracks = [_walker(1, (3.0, 0)), _walker(2, (1.0, 0)), _walker(3, (2.0, 0)),
              _walker(4, (10.0, 0)), bad, short, unseen]
    res = pred.predict([0.0, 0.0], [0.3, 0.0], tracks)
    assert [p.track_id for p in res.predictions] == [2, 3]       # nearest first, capped
    assert res.skipped == {1: 'beyond max_pedestrians', 9: 'history not finite',
                           8: 'history shorter than 8 steps', 7: 'only 0 observed samples'}
    # world frame: translating the whole scene translates the prediction
    moved = pred.predict([5.0, -2.0], [0.3, 0.0],
                         [TrackInput(2, _walker(2, (1.0, 0)).history + [5.0, -2.0],
                                     np.ones(8, bool))])
    np.testing.assert_allclose(moved.predictions[0].centers,
                               res.predictions[0].centers + [5.0, -2.0], atol=1e-12)
    with pytest.raises(ValueError, match='finite'):
        pred.predict([np.nan, 0.0], [0.0, 0.0], tracks)


def test_a_young_track_near_the_robot_gets_a_conservative_set_from_its_first_sample(
        weights) -> None:
    # issue 23 item 2: one observed sample (the tracker fills the rest), 0.6 m from the
    # robot: it used to be skipped until 4 samples were observed (about 2 s)
    pred = PedestrianPredictor(weights, young=YoungTracks(radius=4.0, speed=1.4, margin=0.1))
    new = TrackInput(5, np.full((8, 2), [0.6, 0.1]), np.array([False] * 7 + [True]))
    far = TrackInput(6, np.full((8, 2), [4.5, 0.0]), np.array([False] * 7 + [True]))
    res = pred.predict([0.0, 0.0], [0.3, 0.0], [_walker(1, (3.0, 0)), new, far])
    assert [p.track_id for p in res.predictions] == [5, 1]           # nearest first
    assert res.skipped == {6: 'only 1 observed samples'}            # beyond 4 m: not yet
    young, ppn = res.predictions
    assert young.conservative and not ppn.conservative
    # standing where seen; set i holds every point reachable by the end of step i + 2
    np.testing.assert_allclose(young.centers, np.full((7, 2), [0.6, 0.1]))
    angles = np.linspace(0, 2 * np.pi, 64, endpoint=False)
    for i, (c, g) in enumerate(zip(young.centers, young.generators)):
        r = 0.1 + 1.4 * 0.4 * (i + 2)
        ring = c + r * np.stack([np.cos(angles), np.sin(angles)], axis=1)
        assert max(distance_to_zonotope(c, g, p) for p in ring) < 1e-9
        assert min(np.linalg.norm(vertices(c, g) - c, axis=1)) < r * 1.09   # not much more
    # with the online calibration the young track's sets carry as many generators as
    # PPN's inflated ones (one message, one generator count) and are not scored
    cal = PedestrianPredictor(weights, calibration=OnlineSetCalibration(0.9, 2))
    res = cal.predict([0.0, 0.0], [0.3, 0.0], [_walker(1, (3.0, 0)), new], time=0.0)
    assert {p.generators.shape for p in res.predictions} == {(7, 2, 8)}
    assert set(cal.calibration._records[-1][1]) == {1}
    # without a PPN-aged track at all
    alone = cal.predict([0.0, 0.0], [0.3, 0.0], [new], time=0.4)
    assert alone.predictions[0].generators.shape == (7, 2, 8)
    c, g = conservative_sets([1.0, 2.0], 1.0, 0.0, 0.5)
    assert c.shape == (7, 2) and g.shape == (7, 2, 4)


def test_predictor_rejects_an_esn_file(tmp_path) -> None:
    save_weights(tmp_path / 'esn.npz', 'esn', init_params('esn', 0), {})
    with pytest.raises(ValueError, match='not a PPN'):
        PedestrianPredictor(tmp_path / 'esn.npz')


def test_vertices_outline_the_zonotope() -> None:
    G = np.array([[1.0, 0.0, 0.5, 0.0], [0.0, 1.0, 0.5, 0.0]])
    v = vertices(np.zeros(2), G)
    assert v.shape == (6, 2)
    assert np.max(np.abs(v[:, 0])) == pytest.approx(1.5)


def test_prediction_node_round_trip(weights) -> None:
    from szn_planner.prediction_node import PredictionNode
    context = rclpy.Context()
    rclpy.init(context=context)
    try:
        node = PredictionNode(context=context,
                              parameter_overrides=[Parameter('weights', value=str(weights))])
        io = rclpy.create_node('prediction_test_io', context=context)
        got = []
        io.create_subscription(PedestrianPredictionArray, 'prediction/pedestrians',
                               got.append, 10)
        lip_pub = io.create_publisher(LipState, 'robot/lip_state', 10)
        trk_pub = io.create_publisher(PedestrianTrackArray, 'perception/pedestrian_tracks', 10)
        executor = rclpy.executors.SingleThreadedExecutor(context=context)
        executor.add_node(node)
        executor.add_node(io)
        tracks = PedestrianTrackArray(step_duration=0.4, sensory_radius=4.0)
        tracks.header.frame_id = 'world'
        tracks.header.stamp.sec = 7
        for tid, y in ((1, 1.0), (2, 2.0)):
            t = PedestrianTrack(id=tid, history=[Point(x=0.4 * k, y=y) for k in range(8)],
                                history_valid=[True] * 8)
            tracks.tracks.append(t)
        tracks.tracks.append(PedestrianTrack(id=3, history=[Point(x=float('nan'))] * 8,
                                             history_valid=[True] * 8))
        deadline = time.monotonic() + 20
        while not got and time.monotonic() < deadline:
            lip_pub.publish(LipState(x=2.8, y=0.0))
            trk_pub.publish(tracks)
            for _ in range(5):
                executor.spin_once(timeout_sec=0.05)
        assert got, 'no PedestrianPredictionArray received'
        msg = got[0]
        assert msg.header.stamp.sec == 7 and msg.header.frame_id == 'world'
        assert [p.agent_id for p in msg.predictions] == [1, 2]
        assert len(msg.predictions[0].zonotopes) == 7
        # PPN's 4 generators and the online calibration's octagon (0: no misses yet)
        gens = np.asarray(msg.predictions[0].zonotopes[0].generators)
        assert len(gens) == 16 and np.all(gens[8:] == 0.0)
        assert not msg.ego_next_step_valid
        centers = np.array([z.center for z in msg.predictions[0].zonotopes])
        assert np.all(np.isfinite(centers))
        # conditioning: the previous plan's step for the step that starts now
        node._plan = FootstepPlan(first_step_index=4, com_waypoints=[
            Point(x=0.0), Point(x=0.2), Point(x=0.5, y=0.1)])
        step, valid, index = node._ego_next(LipState(step_index=5))
        np.testing.assert_allclose(step, [0.3, 0.1])
        assert valid and index == 5
        assert not node._ego_next(LipState(step_index=9))[1]   # the plan is too old
        executor.shutdown()
        node.destroy_node()
        io.destroy_node()
    finally:
        rclpy.shutdown(context=context)


def _stamped(msg, t: float):
    msg.header.stamp.sec, msg.header.stamp.nanosec = int(t), round((t % 1) * 1e9)
    msg.header.frame_id = 'world'
    return msg


def test_a_snapshot_waits_for_its_touchdowns_lipstate_and_previous_plan(weights) -> None:
    """Issue 14, item 6: with input_wait the prediction of the snapshot of touchdown q
    waits for q's LipState and the plan made at touchdown q - 1 and conditions on that
    plan, not on whatever plan came last; after input_wait it goes on with what it has."""
    from szn_planner.prediction_node import PredictionNode
    context = rclpy.Context()
    rclpy.init(context=context)
    try:
        node = PredictionNode(context=context, parameter_overrides=[
            Parameter('weights', value=str(weights)), Parameter('input_wait', value=1.0)])
        io = rclpy.create_node('prediction_wait_io', context=context)
        got = []
        io.create_subscription(PedestrianPredictionArray, 'prediction/pedestrians',
                               got.append, 10)
        reliable = rclpy.qos.QoSProfile(depth=10,
                                        reliability=rclpy.qos.ReliabilityPolicy.RELIABLE)
        lip_pub = io.create_publisher(LipState, 'robot/lip_state', reliable)
        plan_pub = io.create_publisher(FootstepPlan, 'planner/footstep_plan', reliable)
        trk_pub = io.create_publisher(PedestrianTrackArray, 'perception/pedestrian_tracks',
                                      reliable)
        executor = rclpy.executors.SingleThreadedExecutor(context=context)
        executor.add_node(node)
        executor.add_node(io)

        def spin(seconds: float) -> None:
            end = time.monotonic() + seconds
            while time.monotonic() < end:
                executor.spin_once(timeout_sec=0.02)

        deadline = time.monotonic() + 10
        while not (lip_pub.get_subscription_count() and plan_pub.get_subscription_count()
                   and trk_pub.get_subscription_count()) and time.monotonic() < deadline:
            spin(0.05)
        tracks = _stamped(PedestrianTrackArray(step_duration=0.4, sensory_radius=4.0), 7.0)
        tracks.tracks.append(PedestrianTrack(
            id=1, history=[Point(x=0.4 * k, y=1.0) for k in range(8)],
            history_valid=[True] * 8))
        # an old plan (made at touchdown 0, for steps 1..) is there; touchdown 1 is known
        plan_pub.publish(_stamped(FootstepPlan(first_step_index=1, com_waypoints=[
            Point(x=0.0), Point(x=0.1), Point(x=0.3), Point(x=0.6)]), 6.2))
        lip_pub.publish(_stamped(LipState(x=0.1, step_index=1), 6.6))
        trk_pub.publish(tracks)                      # touchdown 2's snapshot, before its LipState
        spin(0.3)
        assert not got, 'predicted without the touchdown\'s LipState'
        lip_pub.publish(_stamped(LipState(x=0.3, step_index=2), 7.0))
        spin(0.3)
        assert not got, 'predicted without the plan of the touchdown before'
        plan_pub.publish(_stamped(FootstepPlan(first_step_index=2, com_waypoints=[
            Point(x=0.3), Point(x=0.5, y=0.05), Point(x=0.7)]), 6.6))
        spin(0.3)
        assert len(got) == 1
        assert got[0].ego_next_step_valid and got[0].conditioned_step_index == 2
        np.testing.assert_allclose(got[0].ego_next_step, [0.2, 0.05])  # old plan: (0.2, 0)
        # touchdown 3: the plan of touchdown 2 never comes; after 1 s it predicts anyway
        lip_pub.publish(_stamped(LipState(x=0.5, step_index=3), 7.4))
        trk_pub.publish(_stamped(tracks, 7.4))
        start = time.monotonic()
        while len(got) < 2 and time.monotonic() - start < 3.0:
            spin(0.02)
        assert len(got) == 2 and 0.9 <= time.monotonic() - start < 2.0
        executor.shutdown()
        node.destroy_node()
        io.destroy_node()
    finally:
        rclpy.shutdown(context=context)

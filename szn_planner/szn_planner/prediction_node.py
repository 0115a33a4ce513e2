"""szn_prediction: PPN reachable sets of the tracked pedestrians, once per walking step.

Subscribes the tracker's PedestrianTrackArray, the ego LipState (its position) and the
planner's FootstepPlan (its next CoM step conditions PPN through E_next, paper
Sec. VI-A); publishes a PedestrianPredictionArray for every track snapshot, and a
MarkerArray of the zonotope outlines for RViz / Foxglove. The live parameters (sensory
radius, how many to predict, z mode, history needed, markers) change at the next snapshot.

The inputs of a prediction are keyed by stamps, not "whatever came last": the ego of a
snapshot taken at a touchdown is that touchdown's LipState (the tracker stamps the
snapshot with it) and E_next comes from the plan made at the touchdown before it (the
plan's stamp); other snapshots (the tracker's timer) take the newest of each. With
``input_wait`` > 0 (lockstep simulations) a snapshot also waits, at most that long on the
steady clock, until both have arrived: the topics come from three nodes, and at the
start of a run, while DDS discovery is still matching them, either may be seconds late;
in lockstep the world waits meanwhile, so two runs see the same inputs.
"""
from __future__ import annotations

import time

import numpy as np
from geometry_msgs.msg import Point
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker, MarkerArray

from szn_msgs.msg import FootstepPlan, LipState, PedestrianPredictionArray, \
    PedestrianTrackArray, Zonotope, ZonotopeSequence
from szn_util import interfaces as ifc
from szn_util.interfaces import publisher, subscription
from szn_util.node_main import spin_node
from szn_util.node_parameters import NodeParameters
from szn_util.stamps import to_ns, to_seconds

from .networks.shipped import resolve
from .pipeline import load_predictor, PREDICTION_PARAMETERS, predictor_settings, \
    reconfigure_predictor
from .prediction import TrackInput
from .zonotope_vertices import vertices


class PredictionNode(Node):
    """Thin ROS wrapper around :class:`PedestrianPredictor`."""

    def __init__(self, **kwargs) -> None:
        super().__init__('szn_prediction', **kwargs)
        self.params = NodeParameters(self, PREDICTION_PARAMETERS, predictor_settings)
        values = self.params.values
        self.predictor = load_predictor(values)
        self.frame_id = values['frame_id']
        self.input_wait = values['input_wait']
        self._plans: dict[int, FootstepPlan] = {}   # recent plans by stamp [ns]
        self._queue: list[tuple[PedestrianTrackArray, float]] = []   # (snapshot, steady)
        self._lip: LipState | None = None
        self._lips: dict[int, LipState] = {}       # recent touchdowns by stamp [ns]
        self._plan: FootstepPlan | None = None
        self.pub = publisher(self, ifc.PEDESTRIAN_PREDICTIONS)
        self.marker_pub = publisher(self, ifc.PEDESTRIAN_ZONOTOPE_MARKERS)
        subscription(self, ifc.LIP_STATE, self._on_lip)
        subscription(self, ifc.FOOTSTEP_PLAN, self._on_plan)
        subscription(self, ifc.PEDESTRIAN_TRACKS, self._on_tracks)
        if self.input_wait > 0:
            self.create_timer(min(0.05, self.input_wait), self._drain,
                              clock=Clock(clock_type=ClockType.STEADY_TIME))
        self.get_logger().info(f'PPN from {resolve(values["weights"] or "ppn")}, radius '
                               f'{self.predictor.sensory_radius} m')

    @property
    def publish_markers(self) -> bool:
        return self.params['publish_markers']

    def _on_lip(self, msg: LipState) -> None:
        if np.isfinite(msg.x) and np.isfinite(msg.y):
            self._lip = msg
            self._lips[to_ns(msg.header.stamp)] = msg
            while len(self._lips) > 8:
                self._lips.pop(min(self._lips))
            self._drain()
        else:
            self.get_logger().warn('ignoring a LipState with a non-finite position',
                                   throttle_duration_sec=5.0)

    def _on_plan(self, msg: FootstepPlan) -> None:
        self._plan = msg
        self._plans[to_ns(msg.header.stamp)] = msg
        while len(self._plans) > 8:
            self._plans.pop(min(self._plans))
        self._drain()

    def _previous_touchdown(self, stamp: int) -> int | None:
        """The stamp of the newest touchdown before ``stamp`` [ns] (None: none known)."""
        return max((k for k in self._lips if k < stamp), default=None)

    def _inputs_in(self, msg: PedestrianTrackArray) -> bool:
        """Whether the LipState of ``msg``'s touchdown and the plan made at the touchdown
        before it have arrived."""
        stamp = to_ns(msg.header.stamp)
        if stamp not in self._lips:
            return False
        previous = self._previous_touchdown(stamp)
        return previous is None or previous in self._plans

    def _drain(self) -> None:
        """Predict the queued snapshots whose inputs are in (or waited for), in order."""
        now = time.monotonic()
        while self._queue:
            msg, received = self._queue[0]
            if not self._inputs_in(msg) and now - received < self.input_wait:
                return
            self._queue.pop(0)
            self._predict(msg)

    def _ego_next(self, lip: LipState) -> tuple[np.ndarray, bool, int]:
        """The previous plan's step for the step starting at ``lip`` (decoupled SZN-MPC):
        the plan made at touchdown q holds waypoints q..q+N; at touchdown q+1 the next step
        is waypoint q+2 minus waypoint q+1."""
        previous = self._previous_touchdown(to_ns(lip.header.stamp))
        plan = self._plans.get(previous, self._plan)
        if plan is not None and lip is not None:
            i = lip.step_index - plan.first_step_index
            if 0 <= i < len(plan.com_waypoints) - 1:
                a, b = plan.com_waypoints[i], plan.com_waypoints[i + 1]
                step = np.array([b.x - a.x, b.y - a.y])
                if np.all(np.isfinite(step)):
                    return step, True, lip.step_index
        return np.zeros(2), False, 0

    def _on_tracks(self, msg: PedestrianTrackArray) -> None:
        self._queue.append((msg, time.monotonic()))
        self._drain()

    def _predict(self, msg: PedestrianTrackArray) -> None:
        change = self.params.take()             # live changes, applied before this step
        if change is not None:
            reconfigure_predictor(self.predictor, change.built)
        if self._lip is None:
            self.get_logger().warn('no LipState yet: cannot place the ego, not predicting',
                                   throttle_duration_sec=5.0)
            return
        lip = self._lips.get(to_ns(msg.header.stamp), self._lip)
        ego = np.array([lip.x, lip.y])
        ego_next, next_valid, step_index = self._ego_next(lip)
        tracks = [TrackInput(t.id, np.array([[q.x, q.y] for q in t.history]).reshape(-1, 2),
                             np.array(t.history_valid, dtype=bool)) for t in msg.tracks]
        stamp = msg.header.stamp
        result = self.predictor.predict(ego, ego_next, tracks,
                                        time=to_seconds(stamp))
        if result.skipped:
            self.get_logger().warn(
                'skipped tracks: ' + ', '.join(f'{k} ({v})' for k, v in
                                               sorted(result.skipped.items())),
                throttle_duration_sec=5.0)
        out = PedestrianPredictionArray()
        out.header.stamp = msg.header.stamp
        out.header.frame_id = self.frame_id
        out.tracks_stamp = msg.header.stamp
        out.latest_detection_stamp = msg.latest_detection_stamp
        out.dropped_detections = msg.dropped_detections
        out.nearest_dropped_distance = msg.nearest_dropped_distance
        out.conditioned_step_index = step_index
        out.ego_next_step = ego_next.tolist()
        out.ego_next_step_valid = next_valid
        for pred in result.predictions:
            seq = ZonotopeSequence(agent_id=pred.track_id, step_duration=msg.step_duration or 0.4)
            seq.header = out.header
            seq.zonotopes = [Zonotope(center=c.tolist(), generators=g.T.reshape(-1).tolist())
                             for c, g in zip(pred.centers, pred.generators)]
            out.predictions.append(seq)
        self.pub.publish(out)
        if self.publish_markers and self.marker_pub.get_subscription_count():
            self.marker_pub.publish(self._markers(out, result.predictions))

    def _markers(self, out: PedestrianPredictionArray, predictions) -> MarkerArray:
        markers = MarkerArray(markers=[Marker(action=Marker.DELETEALL)])
        for pred in predictions:
            for i, (c, g) in enumerate(zip(pred.centers, pred.generators)):
                m = Marker(header=out.header, ns='pedestrian_zonotopes', type=Marker.LINE_STRIP,
                           id=int(pred.track_id) * 10 + i, action=Marker.ADD)
                m.scale.x = 0.02
                m.color = ColorRGBA(r=0.1, g=0.7, b=0.2, a=1.0 - 0.1 * i)
                m.pose.orientation.w = 1.0
                ring = vertices(c, g)
                m.points = [Point(x=float(x), y=float(y)) for x, y in np.vstack([ring, ring[:1]])]
                markers.markers.append(m)
        return markers


def main(args=None) -> None:
    spin_node(PredictionNode, 'szn_prediction', args)

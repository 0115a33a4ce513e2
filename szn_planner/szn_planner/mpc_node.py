"""szn_mpc: the step planner node (decoupled / coupled SZN-MPC or DCBF-MPC).

The step is the clock: each touchdown's LipState is followed by the tracker's snapshot
and PPN's prediction; the node solves when the prediction for the newest touchdown
arrives (or, after ``prediction_timeout``, without a fresh one: a stop step unless
``require_prediction`` is false) and publishes one StepCommand for the step that started
at that touchdown, the FootstepPlan, the ego's social zonotopes, a PlannerStatus and
markers. Commands are never NaN: a failed solve sends the planner core's fallback.
"""
from __future__ import annotations


import numpy as np
from builtin_interfaces.msg import Duration
from geometry_msgs.msg import Point, PoseStamped
from rcl_interfaces.msg import ParameterDescriptor
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker, MarkerArray

from szn_cli.node_main import spin_node
from szn_msgs.msg import Footstep, FootstepPlan, LipState, PedestrianPredictionArray, \
    PedestrianTrackArray, PlannerStatus, StepCommand, Zonotope, ZonotopeSequence

from .lip import foot_positions
from .mpc.scene import EgoState, Pedestrians, Plan
from .pipeline import load_planner, MPC_PARAMETERS, step_loop
from .step_loop import Command, Touchdown
from .networks import szn
from .threads import one_blas_thread
from .zonotope_vertices import vertices

RELIABLE = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)
COMMAND = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE)
GOAL = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                  durability=DurabilityPolicy.TRANSIENT_LOCAL)


def _stamp_ns(stamp) -> int:
    return stamp.sec * 1_000_000_000 + stamp.nanosec


class MpcNode(Node):
    """Thin ROS wrapper around :class:`szn_planner.mpc.planner.StepPlanner`."""

    def __init__(self, **kwargs) -> None:
        super().__init__('szn_mpc', **kwargs)
        values = {prm.name: self._declare(prm.name, prm.default, prm.description)
                  for prm in MPC_PARAMETERS}
        mode = values['mode']
        self.step_width = values['step_width']
        self.prediction_timeout = values['prediction_timeout']
        self.require_prediction = values['require_prediction']
        self.frame_id = values['frame_id']
        # the robot profile, the weights and the GP are read here: a bad file is one
        # FATAL line (ValueError) from spin_node
        self.planner = load_planner(values)
        self.loop = step_loop(self.planner, values)
        cfg = self.planner.cfg
        self._lip: LipState | None = None
        self._prediction: PedestrianPredictionArray | None = None
        self._tracks: dict[int, PedestrianTrackArray] = {}
        self._solved_for: int | None = None       # stamp [ns] of the touchdown last solved
        self.pub_cmd = self.create_publisher(StepCommand, 'planner/step_command', COMMAND)
        self.pub_plan = self.create_publisher(FootstepPlan, 'planner/footstep_plan', RELIABLE)
        self.pub_social = self.create_publisher(ZonotopeSequence, 'planner/social_zonotopes',
                                                RELIABLE)
        self.pub_status = self.create_publisher(PlannerStatus, 'planner/status', RELIABLE)
        self.pub_markers = self.create_publisher(MarkerArray, 'visualization/planner', RELIABLE)
        self.create_subscription(PoseStamped, 'goal_pose', self._on_goal, GOAL)
        self.create_subscription(LipState, 'robot/lip_state', self._on_lip, RELIABLE)
        self.create_subscription(PedestrianPredictionArray, 'prediction/pedestrians',
                                 self._on_prediction, RELIABLE)
        if mode == 'coupled':
            self.create_subscription(PedestrianTrackArray, 'perception/pedestrian_tracks',
                                     self._on_tracks, RELIABLE)
        self._timer = None
        lip = cfg.lip
        self.get_logger().info(
            f"{mode} planner, N = {cfg.horizon}, budget {cfg.time_budget} s, robot "
            f"{values['robot']!r}: v {lip.v_bounds[0]:g}..{lip.v_bounds[1]:g} m/s, step "
            f"{lip.dx_bounds[1]:g} m, side step "
            f"{lip.lateral_step_bound if lip.lateral else 0:g} m")

    def _declare(self, name: str, default, description: str):
        return self.declare_parameter(
            name, default, ParameterDescriptor(description=description)).value

    # -- inputs ------------------------------------------------------------------------
    def _on_goal(self, msg: PoseStamped) -> None:
        goal = np.array([msg.pose.position.x, msg.pose.position.y])
        if not np.all(np.isfinite(goal)):
            self.get_logger().warn('ignoring a non-finite goal', throttle_duration_sec=5.0)
            return
        if msg.header.frame_id and msg.header.frame_id != self.frame_id:
            self.get_logger().warn(f'goal in frame {msg.header.frame_id!r}, expected '
                                   f'{self.frame_id!r}: ignored', throttle_duration_sec=5.0)
            return
        self.loop.set_goal(goal)
        self.get_logger().info(f'goal ({goal[0]:.2f}, {goal[1]:.2f})')

    def _on_lip(self, msg: LipState) -> None:
        self._lip = msg
        if self._timer is not None:
            self._timer.cancel()
            self.destroy_timer(self._timer)
        # solve when this touchdown's prediction arrives, or after the timeout
        self._timer = self.create_timer(self.prediction_timeout, self._on_timeout)
        pred = self._prediction
        if pred is not None and _stamp_ns(pred.header.stamp) >= _stamp_ns(msg.header.stamp):
            self._solve(pred)

    def _on_tracks(self, msg: PedestrianTrackArray) -> None:
        self._tracks[_stamp_ns(msg.header.stamp)] = msg
        while len(self._tracks) > 4:
            self._tracks.pop(min(self._tracks))

    def _on_prediction(self, msg: PedestrianPredictionArray) -> None:
        self._prediction = msg
        lip = self._lip
        if lip is not None and _stamp_ns(msg.header.stamp) >= _stamp_ns(lip.header.stamp):
            self._solve(msg)

    def _on_timeout(self) -> None:
        if self._timer is not None:
            self._timer.cancel()
        if self._lip is None or self._solved_for == _stamp_ns(self._lip.header.stamp):
            return
        if self.require_prediction:
            self.get_logger().warn('no prediction for this touchdown: stop step',
                                   throttle_duration_sec=5.0)
            self._solve(None, invalid='no fresh pedestrian prediction')
        else:
            self._solve(None)

    # -- solve -------------------------------------------------------------------------
    def _pedestrians(self, msg: PedestrianPredictionArray | None) -> Pedestrians:
        """Message -> core input; raises ValueError on malformed zonotopes."""
        if msg is None or not msg.predictions:
            return Pedestrians.empty()
        hist_by_id: dict[int, np.ndarray] = {}
        tracks = self._tracks.get(_stamp_ns(msg.tracks_stamp))
        if tracks is not None:
            for t in tracks.tracks:
                h = np.array([[q.x, q.y] for q in t.history]).reshape(-1, 2)
                if len(h) >= 8:
                    hist_by_id[t.id] = h[-8:]
        ids, hist, centers, gens = [], [], [], []
        n_gen = None          # PPN's 4, or 8 after the prediction node's online calibration
        for seq in msg.predictions:
            if len(seq.zonotopes) < szn.N_ZONO:
                raise ValueError(f'pedestrian {seq.agent_id}: {len(seq.zonotopes)} zonotopes, '
                                 f'expected {szn.N_ZONO}')
            c = np.array([z.center for z in seq.zonotopes[:szn.N_ZONO]], dtype=float)
            g = [np.asarray(z.generators, dtype=float) for z in seq.zonotopes[:szn.N_ZONO]]
            n_gen = len(g[0]) // 2 if n_gen is None else n_gen
            if n_gen < szn.N_GEN or any(len(x) != 2 * n_gen for x in g):
                raise ValueError(f'pedestrian {seq.agent_id}: expected {n_gen} generators '
                                 f'(at least {szn.N_GEN}) in every zonotope of the message')
            ids.append(seq.agent_id)
            centers.append(c)
            gens.append(np.stack([x.reshape(n_gen, 2).T for x in g]))
            # without the track (decoupled, DCBF) the first center stands in for "now"
            hist.append(hist_by_id.get(seq.agent_id, np.repeat(c[:1], 8, axis=0)))
        centers = np.stack(centers)
        return Pedestrians(np.array(ids, np.int64), np.stack(hist), centers, np.stack(gens),
                           centers[:, -1].copy())

    def _solve(self, prediction: PedestrianPredictionArray | None, invalid: str = '') -> None:
        lip = self._lip
        stamp = _stamp_ns(lip.header.stamp)
        if self._solved_for == stamp:
            return
        self._solved_for = stamp
        if self._timer is not None:
            self._timer.cancel()
        td = Touchdown(EgoState(lip.x, lip.y, lip.sagittal_velocity, lip.heading,
                                lip.lateral_velocity), int(lip.step_index),
                       lip.stance_foot == LipState.STANCE_LEFT)
        peds = None
        if not invalid and self.loop.goal is not None:
            try:
                peds = self._pedestrians(prediction)
            except ValueError as err:
                invalid = str(err)
        result = self.loop.on_touchdown(td, peds, invalid)
        if result.plan.message:
            self.get_logger().warn(f'step {result.command.step_index}: {result.plan.message}',
                                   throttle_duration_sec=2.0)
        self._publish(lip, prediction, result.plan, result.command)

    # -- outputs -----------------------------------------------------------------------
    def _publish(self, lip: LipState, prediction, plan: Plan, command: Command) -> None:
        now = self.get_clock().now().to_msg()
        T = self.planner.cfg.lip.step_duration
        step_index = command.step_index
        stance = StepCommand.STANCE_LEFT if command.stance_left else StepCommand.STANCE_RIGHT
        cmd = StepCommand(step_index=step_index, sagittal_velocity=command.sagittal_velocity,
                          lateral_velocity=command.lateral_velocity,
                          heading_change=command.heading_change, step_duration=T,
                          step_width=self.step_width, stance_foot=stance,
                          lip_state_stamp=lip.header.stamp)
        cmd.header.stamp, cmd.header.frame_id = now, self.frame_id
        if prediction is not None:
            cmd.detection_stamp = prediction.latest_detection_stamp
        self.pub_cmd.publish(cmd)
        fp = self._footstep_plan(lip, plan, step_index, stance)
        self.pub_plan.publish(fp)
        social = ZonotopeSequence(agent_id=ZonotopeSequence.EGO_AGENT_ID, step_duration=T)
        social.header = fp.header
        social.zonotopes = [Zonotope(center=c.tolist(), generators=g.T.reshape(-1).tolist())
                            for c, g in zip(plan.social_centers, plan.social_generators)]
        self.pub_social.publish(social)
        st = PlannerStatus(step_index=step_index, mode=self.planner.cfg.mode,
                           status=plan.status, fallback=plan.fallback, message=plan.message,
                           solve_time=plan.solve_time, iterations=plan.iterations,
                           cost=plan.cost, cost_term_names=list(plan.cost_terms),
                           cost_term_values=[float(v) for v in plan.cost_terms.values()],
                           min_pedestrian_clearance=plan.min_clearance,
                           pedestrians_considered=plan.pedestrians_considered)
        st.header.stamp, st.header.frame_id = now, self.frame_id
        self.pub_status.publish(st)
        if self.pub_markers.get_subscription_count():   # drawing costs ~2 ms a step
            self.pub_markers.publish(self._markers(fp, social))

    def _footstep_plan(self, lip: LipState, plan: Plan, step_index: int,
                       stance: int) -> FootstepPlan:
        T = self.planner.cfg.lip.step_duration
        fp = FootstepPlan(first_step_index=step_index, step_duration=T)
        fp.header.stamp, fp.header.frame_id = lip.header.stamp, self.frame_id
        side = stance
        ahead = step_index - lip.step_index         # steps between the stamp and the plan
        feet = foot_positions(plan.states, plan.controls, self.step_width,
                              stance == Footstep.SIDE_LEFT)
        for q, (state, foot) in enumerate(zip(plan.states[:-1], feet)):
            th = state[3]
            pos = Point(x=float(foot[0]), y=float(foot[1]))
            t_s = (q + ahead) * T
            t = Duration(sec=int(t_s), nanosec=int(round((t_s % 1.0) * 1e9)))
            fp.footsteps.append(Footstep(step_index=step_index + q, position=pos,
                                         yaw=float(th), side=side, time_from_start=t))
            side = Footstep.SIDE_RIGHT if side == Footstep.SIDE_LEFT else Footstep.SIDE_LEFT
        fp.com_waypoints = [Point(x=float(s[0]), y=float(s[1])) for s in plan.states]
        fp.com_headings = [float(s[3]) for s in plan.states]
        fp.com_sagittal_velocities = [float(s[2]) for s in plan.states]
        return fp

    def _markers(self, fp: FootstepPlan, social: ZonotopeSequence) -> MarkerArray:
        out = MarkerArray(markers=[Marker(action=Marker.DELETEALL)])
        path = Marker(header=fp.header, ns='com_path', id=0, type=Marker.LINE_STRIP)
        path.scale.x = 0.03
        path.color = ColorRGBA(r=0.1, g=0.4, b=1.0, a=1.0)
        path.pose.orientation.w = 1.0
        path.points = list(fp.com_waypoints)
        feet = Marker(header=fp.header, ns='footsteps', id=1, type=Marker.CUBE_LIST)
        feet.scale.x, feet.scale.y, feet.scale.z = 0.235, 0.08, 0.02
        feet.color = ColorRGBA(r=0.1, g=0.1, b=0.1, a=0.8)
        feet.pose.orientation.w = 1.0
        feet.points = [f.position for f in fp.footsteps]
        out.markers += [path, feet]
        for i, z in enumerate(social.zonotopes):
            m = Marker(header=fp.header, ns='social_zonotopes', id=10 + i,
                       type=Marker.LINE_STRIP)
            m.scale.x = 0.02
            m.color = ColorRGBA(r=0.9, g=0.1, b=0.1, a=1.0 - 0.1 * i)
            m.pose.orientation.w = 1.0
            ring = vertices(np.asarray(z.center), np.asarray(z.generators).reshape(-1, 2).T)
            m.points = [Point(x=float(x), y=float(y)) for x, y in np.vstack([ring, ring[:1]])]
            out.markers.append(m)
        return out


def main(args=None) -> None:
    one_blas_thread()
    spin_node(MpcNode, 'szn_mpc', args)

"""szn_mpc: the step planner node (decoupled / coupled SZN-MPC or DCBF-MPC).

The step is the clock: each touchdown's LipState is followed by the tracker's snapshot
and PPN's prediction; the node solves each touchdown when its prediction and the track
snapshot it was made from have arrived (after ``prediction_timeout``: with the prediction
alone, or without a fresh one a stop step unless ``require_prediction`` is false) and
publishes exactly one StepCommand for the step
that started at it, the FootstepPlan, the ego's social zonotopes, a PlannerStatus and
markers; touchdowns are answered in order, and one answered after a newer touchdown
arrived says so (``late:`` in the status message). Commands are never NaN: a failed
solve sends the planner core's fallback.

The age of the newest detection behind each prediction (its ``latest_detection_stamp``
at the stamp of the touchdown it is solved for), the detections the tracker left out of
it and the tracker's ``/diagnostics`` go to the step loop, which slows or stops the robot
on stale perception (``PERCEPTION_STALE``). Goals that are not a physical place are refused
(``INVALID_INPUT``). Goals also come through the ``navigate_to_goal`` action
(szn_msgs/NavigateToGoal: feedback at each touchdown, cancel, preemption;
:mod:`.goal_server`); a goal on ``goal_pose`` preempts an action goal unless it names the
same place. After the low level reports a fall
(``robot/lowlevel_status``) no StepCommand is sent and ``ROBOT_FALLEN`` is published once
a step period until it walks again.

Each solve's budget is ``time_budget`` of the node's clock: wall time, or with
``use_sim_time`` simulated time at the pace of the last simulated step
(:mod:`szn_planner.mpc.budget`); a stop request ends a solve at its next SQP iteration.

Touchdowns and falls are taken only from the node ``lowlevel_node``, predictions only from
``prediction_node`` (and tracks from ``tracker_node``), each paired by its publisher's
GID (:mod:`szn_util.sourced`): another publisher on those topics is logged once, its
messages dropped, and named in every PlannerStatus message and in this node's
``/diagnostics`` entry (WARN) while it is in the graph.
"""
from __future__ import annotations

import math
from collections import deque

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import PoseStamped
from rclpy.node import Node
from rclpy.timer import Timer

from szn_msgs.msg import LipState, LowLevelStatus, PedestrianPredictionArray, \
    PedestrianTrackArray, PlannerStatus, StepCommand, Zonotope, ZonotopeSequence
from szn_util import interfaces as ifc
from szn_util.interfaces import publisher, subscription
from szn_util.node_main import spin_node
from szn_util.node_parameters import NodeParameters
from szn_util.parameters import by_name
from szn_util.sourced import sources_diagnostics, sources_note, SourcedSubscription
from szn_util.stamps import to_ns
from szn_util.stop import stop_requested

from .goal_server import GoalActionServer
from .lip import LipParams
from .mpc.budget import SolveBudgets
from .mpc.scene import EgoState, Plan
from .mpc_messages import footstep_plan, nearest_predictions, pedestrians_of, \
    latched_of, perception_report, touchdown_problem
from .pipeline import load_planner, loop_settings, LoopSettings, MPC_PARAMETERS, \
    reconfigure, robot_lip, step_loop
from .plan_markers import plan_markers
from .step_loop import Command, Touchdown
from .threads import one_blas_thread


class MpcNode(Node):
    """Thin ROS wrapper around :class:`szn_planner.mpc.planner.StepPlanner`."""

    def __init__(self, **kwargs) -> None:
        super().__init__('szn_mpc', **kwargs)
        self._robot_lips: dict[str, LipParams] = {}
        # every parameter from pipeline.MPC_PARAMETERS; building the loop settings
        # validates the start values (a bad robot file: one FATAL line from spin_node)
        # and each live change (refused with the reason)
        self.params = NodeParameters(self, MPC_PARAMETERS, self._settings)
        values = self.params.values
        mode = values['mode']
        self.frame_id = values['frame_id']
        self.planner = load_planner(values, self._robot_lip(values['robot']))
        self.loop = step_loop(self.planner, values)
        cfg = self.planner.cfg
        self._prediction: PedestrianPredictionArray | None = None
        self._tracks: dict[int, PedestrianTrackArray] = {}
        self._pending: dict[int, LipState] = {}   # touchdowns awaiting a solve, by stamp [ns]
        self._deadlines: dict[int, Timer] = {}       # their prediction timeouts
        self._early: dict[int, int] = {}          # timeouts that fired before stamp + timeout
        self._spent: list[Timer] = []             # cancelled timers, destroyed later
        self._answered: deque[int] = deque(maxlen=64)   # stamps of commanded touchdowns
        self._newest: LipState | None = None      # the newest touchdown received
        self.budgets = SolveBudgets(bool(self.get_parameter('use_sim_time').value),
                                    stop_requested)
        self._fallen: LowLevelStatus | None = None
        self._tracker_note = ''                   # the tracker's diagnostics when not OK
        self.pub_cmd = publisher(self, ifc.STEP_COMMAND)
        self.pub_plan = publisher(self, ifc.FOOTSTEP_PLAN)
        self.pub_social = publisher(self, ifc.SOCIAL_ZONOTOPES)
        self.pub_status = publisher(self, ifc.PLANNER_STATUS)
        self.pub_markers = publisher(self, ifc.PLANNER_MARKERS)
        # reliable volatile: matches the launcher's latched goal and plain volatile ones
        # (`ros2 topic pub`, RViz) alike, with no incompatible-QoS warning for either
        subscription(self, ifc.GOAL_POSE, self._on_goal)
        self._last_goal_msg: PoseStamped | None = None
        self.goal_action = GoalActionServer(
            self, self.loop, self.frame_id, by_name(MPC_PARAMETERS)['goal_tolerance'].range,
            self._refuse_goal)
        # touchdowns, predictions, tracks and falls from the trusted nodes only
        lowlevel = values['lowlevel_node']
        self.sources = [
            SourcedSubscription(self, ifc.LIP_STATE, self._on_lip, lowlevel),
            SourcedSubscription(self, ifc.PEDESTRIAN_PREDICTIONS, self._on_prediction,
                                values['prediction_node']),
            SourcedSubscription(self, ifc.LOWLEVEL_STATUS, self._on_lowlevel, lowlevel)]
        # the tracks' histories: PPN's input in the coupled mode, and in every mode the
        # positions now and the non-reactive sets of the braking branch
        self.sources.append(SourcedSubscription(
            self, ifc.PEDESTRIAN_TRACKS, self._on_tracks, values['tracker_node']))
        self.pub_diag = publisher(self, ifc.DIAGNOSTICS)
        subscription(self, ifc.DIAGNOSTICS, self._on_diagnostics)
        # after a fall no touchdowns come: the fallen status is repeated once a step
        self._fallen_timer = self.create_timer(cfg.lip.step_duration, self._publish_fallen,
                                               autostart=False)
        lip = cfg.lip
        clock = (f' of simulated time (at most {values["time_budget_wall_limit"]:g} s of '
                 'wall time)') if self.budgets.sim_time else ''
        self.get_logger().info(
            f"{mode} planner, N = {cfg.horizon}, budget {cfg.time_budget} s{clock}, robot "
            f"{values['robot']!r}: v {lip.v_bounds[0]:g}..{lip.v_bounds[1]:g} m/s, step "
            f"{lip.dx_bounds[1]:g} m, side step "
            f"{lip.lateral_peak_bounds[1]:g} m")

    def destroy_node(self) -> None:
        self.goal_action.destroy()       # Node.destroy_node leaves action servers alone
        super().destroy_node()

    def _robot_lip(self, robot: str) -> LipParams:
        if robot not in self._robot_lips:
            self._robot_lips[robot] = robot_lip(robot)
        return self._robot_lips[robot]

    def _settings(self, values: dict) -> LoopSettings:
        return loop_settings(values, self._robot_lip(values['robot']))

    def _apply_parameter_changes(self) -> None:
        """Live parameter changes accepted since the last solve, applied before this one."""
        change = self.params.take()
        if change is not None:
            reconfigure(self.loop, change.built)
            self.get_logger().info('applied: ' + ', '.join(
                f'{n} = {change.values[n]!r}' for n in sorted(change.names)))

    @property
    def prediction_timeout(self) -> float:
        return self.params['prediction_timeout']

    @property
    def require_prediction(self) -> bool:
        return self.params['require_prediction']

    @property
    def step_width(self) -> float:
        return self.params['step_width']

    # -- inputs ------------------------------------------------------------------------
    def _on_goal(self, msg: PoseStamped) -> None:
        if msg == self._last_goal_msg:     # the launcher's copy for a new subscription
            return
        self._last_goal_msg = msg
        goal = (msg.pose.position.x, msg.pose.position.y)
        if msg.header.frame_id and msg.header.frame_id != self.frame_id:
            self._refuse_goal(f'frame {msg.header.frame_id!r}, expected {self.frame_id!r}')
            return
        if self.goal_action.names_active_goal(*goal):      # a copy of the action goal
            return
        try:
            warning = self.loop.set_goal(goal)
        except ValueError as err:
            self._refuse_goal(str(err))
            return
        self.goal_action.preempt(f'a goal on goal_pose ({goal[0]:.2f}, {goal[1]:.2f})')
        if warning:
            self.get_logger().warn(warning)
        self.get_logger().info(f'goal ({goal[0]:.2f}, {goal[1]:.2f})')

    def _refuse_goal(self, reason: str) -> None:
        """Log and report a refused goal; the previous goal (if any) stays."""
        kept = self.loop.goal
        keep = 'no goal' if kept is None else f'keeping ({kept[0]:.2f}, {kept[1]:.2f})'
        message = f'goal refused: {reason}; {keep}'
        self.get_logger().error(message)
        self._publish_status(PlannerStatus.STATUS_INVALID_INPUT, message)

    def _on_lip(self, msg: LipState) -> None:
        self._apply_parameter_changes()           # a new prediction_timeout, say
        while self._spent:                        # timers cancelled in their callbacks
            self.destroy_timer(self._spent.pop())
        stamp = to_ns(msg.header.stamp)
        if self._fallen is not None or stamp in self._answered or stamp in self._pending:
            return
        problem = touchdown_problem(msg, self.get_clock().now().nanoseconds,
                                    self.params['max_stamp_lead'])
        if problem:               # not a touchdown to answer, nor the newest one
            message = f'touchdown of step {msg.step_index} refused: {problem}; no command sent'
            self.get_logger().error(message, throttle_duration_sec=2.0)
            self._publish_status(PlannerStatus.STATUS_INVALID_INPUT, message,
                                 int(msg.step_index))
            return
        if self._newest is None or stamp > to_ns(self._newest.header.stamp):
            self._newest = msg
            self.budgets.touchdown(stamp)      # the simulation's pace
        # each touchdown waits for its own prediction or its own timeout: a newer
        # touchdown does not cancel an older one's solve (one command per touchdown)
        self._pending[stamp] = msg
        self._deadlines[stamp] = self.create_timer(
            self.prediction_timeout, lambda: self._on_timeout(stamp))
        pred = self._prediction
        if pred is not None and to_ns(pred.header.stamp) >= stamp and self._tracks_in(pred):
            self._solve_through(stamp, pred)

    def _on_tracks(self, msg: PedestrianTrackArray) -> None:
        stamp = to_ns(msg.header.stamp)
        self._tracks[stamp] = msg
        while len(self._tracks) > 4:
            self._tracks.pop(min(self._tracks))
        pred = self._prediction
        if pred is not None and to_ns(pred.tracks_stamp) == stamp:
            self._solve_through(to_ns(pred.header.stamp), pred)   # it waited for these

    def _on_prediction(self, msg: PedestrianPredictionArray) -> None:
        self._prediction = msg
        if self._tracks_in(msg):
            self._solve_through(to_ns(msg.header.stamp), msg)

    def _tracks_in(self, prediction: PedestrianPredictionArray) -> bool:
        """Whether the track snapshot ``prediction`` was made from is here, or is not
        coming (no tracker heard yet, no snapshot named, or one older than those kept).

        The snapshot and the prediction come from two nodes, and either may arrive first.
        The tracks' histories hold where each person is at the touchdown (the braking
        branch's non-reactive sets start there; without them the prediction's first
        center stands in), so a prediction that came first waits for its tracks, at most
        until the touchdown's ``prediction_timeout``: two replays of one bag must see the
        same problem however the machine's load orders the messages."""
        stamp = to_ns(prediction.tracks_stamp)
        return not self._tracks or stamp == 0 or stamp in self._tracks or \
            stamp < min(self._tracks)

    def _on_timeout(self, stamp: int) -> None:
        early = self._early.get(stamp, 0)
        if stamp in self._pending and early < 4 and self.get_clock().now().nanoseconds < \
                stamp + round(self.prediction_timeout * 1e9):
            # the timer started when the touchdown was processed, on a node clock that may
            # still lag the touchdown's stamp (a /clock not yet processed); the timeout is
            # counted from the stamp, so that in lockstep it cannot run out before the
            # simulation has passed the instant the low level waits at. The periodic timer
            # fires again; a clock on another time base than the stamps still times out
            # after five periods
            self._early[stamp] = early + 1
            return
        self._early.pop(stamp, None)
        timer = self._deadlines.get(stamp)
        if timer is not None:
            timer.cancel()
        if stamp not in self._pending:
            return
        pred = self._prediction
        if pred is not None and to_ns(pred.header.stamp) >= stamp:
            self.get_logger().warn('the track snapshot of the prediction did not arrive: '
                                   'planning from the prediction alone',
                                   throttle_duration_sec=5.0)
            self._solve_through(stamp, pred)
            return
        if self.require_prediction:
            self.get_logger().warn('no prediction for this touchdown: stop step',
                                   throttle_duration_sec=5.0)
            self._solve_through(stamp, None, invalid='no fresh pedestrian prediction')
        else:
            self._solve_through(stamp, None)

    def _on_diagnostics(self, msg: DiagnosticArray) -> None:
        for st in msg.status:
            if st.name.startswith('pedestrian_tracker'):
                self._tracker_note = '' if st.level == DiagnosticStatus.OK else st.message

    def _on_lowlevel(self, msg: LowLevelStatus) -> None:
        if msg.state == LowLevelStatus.STATE_FALLEN:
            first = self._fallen is None
            self._fallen = msg
            if first:
                self.get_logger().error(f'robot fallen ({msg.message or "no detail"}): no '
                                        'step commands until it walks again')
                for stamp in list(self._pending):
                    self._drop(stamp)
                self.goal_action.on_fall(msg.message or 'no detail')
                self._fallen_timer.reset()
                self._publish_fallen()
        elif msg.state == LowLevelStatus.STATE_WALKING and self._fallen is not None:
            self.get_logger().info('robot walking again: planning resumes')
            self._fallen = None
            self._fallen_timer.cancel()

    def _publish_fallen(self) -> None:
        msg = self._fallen
        if msg is None:
            return
        self._publish_status(PlannerStatus.STATUS_ROBOT_FALLEN,
                             f'robot fallen: {msg.message or "no detail"}; no step commands',
                             int(msg.step_index))

    # -- solve -------------------------------------------------------------------------
    def _solve_through(self, stamp: int, prediction: PedestrianPredictionArray | None,
                       invalid: str = '') -> None:
        """Solve every pending touchdown stamped up to ``stamp`` [ns], oldest first."""
        for s in sorted(k for k in self._pending if k <= stamp):
            self._solve(s, prediction, invalid)

    def _drop(self, stamp: int) -> LipState:
        """Take a touchdown off the pending list and stop its timeout."""
        timer = self._deadlines.pop(stamp, None)
        self._early.pop(stamp, None)
        if timer is not None:
            timer.cancel()
            self._spent.append(timer)
        self._answered.append(stamp)
        return self._pending.pop(stamp)

    def _solve(self, stamp: int, prediction: PedestrianPredictionArray | None,
               invalid: str = '') -> None:
        self._apply_parameter_changes()
        lip = self._drop(stamp)
        stance = int(lip.stance_foot)
        if stance not in (LipState.STANCE_LEFT, LipState.STANCE_RIGHT):
            invalid = invalid or (f'LipState.stance_foot {stance} is neither STANCE_LEFT (0) '
                                  'nor STANCE_RIGHT (1)')
            stance = LipState.STANCE_LEFT
        td = Touchdown(EgoState(lip.x, lip.y, lip.sagittal_velocity, lip.heading,
                                lip.lateral_velocity), int(lip.step_index), stance,
                       latched_of(lip))
        peds, report, left_out = None, None, 0
        if not invalid and self.loop.goal is not None:
            try:
                kept = None
                if prediction is not None:
                    kept, left_out = nearest_predictions(
                        prediction, (lip.x, lip.y), self.params['max_predicted_pedestrians'])
                peds = pedestrians_of(prediction, self._tracks, kept)
            except ValueError as err:
                invalid = str(err)
            if prediction is not None:
                report = perception_report(prediction, stamp, self._tracker_note)
        budget = self.budgets.budget(self.planner.cfg.time_budget,
                                     self.params['time_budget_wall_limit'])
        result = self.loop.on_touchdown(td, peds, invalid, report, budget)
        if left_out and peds is not None:
            note = (f'{left_out} of {len(prediction.predictions)} predicted pedestrians left '
                    f'out (the nearest {len(peds)} planned around: max_predicted_pedestrians)')
            result.plan.message = f'{result.plan.message}; {note}' if result.plan.message \
                else note
        newest = self._newest
        if to_ns(newest.header.stamp) > stamp:
            # the low level latches the newest command at a touchdown: this one arrives
            # after the next touchdown, and that touchdown still gets its own command
            late = f'late: solved after the touchdown of step {newest.step_index}'
            result.plan.message = f'{result.plan.message}; {late}' if result.plan.message \
                else late
        if result.plan.message:
            self.get_logger().warn(f'step {result.command.step_index}: {result.plan.message}',
                                   throttle_duration_sec=2.0)
        self._publish(lip, prediction, result.plan, result.command)
        self.goal_action.on_touchdown(lip, None if peds is None else peds.history[:, -1],
                                      result.plan.status, result.plan.message,
                                      result.command.step_index)

    # -- outputs -----------------------------------------------------------------------
    def _publish_status(self, status: int, message: str, step_index: int | None = None
                        ) -> None:
        """A PlannerStatus without a solve (a refused goal, a fall): no command sent."""
        if step_index is None:
            step_index = int(self._newest.step_index) if self._newest is not None else 0
        st = PlannerStatus(step_index=step_index, mode=self.planner.cfg.mode, status=status,
                           fallback=PlannerStatus.FALLBACK_STOP, message=message,
                           min_pedestrian_clearance=math.inf)
        st.header.stamp, st.header.frame_id = self.get_clock().now().to_msg(), self.frame_id
        self._send_status(st)

    def _send_status(self, st: PlannerStatus) -> None:
        """Publish ``st`` with the note on foreign publishers of the inputs, and the same
        note as this node's ``/diagnostics`` entry (WARN while there is one)."""
        note = sources_note(self.sources)
        if note:
            st.message = f'{st.message}; {note}' if st.message else note
        self.pub_status.publish(st)
        self.pub_diag.publish(sources_diagnostics(f'{self.get_name()}: input sources',
                                                  note, st.header.stamp))

    def _publish(self, lip: LipState, prediction, plan: Plan, command: Command) -> None:
        now = self.get_clock().now().to_msg()
        T = self.planner.cfg.lip.step_duration
        step_index = command.step_index
        cmd = StepCommand(step_index=step_index, sagittal_velocity=command.sagittal_velocity,
                          lateral_velocity=command.lateral_velocity,
                          heading_change=command.heading_change, step_duration=T,
                          step_width=self.step_width, stance_foot=command.stance,
                          lip_state_stamp=lip.header.stamp,
                          braking_sagittal_velocity=[b[0] for b in command.braking],
                          braking_lateral_velocity=[b[1] for b in command.braking],
                          braking_heading_change=[b[2] for b in command.braking])
        cmd.header.stamp, cmd.header.frame_id = now, self.frame_id
        if prediction is not None:
            cmd.detection_stamp = prediction.latest_detection_stamp
        self.pub_cmd.publish(cmd)
        fp = footstep_plan(lip, plan, step_index, command.stance, self.step_width,
                           self.planner.cfg.lip.step_duration, self.frame_id)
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
        self._send_status(st)
        if self.pub_markers.get_subscription_count():   # drawing costs ~2 ms a step
            self.pub_markers.publish(plan_markers(fp, social))


def main(args=None) -> None:
    one_blas_thread()
    spin_node(MpcNode, 'szn_mpc', args, awaits=True)    # the goal action's execute

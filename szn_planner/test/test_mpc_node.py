"""The szn_mpc node: one StepCommand per touchdown, plan, status; stop steps on bad input.

The node runs on simulated time from a /clock the test publishes, so that detection ages
and the prediction timeout are exact functions of the test's stamps."""
import math
import time

import numpy as np
import pytest
import rclpy
from geometry_msgs.msg import Point, PoseStamped
from rclpy.parameter import Parameter
from rosgraph_msgs.msg import Clock

from szn_msgs.msg import FootstepPlan, LipState, LowLevelStatus, PedestrianPredictionArray, \
    PedestrianTrack, PedestrianTrackArray, PlannerStatus, StepCommand, Zonotope, \
    ZonotopeSequence
from szn_planner.geometry.zonotope import disc_generators
from szn_planner.lip import clip_step, foot_for_velocity, step as lip_step
from szn_planner import perception_health
from szn_planner.mpc import scene
from szn_planner.plan_markers import plan_markers


def test_status_constants_match_the_message() -> None:
    for module in (scene, perception_health):
        for name in dir(module):
            if name.startswith(('STATUS_', 'FALLBACK_')):
                assert getattr(PlannerStatus, name) == getattr(module, name), name


def _prediction(stamp_sec: int, peds, inflation: float = -1.0,
                detected: int | None = None) -> PedestrianPredictionArray:
    """Boxes of 0.3 m; with an ``inflation`` >= 0 also the octagon the prediction node's
    online calibration appends (8 generators). The newest detection 10 ms before the
    touchdown, or before ``detected`` [s]."""
    msg = PedestrianPredictionArray()
    msg.header.stamp.sec = msg.tracks_stamp.sec = stamp_sec
    msg.latest_detection_stamp.sec = (stamp_sec if detected is None else detected) - 1
    msg.latest_detection_stamp.nanosec = 990_000_000
    msg.header.frame_id = 'world'
    for pid, (x, y) in peds:
        seq = ZonotopeSequence(agent_id=pid, step_duration=0.4)
        gens = [0.3, 0.0, 0.0, 0.3, 0.0, 0.0, 0.0, 0.0]
        if inflation >= 0:
            gens += disc_generators(inflation).T.reshape(-1).tolist()
        seq.zonotopes = [Zonotope(center=[x, y], generators=gens) for _ in range(7)]
        msg.predictions.append(seq)
    return msg


class Graph:
    """The node plus a test node that plays low level, prediction, user and /clock."""

    def __init__(self, context, mode='decoupled', **params):
        from szn_planner.mpc_node import MpcNode
        # the test node plays the low level, the prediction and the tracker
        sources = {f'{n}_node': 'mpc_test_io' for n in ('lowlevel', 'prediction', 'tracker')}
        params = {'mode': mode, 'robot': 'paper', 'time_budget': 10.0, 'use_sim_time': True,
                  **sources, **params}
        self.node = MpcNode(context=context, parameter_overrides=[
            Parameter(k, value=v) for k, v in params.items()])
        self.io = rclpy.create_node('mpc_test_io', context=context)
        self.clock_pub = self.io.create_publisher(Clock, '/clock', 10)
        self._clock = (0.0, time.monotonic())     # (sim time, wall time then)
        self.cmds, self.plans, self.status = [], [], []
        self.io.create_subscription(StepCommand, 'planner/step_command', self.cmds.append, 10)
        self.io.create_subscription(FootstepPlan, 'planner/footstep_plan', self.plans.append,
                                    10)
        self.io.create_subscription(PlannerStatus, 'planner/status', self.status.append, 10)
        self.lip = self.io.create_publisher(LipState, 'robot/lip_state', 10)
        self.pred = self.io.create_publisher(PedestrianPredictionArray,
                                             'prediction/pedestrians', 10)
        self.tracks = self.io.create_publisher(PedestrianTrackArray,
                                               'perception/pedestrian_tracks', 10)
        from szn_util.interfaces import LATCHED    # as the launcher publishes it
        self.goal = self.io.create_publisher(PoseStamped, 'goal_pose', LATCHED)
        self.executor = rclpy.executors.SingleThreadedExecutor(context=context)
        self.executor.add_node(self.node)
        self.executor.add_node(self.io)

    def set_clock(self, sec: float, running: bool = True) -> None:
        """Simulated time is ``sec`` now and runs on with the wall clock (or stands)."""
        self._clock = (sec, time.monotonic() if running else math.inf)
        assert self.spin_until(lambda: self.node.get_clock().now().nanoseconds >= sec * 1e9)

    def _tick(self) -> None:
        t = self._clock[0] + max(0.0, time.monotonic() - self._clock[1])
        msg = Clock()
        msg.clock.sec, msg.clock.nanosec = int(t), int((t % 1.0) * 1e9)
        self.clock_pub.publish(msg)

    def spin_until(self, cond, timeout=30.0):
        deadline = time.monotonic() + timeout
        while not cond() and time.monotonic() < deadline:
            self._tick()
            self.executor.spin_once(timeout_sec=0.02)
        return cond()

    def spin_for(self, seconds: float) -> None:
        self.spin_until(lambda: False, seconds)

    def close(self):
        self.executor.shutdown()
        self.node.destroy_node()
        self.io.destroy_node()


def _touchdown(sec, x=0.0, y=0.0, v=0.3, heading=0.0, index=0) -> LipState:
    msg = LipState(x=x, y=y, sagittal_velocity=v, heading=heading, step_index=index,
                   stance_foot=LipState.STANCE_LEFT)
    msg.header.stamp.sec, msg.header.frame_id = sec, 'world'
    return msg


def test_node_plans_around_a_pedestrian(context) -> None:
    g = Graph(context)
    try:
        goal = PoseStamped()
        goal.header.frame_id = 'world'
        goal.pose.position.x, goal.pose.position.y = 6.0, 0.0
        g.goal.publish(goal)
        g.spin_until(lambda: g.node.loop.goal is not None, 5.0)
        g.set_clock(3.0)
        g.lip.publish(_touchdown(3, index=5))
        g.pred.publish(_prediction(3, [(11, (1.0, 0.05))]))
        assert g.spin_until(lambda: g.cmds and g.plans and g.status), 'no planner output'
        cmd, plan, st = g.cmds[0], g.plans[0], g.status[0]
        assert st.status == PlannerStatus.STATUS_OK, st.message
        assert st.mode == 'decoupled' and st.pedestrians_considered == 1
        # delay compensation: the low level latches this command at the next touchdown,
        # so it is for step 6, planned from the LIP prediction of the state there (no
        # command was sent for step 5: the low level steps in place)
        assert cmd.step_index == 6 and cmd.lip_state_stamp.sec == 3
        assert cmd.stance_foot == StepCommand.STANCE_RIGHT
        lp = g.node.planner.cfg.lip
        u = clip_step(lp, np.array([foot_for_velocity(lp, 0.3, 0.0), 0.0, 0.0]), 0.3)
        x1 = lip_step(lp, (0.0, 0.0, 0.3, 0.0, 0.0), u)
        assert plan.first_step_index == 6
        assert plan.com_waypoints[0].x == pytest.approx(x1[0])
        assert plan.com_sagittal_velocities[0] == pytest.approx(x1[2])
        assert (cmd.detection_stamp.sec, cmd.detection_stamp.nanosec) == (2, 990_000_000)
        assert cmd.header.frame_id == 'world'
        assert math.isfinite(cmd.sagittal_velocity) and -0.1 <= cmd.sagittal_velocity <= 1.0
        assert abs(cmd.heading_change) <= math.radians(15) + 1e-9
        # the braking branch after the commanded step: down to rest by the envelope's speed
        # change per step (the planner's own bounds), no turn, arrays of one length
        brake = list(cmd.braking_sagittal_velocity)
        assert len(brake) == len(cmd.braking_lateral_velocity) \
            == len(cmd.braking_heading_change)
        assert (len(brake) > 0) == (abs(cmd.sagittal_velocity) > 1e-6)
        assert brake == [] or abs(brake[-1]) < 1e-6
        steps = np.diff([cmd.sagittal_velocity] + brake)
        assert np.all(np.abs(steps) <= lp.velocity_change_bound + 1e-9)
        assert list(cmd.braking_heading_change) == [0.0] * len(brake)
        assert len(plan.com_waypoints) == 5 and len(plan.footsteps) == 4
        social = ZonotopeSequence(zonotopes=[Zonotope(center=[1.0, 0.0],
                                                      generators=[0.1, 0.0, 0.0, 0.1])])
        markers = plan_markers(plan, social).markers
        assert [m.ns for m in markers] == ['', 'com_path', 'footsteps', 'social_zonotopes']
        assert len(markers[1].points) == 5 and len(markers[2].points) == 4
        assert len(markers[3].points) == 5                  # a closed square
        assert [f.side for f in plan.footsteps] == [1, 0, 1, 0]
        assert plan.footsteps[0].time_from_start.nanosec == 400_000_000
        # the planned CoM stays out of the pedestrian's set (0.3 m box + personal space)
        pts = np.array([[p.x, p.y] for p in plan.com_waypoints[1:]])
        assert np.min(np.linalg.norm(pts - [1.0, 0.05], axis=1)) > 0.5
        assert st.min_pedestrian_clearance > 0.5
        # the next touchdown: planned from the command just sent
        g.set_clock(4.0)
        g.lip.publish(_touchdown(4, x=x1[0], v=x1[2], index=6))
        g.pred.publish(_prediction(4, [(11, (1.0, 0.05))], inflation=0.0))
        assert g.spin_until(lambda: len(g.plans) >= 2 and len(g.status) >= 2)
        assert g.status[1].status == PlannerStatus.STATUS_OK, g.status[1].message
        assert g.status[1].pedestrians_considered == 1
        u2 = clip_step(lp, np.array([foot_for_velocity(lp, x1[2], cmd.sagittal_velocity),
                                     cmd.heading_change, 0.0]), x1[2])
        x2 = lip_step(lp, (x1[0], 0.0, x1[2], 0.0, 0.0), u2)
        assert g.plans[1].first_step_index == 7 and g.cmds[1].step_index == 7
        assert g.plans[1].com_waypoints[0].x == pytest.approx(x2[0])
    finally:
        g.close()


def test_node_sends_stop_steps_without_goal_or_with_bad_input(context) -> None:
    g = Graph(context, mode='dcbf')
    try:
        g.set_clock(1.0)
        g.lip.publish(_touchdown(1, v=0.4))
        g.pred.publish(_prediction(1, []))
        assert g.spin_until(lambda: g.status), 'no status'
        assert g.status[0].status == PlannerStatus.STATUS_NO_GOAL
        assert g.status[0].fallback == PlannerStatus.FALLBACK_STOP
        assert g.cmds[0].sagittal_velocity < 0.4          # slowing down
        goal = PoseStamped()
        goal.header.frame_id = 'world'
        goal.pose.position.x = 5.0
        g.goal.publish(goal)
        g.spin_until(lambda: g.node.loop.goal is not None, 5.0)
        g.set_clock(2.0)
        g.lip.publish(_touchdown(2, x=float('nan'), index=1))
        g.pred.publish(_prediction(2, []))
        assert g.spin_until(lambda: len(g.status) >= 2)
        assert g.status[1].status == PlannerStatus.STATUS_INVALID_INPUT
        assert all(math.isfinite(c.sagittal_velocity) for c in g.cmds)
        # a touchdown whose prediction never comes: stop step after the timeout
        g.set_clock(3.0)
        g.lip.publish(_touchdown(3, index=2))
        assert g.spin_until(lambda: len(g.status) >= 3)
        assert g.status[2].status == PlannerStatus.STATUS_INVALID_INPUT
        assert 'prediction' in g.status[2].message
        # a stance foot that is neither left nor right
        g.set_clock(4.0)
        bad = _touchdown(4, index=3)
        bad.stance_foot = 7
        g.lip.publish(bad)
        g.pred.publish(_prediction(4, []))
        assert g.spin_until(lambda: len(g.status) >= 4)
        assert g.status[3].status == PlannerStatus.STATUS_INVALID_INPUT
        assert 'stance_foot 7' in g.status[3].message
        assert g.cmds[-1].stance_foot in (StepCommand.STANCE_LEFT, StepCommand.STANCE_RIGHT)
    finally:
        g.close()


def _goal(x, y, frame='world') -> PoseStamped:
    goal = PoseStamped()
    goal.header.frame_id = frame
    goal.pose.position.x, goal.pose.position.y = x, y
    return goal


def test_every_touchdown_gets_exactly_one_command_when_touchdowns_flood(context) -> None:
    # issue 13 item 5: touchdowns faster than the predictions (and solves) they wait for
    g = Graph(context)
    try:
        g.goal.publish(_goal(6.0, 0.0))
        g.spin_until(lambda: g.node.loop.goal is not None, 5.0)
        g.set_clock(10.0, running=False)           # no timeout while they queue
        for k in range(6):                         # six touchdowns before any prediction
            g.lip.publish(_touchdown(10 + k, x=0.1 * k, index=k))
        g.spin_for(0.5)                            # all six received
        for k in range(6):
            g.pred.publish(_prediction(10 + k, [(11, (3.0, 2.0))]))
        assert g.spin_until(lambda: len(g.status) >= 6), len(g.status)
        # and four more whose predictions never come: each gets its own stop step
        g.set_clock(20.0)
        for k in range(4):
            g.lip.publish(_touchdown(20 + k, index=10 + k))
        assert g.spin_until(lambda: len(g.status) >= 10), len(g.status)
        g.spin_for(0.5)
        steps = [c.step_index for c in g.cmds]
        assert sorted(steps) == steps == [1, 2, 3, 4, 5, 6, 11, 12, 13, 14], steps
        assert [s.step_index for s in g.status] == steps
        late = ['late: solved after the touchdown of step' in s.message for s in g.status]
        # the first five answer touchdowns older than the newest: flagged; the sixth not;
        # the timeouts all come after the fourth touchdown was received
        assert late == [True] * 5 + [False] + [True] * 3 + [False], \
            [s.message for s in g.status]
        assert all(s.status == PlannerStatus.STATUS_OK for s in g.status[:6]), \
            [(s.status, s.message) for s in g.status]
        assert all(s.status == PlannerStatus.STATUS_INVALID_INPUT for s in g.status[6:])
    finally:
        g.close()


def test_the_prediction_timeout_counts_from_the_touchdowns_stamp(context) -> None:
    """Issue 14, item 6: the timeout's timer starts when the touchdown is processed, on a
    node clock that may lag its stamp (a /clock not yet processed); a clock that then
    jumps past the timer but not past stamp + prediction_timeout (in lockstep: the world
    held at touchdown + 0.05 s for this very command) must not time the touchdown out."""
    g = Graph(context)
    try:
        g.goal.publish(_goal(6.0, 0.0))
        g.spin_until(lambda: g.node.loop.goal is not None, 5.0)
        g.set_clock(2.0, running=False)
        g.lip.publish(_touchdown(3, index=0))       # stamped 3 s, the node clock at 2 s
        assert g.spin_until(lambda: bool(g.node._pending), 5.0)
        g.set_clock(3.125, running=False)           # past the timer, before 3 s + 0.15 s
        g.spin_for(0.6)
        assert not g.status, [(s.status, s.message) for s in g.status]
        g.pred.publish(_prediction(3, [(11, (3.0, 2.0))]))
        assert g.spin_until(lambda: len(g.status) == 1)
        assert g.status[0].status == PlannerStatus.STATUS_OK, g.status[0].message
        # a touchdown whose prediction never comes still times out at its stamp + 0.15 s
        g.lip.publish(_touchdown(4, index=1))
        assert g.spin_until(lambda: bool(g.node._pending), 5.0)
        g.set_clock(4.125, running=False)
        g.spin_for(0.4)
        assert len(g.status) == 1
        g.set_clock(4.375, running=False)
        assert g.spin_until(lambda: len(g.status) == 2, 5.0)
        assert g.status[1].status == PlannerStatus.STATUS_INVALID_INPUT
        assert 'prediction' in g.status[1].message
    finally:
        g.close()


def _tracks(stamp_sec: int, peds) -> PedestrianTrackArray:
    """A tracker snapshot: each pedestrian standing at (x, y) for its 8-step history."""
    msg = PedestrianTrackArray(step_duration=0.4, sensory_radius=4.0)
    msg.header.stamp.sec, msg.header.frame_id = stamp_sec, 'world'
    for pid, (x, y) in peds:
        msg.tracks.append(PedestrianTrack(id=pid, position=Point(x=x, y=y),
                                          history=[Point(x=x, y=y)] * 8,
                                          history_valid=[True] * 8))
    return msg


def test_a_prediction_that_arrives_before_its_tracks_waits_for_them(context) -> None:
    """The prediction and the track snapshot it was made from come from two nodes in
    either order; the tracks hold where each person is now (the braking branch starts
    there), so the solve waits for them: two replays of one bag on a loaded machine
    planned differently when one took the prediction alone. A snapshot that never comes
    leaves the prediction planned alone at the touchdown's prediction_timeout, not a
    stop step."""
    g = Graph(context)
    try:
        g.goal.publish(_goal(6.0, 0.0))
        g.spin_until(lambda: g.node.loop.goal is not None, 5.0)
        g.set_clock(2.0, running=False)
        g.tracks.publish(_tracks(2, [(11, (3.0, 2.0))]))       # the tracker is heard
        assert g.spin_until(lambda: bool(g.node._tracks), 5.0)
        g.set_clock(3.0, running=False)
        g.lip.publish(_touchdown(3, index=0))
        g.pred.publish(_prediction(3, [(11, (3.0, 2.0))]))
        assert g.spin_until(lambda: g.node._prediction is not None, 5.0)
        g.spin_for(0.5)
        assert not g.status, [(s.status, s.message) for s in g.status]
        g.tracks.publish(_tracks(3, [(11, (3.0, 2.0))]))
        assert g.spin_until(lambda: len(g.status) == 1 and len(g.cmds) == 1, 5.0)
        assert g.status[0].status == PlannerStatus.STATUS_OK, g.status[0].message
        # the snapshot of the next touchdown is lost: planned at its timeout from the
        # prediction alone
        g.lip.publish(_touchdown(4, index=1))
        g.pred.publish(_prediction(4, [(11, (3.0, 2.0))]))
        assert g.spin_until(lambda: g.node._prediction.header.stamp.sec == 4, 5.0)
        g.set_clock(4.125, running=False)
        g.spin_for(0.4)
        assert len(g.status) == 1
        g.set_clock(4.25, running=False)
        assert g.spin_until(lambda: len(g.status) == 2 and len(g.cmds) == 2, 5.0)
        assert g.status[1].status == PlannerStatus.STATUS_OK, g.status[1].message
    finally:
        g.close()


def test_a_fall_stops_the_commands_and_is_reported_every_step(context) -> None:
    # issue 13 item 2, the planner side
    g = Graph(context)
    fallen_pub = g.io.create_publisher(LowLevelStatus, 'robot/lowlevel_status', 10)
    try:
        g.goal.publish(_goal(6.0, 0.0))
        g.spin_until(lambda: g.node.loop.goal is not None, 5.0)
        g.set_clock(5.0)
        g.lip.publish(_touchdown(5, index=3))
        g.pred.publish(_prediction(5, []))
        assert g.spin_until(lambda: len(g.cmds) == 1)
        status = LowLevelStatus(state=LowLevelStatus.STATE_FALLEN, step_index=4,
                                message='tilt 1.2 rad > 0.8 rad')
        fallen_pub.publish(status)
        assert g.spin_until(lambda: any(s.status == PlannerStatus.STATUS_ROBOT_FALLEN
                                        for s in g.status))
        # a touchdown after the fall (the low level should send none) gets no command
        g.lip.publish(_touchdown(6, index=4))
        g.pred.publish(_prediction(6, []))
        # the status repeats once a step period (0.4 s of the node clock)
        assert g.spin_until(lambda: sum(s.status == PlannerStatus.STATUS_ROBOT_FALLEN
                                        for s in g.status) >= 3)
        assert len(g.cmds) == 1
        fallen = [s for s in g.status if s.status == PlannerStatus.STATUS_ROBOT_FALLEN]
        assert all('robot fallen: tilt 1.2 rad' in s.message and s.step_index == 4
                   for s in fallen)
        # the robot is set up again: planning resumes at the next touchdown
        fallen_pub.publish(LowLevelStatus(state=LowLevelStatus.STATE_WALKING, step_index=0))
        assert g.spin_until(lambda: g.node._fallen is None)
        n = len(g.status)
        g.spin_for(1.0)
        assert all(s.status != PlannerStatus.STATUS_ROBOT_FALLEN for s in g.status[n:])
        g.set_clock(9.0)
        g.lip.publish(_touchdown(9, index=0))
        g.pred.publish(_prediction(9, []))
        assert g.spin_until(lambda: len(g.cmds) == 2)
    finally:
        g.close()


def test_goals_from_a_default_qos_publisher_are_validated(context) -> None:
    # issue 13 item 6; a plain publisher (reliable, volatile: `ros2 topic pub`, RViz)
    g = Graph(context)
    pub = g.io.create_publisher(PoseStamped, 'goal_pose', 10)
    try:
        assert g.spin_until(lambda: pub.get_subscription_count() > 0)
        pub.publish(_goal(6.0, 12.0))
        assert g.spin_until(lambda: g.node.loop.goal is not None)
        for bad in ((1e300, 0.0), (math.nan, 0.0), (2e4, 1.0)):
            pub.publish(_goal(*bad))
        pub.publish(_goal(1.0, 1.0, frame='map'))
        assert g.spin_until(lambda: len(g.status) >= 4)
        assert all(s.status == PlannerStatus.STATUS_INVALID_INPUT for s in g.status)
        assert all(s.message.startswith('goal refused: ') and 'keeping (6.00, 12.00)' in
                   s.message for s in g.status), [s.message for s in g.status]
        assert 'max_goal_coordinate' in g.status[0].message
        assert "frame 'map'" in g.status[3].message
        assert tuple(g.node.loop.goal) == (6.0, 12.0)
        # far outside the workspace: accepted (with a warning in the log)
        pub.publish(_goal(100.0, -100.0))
        assert g.spin_until(lambda: g.node.loop.goal[0] == 100.0)
        assert len(g.status) == 4
    finally:
        g.close()


def test_on_sim_time_the_budget_follows_the_pace_of_the_simulation(context) -> None:
    # issue 24 item 3: with use_sim_time the budget is simulated time. 1 ms of wall time
    # (the least time_budget) times out a solve; the same 1 ms of simulated time, in a
    # world whose clock advanced 1 ms between two touchdowns 1.5 s of wall time apart
    # (a lockstep world that waits), is 1.5 s of wall time: no timeout
    g = Graph(context, time_budget=1e-3, time_budget_wall_limit=5.0)
    try:
        g.goal.publish(_goal(6.0, 0.0))
        assert g.spin_until(lambda: g.node.loop.goal is not None, 5.0)
        g.set_clock(3.0, running=False)
        g.lip.publish(_touchdown(3, index=0))
        g.pred.publish(_prediction(3, []))
        assert g.spin_until(lambda: len(g.status) == 1)
        assert g.status[0].status == PlannerStatus.STATUS_TIMEOUT, g.status[0].message
        assert 'of simulated time' in g.status[0].message
        g.spin_for(1.5)
        second = _touchdown(3, index=1)
        second.header.stamp.nanosec = 1_000_000
        g.lip.publish(second)
        g.pred.publish(_prediction(4, []))
        assert g.spin_until(lambda: len(g.status) == 2)
        assert g.status[1].status == PlannerStatus.STATUS_OK, g.status[1].message
        sim, wall = g.node.budgets.pace
        assert sim == pytest.approx(1e-3) and wall > 1.4
    finally:
        g.close()


def test_one_goal_subscription_matches_latched_and_volatile_publishers(context) -> None:
    # issue 24 item 4: each `ros2 topic pub /goal_pose` logged "offering incompatible QoS"
    # (a transient-local subscription beside the volatile one). A publisher's
    # incompatible-QoS event fires when a subscription it meets requests more than it
    # offers; the planner's side of the same mismatch is the warning in its log
    from rclpy.event_handler import PublisherEventCallbacks
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
    g = Graph(context)
    incompatible = []
    try:
        subs = [s for s in g.node.subscriptions if s.topic_name == '/goal_pose']
        assert len(subs) == 1
        pubs = {}
        for durability, x in ((DurabilityPolicy.VOLATILE, 1.0),
                              (DurabilityPolicy.TRANSIENT_LOCAL, 2.0)):
            qos = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                             durability=durability)
            pubs[x] = g.io.create_publisher(
                PoseStamped, 'goal_pose', qos, event_callbacks=PublisherEventCallbacks(
                    incompatible_qos=lambda st, d=durability: incompatible.append(d)))
        for x, pub in pubs.items():
            assert g.spin_until(lambda: pub.get_subscription_count() > 0, 10.0), x
            pub.publish(_goal(x, 0.0))
            assert g.spin_until(lambda: g.node.loop.goal is not None and
                                g.node.loop.goal[0] == x, 10.0), (x, g.node.loop.goal)
        g.spin_for(0.5)                       # events are taken by the executor too
        assert incompatible == []
        assert all(p.get_subscription_count() == 1 for p in pubs.values())
    finally:
        g.close()


def test_old_detections_slow_the_robot_with_a_distinct_status(context) -> None:
    # issue 13 item 3 at the node: the age is the prediction's latest_detection_stamp
    # against the node clock, the tracker's diagnostics say why
    from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
    g = Graph(context, mode='dcbf')
    diag = g.io.create_publisher(DiagnosticArray, '/diagnostics', 10)
    try:
        g.goal.publish(_goal(6.0, 0.0))
        g.spin_until(lambda: g.node.loop.goal is not None, 5.0)
        v = 0.6
        for k, detected in enumerate((3, 4, 4, 4, 4, 4, 4, 10)):
            if k == 2:
                err = DiagnosticStatus(name='pedestrian_tracker: tracking',
                                       level=DiagnosticStatus.ERROR,
                                       message='no detection for 1.0 s')
                diag.publish(DiagnosticArray(status=[err]))
                g.spin_for(0.2)
            g.set_clock(3.0 + k, running=False)
            g.lip.publish(_touchdown(3 + k, x=0.4 * k, v=v, index=k))
            g.pred.publish(_prediction(3 + k, [], detected=detected))
            assert g.spin_until(lambda: len(g.status) == k + 1)
            v = g.cmds[-1].sagittal_velocity
        st = g.status
        assert [s.status for s in st[:2]] == [PlannerStatus.STATUS_OK] * 2
        assert all(s.status == PlannerStatus.STATUS_PERCEPTION_STALE for s in st[2:7])
        assert 'newest detection 1.01 s old' in st[2].message
        assert 'tracker: no detection for 1.0 s' in st[2].message
        assert 'speed capped' in st[2].message and 'stopping' in st[4].message
        assert st[7].status == PlannerStatus.STATUS_OK           # detections again
        speeds = [c.sagittal_velocity for c in g.cmds]
        assert max(speeds[2:7]) <= 0.2 + 1e-9 and speeds[6] == pytest.approx(0.0), speeds
        assert speeds[7] > speeds[6]
    finally:
        g.close()


def _set(g: Graph, client, **values):
    """Set parameters through the node's parameter service (what `ros2 param set` calls);
    the results, one per parameter."""
    fut = client.set_parameters([Parameter(k, value=v) for k, v in values.items()])
    assert g.spin_until(fut.done, 10.0), 'no answer from the parameter service'
    return fut.result().results


def test_live_parameters_apply_at_the_next_step_and_the_rest_are_refused(context) -> None:
    from rclpy.parameter_client import AsyncParameterClient
    g = Graph(context)
    client = AsyncParameterClient(g.io, 'szn_mpc')
    try:
        assert client.wait_for_services(5.0)
        fut = client.describe_parameters(['mode', 'safety_distance', 'on_infeasible'])
        assert g.spin_until(fut.done, 10.0)
        mode, safety, on_inf = fut.result().descriptors
        assert mode.read_only and not safety.read_only
        assert (safety.floating_point_range[0].from_value,
                safety.floating_point_range[0].to_value) == (0.0, 3.0)
        assert 'evade' in on_inf.additional_constraints
        # refused, each with its reason, and nothing changes
        for values, reason in [({'safety_distance': -1.0}, 'out of range'),
                               ({'safety_distance': math.nan}, 'out of range'),
                               ({'mode': 'bogus'}, 'read-only'),
                               ({'horizon': 99}, 'read-only'),
                               ({'on_infeasible': 'bogus'}, 'one of'),
                               ({'w_goal': 'heavy'}, 'type'),
                               ({'perception_stop_age': 0.3}, 'perception_max_age')]:
            (result,) = _set(g, client, **values)
            assert not result.successful and reason in result.reason, (values, result.reason)
        assert g.node.get_parameter('safety_distance').value == 0.5
        assert g.node.get_parameter('mode').value == 'decoupled'
        # accepted: answered at once, applied at the next touchdown's solve
        assert all(r.successful for r in _set(g, client, w_goal=5.0, safety_distance=0.8))
        assert g.node.get_parameter('w_goal').value == 5.0
        assert g.node.planner.cfg.w_goal == 3.0               # no step yet
        goal = PoseStamped()
        goal.header.frame_id = 'world'
        goal.pose.position.x = 6.0
        g.goal.publish(goal)
        g.spin_until(lambda: g.node.loop.goal is not None, 5.0)
        g.set_clock(3.0)
        g.lip.publish(_touchdown(3, index=5))
        g.pred.publish(_prediction(3, [(11, (1.2, 0.05))]))
        assert g.spin_until(lambda: g.status), 'no planner output'
        cfg = g.node.planner.cfg
        assert cfg.w_goal == 5.0 and cfg.safety_distance == 0.8
        assert g.status[0].status == PlannerStatus.STATUS_OK, g.status[0].message
        # the new distance holds: the planned CoM keeps 0.8 m from the pedestrian's
        # 0.3 m box (the box's center 1.2 m ahead)
        pts = np.array([[p.x, p.y] for p in g.plans[0].com_waypoints[1:]])
        assert np.min(np.linalg.norm(pts - [1.2, 0.05], axis=1)) > 0.8 + 0.3
        # a live step-loop parameter reaches the loop too
        assert all(r.successful for r in _set(g, client, goal_tolerance=1.5))
        g.set_clock(4.0)
        g.lip.publish(_touchdown(4, index=6))
        g.pred.publish(_prediction(4, []))
        assert g.spin_until(lambda: len(g.status) >= 2)
        assert g.node.loop.goal_tolerance == 1.5
    finally:
        g.close()


def test_touchdowns_it_cannot_plan_from_get_a_status_and_no_command(context) -> None:
    # a NaN state and one stamped 1000 s ahead used to be answered with stop steps the low
    # level ran, and the future stamp made every later solve "late"
    g = Graph(context)
    try:
        g.goal.publish(_goal(6.0, 0.0))
        g.spin_until(lambda: g.node.loop.goal is not None, 5.0)
        g.set_clock(2.0)
        g.lip.publish(_touchdown(2, x=float('nan'), index=1))
        g.lip.publish(_touchdown(1002, index=2))         # max_stamp_lead: 10 s
        assert g.spin_until(lambda: len(g.status) >= 2)
        g.spin_for(0.5)                  # beyond the prediction timeout: still nothing sent
        assert not g.cmds, g.cmds
        first, second = g.status[:2]
        assert first.status == second.status == PlannerStatus.STATUS_INVALID_INPUT
        assert 'refused: non-finite x' in first.message, first.message
        assert 'refused: stamped 1e+03 s ahead' in second.message, second.message
        # the next touchdown is answered, on time
        g.set_clock(3.0)
        g.lip.publish(_touchdown(3, index=2))
        g.pred.publish(_prediction(3, []))
        assert g.spin_until(lambda: g.cmds and len(g.status) >= 3)
        st = g.status[2]
        assert len(g.cmds) == 1 and st.status == PlannerStatus.STATUS_OK, st.message
        assert 'late' not in st.message
    finally:
        g.close()


def test_a_prediction_of_a_whole_crowd_is_planned_among_its_nearest(context) -> None:
    # 2,000 predicted pedestrians used to make a 10.8 s solve
    g = Graph(context)
    try:
        g.goal.publish(_goal(6.0, 0.0))
        g.spin_until(lambda: g.node.loop.goal is not None, 5.0)
        g.set_clock(3.0, running=False)
        far = [(100 + i, (20.0 + 0.1 * (i % 40), 0.1 * (i // 40))) for i in range(1999)]
        g.lip.publish(_touchdown(3, index=5))
        g.pred.publish(_prediction(3, [(11, (1.0, 0.05))] + far))
        assert g.spin_until(lambda: g.status and g.cmds)
        st = g.status[0]
        assert '1970 of 2000 predicted pedestrians left out' in st.message, st.message
        assert st.pedestrians_considered >= 1               # the near one is among them
        assert st.solve_time < 2.0, st.solve_time
    finally:
        g.close()

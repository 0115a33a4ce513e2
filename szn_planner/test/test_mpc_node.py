"""The szn_mpc node: one StepCommand per touchdown, plan, status; stop steps on bad input."""
import math
import time

import numpy as np
import pytest
import rclpy
from geometry_msgs.msg import PoseStamped
from rclpy.parameter import Parameter

from szn_msgs.msg import FootstepPlan, LipState, PedestrianPredictionArray, PlannerStatus, \
    StepCommand, Zonotope, ZonotopeSequence
from szn_planner.geometry.zonotope import disc_generators
from szn_planner.lip import clip_step, foot_for_velocity, step as lip_step
from szn_planner.mpc import scene


def test_status_constants_match_the_message() -> None:
    for name in dir(scene):
        if name.startswith(('STATUS_', 'FALLBACK_')):
            assert getattr(PlannerStatus, name) == getattr(scene, name), name


def _prediction(stamp_sec: int, peds, inflation: float = -1.0) -> PedestrianPredictionArray:
    """Boxes of 0.3 m; with an ``inflation`` >= 0 also the octagon the prediction node's
    online calibration appends (8 generators)."""
    msg = PedestrianPredictionArray()
    msg.header.stamp.sec = msg.tracks_stamp.sec = stamp_sec
    msg.latest_detection_stamp.sec = stamp_sec - 1            # a detection 10 ms earlier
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
    """The node plus a test node that plays low level, prediction and user."""

    def __init__(self, context, mode='decoupled'):
        from szn_planner.mpc_node import MpcNode
        self.node = MpcNode(context=context,
                            parameter_overrides=[Parameter('mode', value=mode),
                                                 Parameter('robot', value='paper'),
                                                 Parameter('time_budget', value=10.0)])
        self.io = rclpy.create_node('mpc_test_io', context=context)
        self.cmds, self.plans, self.status = [], [], []
        self.io.create_subscription(StepCommand, 'planner/step_command', self.cmds.append, 10)
        self.io.create_subscription(FootstepPlan, 'planner/footstep_plan', self.plans.append,
                                    10)
        self.io.create_subscription(PlannerStatus, 'planner/status', self.status.append, 10)
        self.lip = self.io.create_publisher(LipState, 'robot/lip_state', 10)
        self.pred = self.io.create_publisher(PedestrianPredictionArray,
                                             'prediction/pedestrians', 10)
        from szn_planner.mpc_node import GOAL
        self.goal = self.io.create_publisher(PoseStamped, 'goal_pose', GOAL)
        self.executor = rclpy.executors.SingleThreadedExecutor(context=context)
        self.executor.add_node(self.node)
        self.executor.add_node(self.io)

    def spin_until(self, cond, timeout=15.0):
        deadline = time.monotonic() + timeout
        while not cond() and time.monotonic() < deadline:
            self.executor.spin_once(timeout_sec=0.05)
        return cond()

    def close(self):
        self.executor.shutdown()
        self.node.destroy_node()
        self.io.destroy_node()


@pytest.fixture
def context():
    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    yield ctx
    rclpy.shutdown(context=ctx)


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
        assert len(plan.com_waypoints) == 5 and len(plan.footsteps) == 4
        assert [f.side for f in plan.footsteps] == [1, 0, 1, 0]
        assert plan.footsteps[0].time_from_start.nanosec == 400_000_000
        # the planned CoM stays out of the pedestrian's set (0.3 m box + personal space)
        pts = np.array([[p.x, p.y] for p in plan.com_waypoints[1:]])
        assert np.min(np.linalg.norm(pts - [1.0, 0.05], axis=1)) > 0.5
        assert st.min_pedestrian_clearance > 0.5
        # the next touchdown: planned from the command just sent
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
        g.lip.publish(_touchdown(2, x=float('nan'), index=1))
        g.pred.publish(_prediction(2, []))
        assert g.spin_until(lambda: len(g.status) >= 2)
        assert g.status[1].status == PlannerStatus.STATUS_INVALID_INPUT
        assert all(math.isfinite(c.sagittal_velocity) for c in g.cmds)
        # a touchdown whose prediction never comes: stop step after the timeout
        g.lip.publish(_touchdown(3, index=2))
        assert g.spin_until(lambda: len(g.status) >= 3)
        assert g.status[2].status == PlannerStatus.STATUS_INVALID_INPUT
        assert 'prediction' in g.status[2].message
    finally:
        g.close()

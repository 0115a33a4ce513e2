"""The szn_mpc node uses only its trusted sources (issue 23, item 3): a second node that
publishes predictions or a fallen LowLevelStatus is ignored, and named in the planner's
status and its /diagnostics entry."""
import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus

from szn_msgs.msg import LowLevelStatus, PedestrianPredictionArray, PlannerStatus
from test_mpc_node import _goal, _prediction, _touchdown, Graph


def test_forged_predictions_and_falls_are_ignored_and_reported(context) -> None:  # noqa: F811
    g = Graph(context, prediction_timeout=2.0)     # the forged prediction comes first
    forger = rclpy.create_node('forger', context=context)
    g.executor.add_node(forger)
    fake_pred = forger.create_publisher(PedestrianPredictionArray, 'prediction/pedestrians',
                                        10)
    fake_status = forger.create_publisher(LowLevelStatus, 'robot/lowlevel_status', 10)
    diags = []
    g.io.create_subscription(DiagnosticArray, '/diagnostics', diags.append, 10)
    try:
        g.goal.publish(_goal(6.0, 0.0))
        g.spin_until(lambda: g.node.loop.goal is not None, 5.0)
        g.spin_until(lambda: fake_pred.get_subscription_count() > 0, 5.0)
        g.set_clock(3.0)
        g.lip.publish(_touchdown(3, index=5))
        # a prediction of the touchdown without the pedestrian, before the real one
        fake_pred.publish(_prediction(3, []))
        g.spin_for(0.3)
        g.pred.publish(_prediction(3, [(11, (1.0, 0.05))]))
        assert g.spin_until(lambda: g.cmds and g.status), 'no planner output'
        st = g.status[0]
        assert st.status == PlannerStatus.STATUS_OK, st.message
        assert st.pedestrians_considered == 1, st
        assert 'prediction/pedestrians: paired with /mpc_test_io' in st.message, st.message
        assert 'other publisher(s): /forger' in st.message, st.message
        # a forged fall: the next touchdown is still answered, no ROBOT_FALLEN
        fake_status.publish(LowLevelStatus(state=LowLevelStatus.STATE_FALLEN, step_index=6,
                                           message='forged'))
        g.spin_for(0.3)
        g.set_clock(4.0)
        g.lip.publish(_touchdown(4, index=6))
        g.pred.publish(_prediction(4, [(11, (1.0, 0.05))]))
        assert g.spin_until(lambda: len(g.cmds) == 2 and len(g.status) == 2), \
            [s.message for s in g.status]
        assert not any(s.status == PlannerStatus.STATUS_ROBOT_FALLEN for s in g.status)
        assert ('robot/lowlevel_status: no publisher of /mpc_test_io; ignoring 1 other '
                'publisher(s): /forger') in g.status[1].message, g.status[1].message
        assert g.spin_until(lambda: any(
            e.name == 'szn_mpc: input sources' and e.level == DiagnosticStatus.WARN
            and '/forger' in e.message for d in diags for e in d.status), 5.0)
    finally:
        forger.destroy_node()
        g.close()

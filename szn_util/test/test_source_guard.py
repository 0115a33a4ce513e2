"""The source check's pairing rules (szn_util.source_guard) and the GID-aware take
(szn_util.sourced) between real rclpy nodes."""
import time

import rclpy

from szn_util.source_guard import Endpoint, qualified, SourceGuard

PLANNER = Endpoint(b'\x01' * 16, '/szn_mpc')
FORGER = Endpoint(b'\x02' * 16, '/forger')
IMPOSTOR = Endpoint(b'\x03' * 16, '/szn_mpc')
RESPAWNED = Endpoint(b'\x04' * 16, '/szn_mpc')


def test_pairs_with_the_trusted_node_and_drops_the_others_reporting_each_once() -> None:
    guard = SourceGuard('/planner/step_command', '/szn_mpc')
    assert guard.update([FORGER, PLANNER]) == [FORGER]
    assert guard.paired == PLANNER
    assert guard.update([FORGER, PLANNER]) == []               # reported once
    assert guard.admit(PLANNER.gid, 1).trusted
    verdict = guard.admit(FORGER.gid, 1)
    assert not verdict.trusted and '/forger' in verdict.reason
    assert guard.dropped == 1
    note = guard.note()
    assert 'paired with /szn_mpc' in note and 'other publisher(s): /forger' in note
    assert guard.update([PLANNER]) == [] and guard.foreign == {}
    assert 'messages from others dropped' in guard.note()


def test_a_second_node_of_the_trusted_name_does_not_take_over() -> None:
    guard = SourceGuard('/planner/step_command', '/szn_mpc')
    guard.update([PLANNER])
    assert guard.update([PLANNER, IMPOSTOR]) == [IMPOSTOR]
    assert guard.paired == PLANNER and not guard.admit(IMPOSTOR.gid, 1).trusted
    # the trusted node exits and is respawned: the guard pairs again, with the only one
    guard.update([IMPOSTOR, RESPAWNED])
    assert guard.paired is None                      # two of that name: ambiguous
    assert not guard.admit(RESPAWNED.gid, 1).trusted
    guard.update([RESPAWNED])
    assert guard.paired == RESPAWNED and guard.admit(RESPAWNED.gid, 1).trusted


def test_sequence_numbers_count_gaps_and_drop_repeats() -> None:
    guard = SourceGuard('/t', '/szn_mpc')
    guard.update([PLANNER])
    assert guard.admit(PLANNER.gid, 3).trusted
    v = guard.admit(PLANNER.gid, 6)
    assert v.trusted and v.lost == 2 and guard.lost == 2
    assert not guard.admit(PLANNER.gid, 6).trusted
    assert not guard.admit(PLANNER.gid, 5).trusted


def test_without_the_trusted_node_nothing_is_trusted() -> None:
    guard = SourceGuard('/t', '/szn_mpc')
    assert guard.update([FORGER]) == [FORGER]
    v = guard.admit(FORGER.gid, 1)
    assert not v.trusted and 'not paired with /szn_mpc' in v.reason
    assert 'no publisher of /szn_mpc' in guard.note()


def test_relative_names_resolve_in_the_namespace() -> None:
    assert qualified('szn_mpc', '/') == '/szn_mpc'
    assert qualified('szn_mpc', '/robot1') == '/robot1/szn_mpc'
    assert qualified('/other/szn_mpc', '/robot1') == '/other/szn_mpc'


def test_the_subscription_takes_each_messages_publisher_gid_from_rcl() -> None:
    """Two publishers, interleaved, faster than the callback runs: only the trusted
    node's messages reach the callback, all of them, in order."""
    from szn_msgs.msg import StepCommand
    from szn_util import interfaces as ifc
    from szn_util.sourced import GUARDED_COMMAND, SourcedSubscription

    context = rclpy.Context()
    rclpy.init(context=context)
    try:
        ns = '/source_guard_test'
        nodes = [rclpy.create_node(n, context=context, namespace=ns)
                 for n in ('szn_mpc', 'forger', 'listener')]
        planner, forger = (n.create_publisher(StepCommand, 'planner/step_command', ifc.COMMAND)
                           for n in nodes[:2])
        got = []
        sub = SourcedSubscription(nodes[2], ifc.STEP_COMMAND, got.append, 'szn_mpc',
                                  GUARDED_COMMAND)
        executor = rclpy.executors.SingleThreadedExecutor(context=context)
        for n in nodes:
            executor.add_node(n)
        deadline = time.monotonic() + 10
        while (planner.get_subscription_count() < 1 or forger.get_subscription_count() < 1
               or sub.guard.paired is None) and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.05)
            sub.read_graph()
        for i in range(5):
            planner.publish(StepCommand(step_index=i))
            forger.publish(StepCommand(step_index=100 + i))
        deadline = time.monotonic() + 5
        while len(got) < 5 and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.05)
        executor.spin_once(timeout_sec=0.2)
        assert [m.step_index for m in got] == [0, 1, 2, 3, 4]
        assert sub.guard.dropped == 5 and sub.guard.lost == 0
        assert sub.guard.paired.node == ns + '/szn_mpc'
        assert 'other publisher(s): /source_guard_test/forger' in sub.note()
        executor.shutdown()
        for n in nodes:
            n.destroy_node()
    finally:
        rclpy.try_shutdown(context=context)


UNNAMED = Endpoint(PLANNER.gid, '/_NODE_NAMESPACE_UNKNOWN_/_NODE_NAME_UNKNOWN_')


def test_a_publisher_the_graph_does_not_name_yet_is_pending_not_foreign() -> None:
    # rmw lists a new endpoint before the ros_discovery_info message that names its node
    # arrives: the trusted node's first messages were dropped as foreign (a lockstep
    # graph then waited 10 s for a touchdown it had thrown away)
    guard = SourceGuard('/t', '/szn_mpc')
    assert guard.update([UNNAMED]) == []                     # not reported
    assert guard.paired is None and guard.foreign == {}
    v = guard.admit(PLANNER.gid, 1)
    assert v.pending and not v.trusted and guard.dropped == 0
    guard.update([PLANNER])
    assert guard.paired == PLANNER and guard.admit(PLANNER.gid, 1).trusted
    assert guard.note() == ''


def test_the_subscription_holds_a_message_until_the_graph_names_its_publisher() -> None:
    from szn_msgs.msg import StepCommand
    from szn_util import interfaces as ifc
    from szn_util.sourced import GUARDED_COMMAND, SourcedSubscription

    context = rclpy.Context()
    rclpy.init(context=context)
    try:
        ns = '/source_guard_pending'
        planner_node, listener = (rclpy.create_node(n, context=context, namespace=ns)
                                  for n in ('szn_mpc', 'listener'))
        planner = planner_node.create_publisher(StepCommand, 'planner/step_command',
                                                ifc.COMMAND)
        # the graph names no node until `named` (as in the moments after a node starts)
        real, named = listener.get_publishers_info_by_topic, []

        def graph(topic):
            infos = real(topic)
            for info in infos if not named else ():
                info.node_name = '_NODE_NAME_UNKNOWN_'
                info.node_namespace = '_NODE_NAMESPACE_UNKNOWN_'
            return infos
        listener.get_publishers_info_by_topic = graph
        got = []
        sub = SourcedSubscription(listener, ifc.STEP_COMMAND, got.append, 'szn_mpc',
                                  GUARDED_COMMAND)
        executor = rclpy.executors.SingleThreadedExecutor(context=context)
        for n in (planner_node, listener):
            executor.add_node(n)
        deadline = time.monotonic() + 10
        while not sub.guard.unresolved and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.05)
            sub.read_graph()
        assert sub.guard.paired is None and not sub.guard.foreign
        for i in range(3):
            planner.publish(StepCommand(step_index=i))
        end = time.monotonic() + 0.3
        while time.monotonic() < end:
            executor.spin_once(timeout_sec=0.05)
        assert got == [] and len(sub._pending) == 3
        named.append(True)
        deadline = time.monotonic() + 5
        while len(got) < 3 and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.05)      # no more messages: the retry timer
        assert [m.step_index for m in got] == [0, 1, 2]
        assert sub.guard.dropped == 0 and sub.guard.paired.node == ns + '/szn_mpc'
        executor.shutdown()
        sub.destroy()
        for n in (planner_node, listener):
            n.destroy_node()
    finally:
        rclpy.try_shutdown(context=context)

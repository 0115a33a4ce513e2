"""One interface contract: every topic a node publishes or subscribes and every action it
serves is an entry of szn_util.interfaces (name, type, QoS), and node code spells no topic
name itself.

Each node is constructed in-process (default namespace) and its endpoints compared
with the table; the few places where a node deliberately requests another QoS than the
table's are listed here with the reason, so a new one is a decision, not an accident."""
from __future__ import annotations

import re
from pathlib import Path

import pytest
import rclpy

from node_classes import construct, NODES
from szn_util import interfaces as ifc

ROOT = Path(__file__).resolve().parents[1]
# (node, topic, 'pub' | 'sub') -> why the QoS differs from the table's
DELIBERATE = {
    ('pedestrian_tracker', '/mocap/pedestrians', 'sub'): 'depth is mocap_queue_depth',
    ('digit_bridge', '/robot/joint_states', 'pub'): 'lockstep: reliable (realtime: sensor)',
    ('digit_bridge', '/robot/odom', 'pub'): 'lockstep: reliable (realtime: sensor)',
}


def _qos(profile) -> tuple:
    return profile.reliability, profile.durability, profile.depth


@pytest.mark.parametrize('node', sorted(NODES))
def test_every_endpoint_is_in_the_interface_table(node: str) -> None:
    by_name = {('/' + t.name).replace('//', '/'): t for t in ifc.ALL}
    context = rclpy.Context()
    rclpy.init(context=context)
    try:
        n = construct(node, context)
        endpoints = [(p, 'pub') for p in n.publishers] + [(s, 'sub') for s in n.subscriptions]
        seen = 0
        for e, kind in endpoints:
            if e.topic_name == '/parameter_events':            # rclpy's own
                continue
            topic = by_name.get(e.topic_name)
            assert topic is not None, f'{node}: {e.topic_name} is not in szn_util.interfaces'
            assert e.msg_type is topic.type, (node, e.topic_name)
            if (node, e.topic_name, kind) not in DELIBERATE:
                assert _qos(e.qos_profile) == _qos(topic.qos), (node, e.topic_name, kind)
            seen += 1
        assert seen >= 2, node
        n.destroy_node()
    finally:
        rclpy.shutdown(context=context)


@pytest.mark.parametrize('node', sorted(NODES))
def test_every_action_server_is_in_the_interface_table(node: str) -> None:
    # the servers' names are the table's (the call sites spell none: test below); their
    # types are checked here, on the node's own waitables (a graph query by node name
    # also finds nodes of that name other tests or graphs left on the domain)
    from rclpy.action import ActionServer
    context = rclpy.Context()
    rclpy.init(context=context)
    try:
        n = construct(node, context)
        types = [w._action_type for w in n.waitables if isinstance(w, ActionServer)]
        assert all(t in [a.type for a in ifc.ACTIONS] for t in types), (node, types)
        # the planner serves the goal action; no other node serves one
        assert types == ([ifc.NAVIGATE_TO_GOAL.type] if node == 'szn_mpc' else []), types
        n.destroy_node()
    finally:
        rclpy.shutdown(context=context)


def test_node_modules_spell_no_topic_name() -> None:
    # a topic name literal in a create_publisher / create_subscription call bypasses the
    # table (tests and tools may still spell them)
    call = re.compile(r"(create_(publisher|subscription)|ActionServer)\([^)]*'[a-z_/]+'",
                      re.S)
    offenders = [str(p.relative_to(ROOT)) for p in
                 [*ROOT.glob('szn_*/szn_*/**/*_node.py'),
                  *ROOT.glob('szn_*/szn_*/**/*_server.py')] if call.search(p.read_text())]
    assert offenders == []

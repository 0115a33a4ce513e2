"""The shipped parameter files apply to their node under any namespace and hold its
table's parameters and defaults.

A file keyed by the bare node name (``szn_mpc:``) is skipped silently when the node runs
namespaced (``-r __ns:=/robot1``, several robots on one network); the wildcard key
``/**/szn_mpc:`` matches the node in every namespace, as ROS 2 users expect. Checked
through rcl's own parser: a node constructed in a context whose arguments carry the file.
"""
from __future__ import annotations

import importlib.util
import math
from pathlib import Path

import pytest
import rclpy
import yaml
from rclpy.node import Node

from node_classes import construct, NODES

ROOT = Path(__file__).resolve().parents[1]
FILES = {
    'lowlevel_controller': ROOT / 'szn_lowlevel/config/lowlevel_controller.yaml',
    'pedestrian_tracker': ROOT / 'szn_perception/config/pedestrian_tracker.yaml',
    'szn_mpc': ROOT / 'szn_planner/config/szn_mpc.yaml',
    'szn_prediction': ROOT / 'szn_planner/config/szn_prediction.yaml',
    'crowd_sim': ROOT / 'szn_sim/config/crowd_sim.yaml',
    'digit_bridge': ROOT / 'szn_sim/config/digit_bridge.yaml',
}


# tools/parameter_tables.py: {node: its table} and the Markdown of them
_spec = importlib.util.spec_from_file_location('parameter_tables',
                                               ROOT / 'tools' / 'parameter_tables.py')
parameter_tables = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(parameter_tables)


def node_parameters(path: Path) -> tuple[str, dict]:
    """The one key of a parameter file and its ros__parameters."""
    data = yaml.safe_load(path.read_text())
    assert isinstance(data, dict) and len(data) == 1, path
    (key, body), = data.items()
    return key, body['ros__parameters']


@pytest.mark.parametrize('node', sorted(FILES))
def test_parameter_file_is_keyed_for_every_namespace(node: str) -> None:
    key, params = node_parameters(FILES[node])
    assert key == f'/**/{node}', f'{FILES[node]}: key {key!r}, want "/**/{node}"'
    assert params


def _same(a, b) -> bool:
    """Equal values of one type (NaN equal to NaN: a 'not given' default)."""
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    if type(a) is not type(b):
        return False
    return a == b or (isinstance(a, float) and math.isnan(a) and math.isnan(b))


@pytest.mark.parametrize('node', sorted(FILES))
def test_the_shipped_parameter_files_hold_the_table_defaults(node: str) -> None:
    # the files are written for their readers, the tables declare the parameters (the
    # bench runs the tables' defaults, the launch files the YAML): the same names, and
    # each value the default, of the default's type (ROS parameters are typed)
    from szn_util.parameters import defaults
    _, params = node_parameters(FILES[node])
    table = defaults(parameter_tables.node_table(node))
    assert sorted(params) == sorted(table), (node, set(params) ^ set(table))
    wrong = {n: (params[n], table[n]) for n in table if not _same(params[n], table[n])}
    assert not wrong, f'{FILES[node]}: (file, table) {wrong}'


def test_the_tables_render_as_markdown(capsys) -> None:
    assert parameter_tables.main(['szn_mpc']) == 0
    lines = capsys.readouterr().out.splitlines()
    names = [p.name for p in parameter_tables.node_table('szn_mpc')]
    assert len(lines) == 2 + len(names)
    assert [line.split(' | ')[0] for line in lines[2:]] == [f'| `{n}`' for n in names]
    assert '| `safety_distance` | `0.5` | [0, 3] | yes |' in '\n'.join(lines)
    assert parameter_tables.main([]) == 0
    out = capsys.readouterr().out
    assert all(f'### {node}\n' in out for node in FILES)
    assert parameter_tables.main(['no_such_node']) == 2
    assert 'no node no_such_node' in capsys.readouterr().err


def test_the_readmes_document_every_node_as_it_declares_its_parameters() -> None:
    # each node's table is in a package README exactly as rendered from the declaration
    # (rewrite them with `python tools/parameter_tables.py --update`)
    blocks = {node: (readme, table) for readme, found in parameter_tables.readme_blocks().items()
              for node, table in found}
    assert sorted(blocks) == sorted(FILES), sorted(blocks)
    stale = [f'{readme.relative_to(ROOT)}: {node}' for node, (readme, table) in blocks.items()
             if table != parameter_tables.render([node])]
    assert not stale, f'run tools/parameter_tables.py --update: {stale}'


@pytest.mark.parametrize('namespace', ['', 'robot1', 'lab/robot2'])
@pytest.mark.parametrize('node', sorted(FILES))
def test_a_namespaced_node_takes_its_file(node: str, namespace: str, tmp_path: Path) -> None:
    key, params = node_parameters(FILES[node])
    # the shipped values equal the nodes' defaults, so change one to see it arrive
    name, value = next((n, v) for n, v in params.items()
                       if isinstance(v, (int, float)) and not isinstance(v, bool))
    changed = value + 1
    path = tmp_path / 'params.yaml'
    path.write_text(yaml.safe_dump({key: {'ros__parameters': {name: changed}}}))
    context = rclpy.Context()
    rclpy.init(context=context, args=['--ros-args', '--params-file', str(path)])
    try:
        n = Node(node, namespace=namespace, context=context)
        assert n.declare_parameter(name, value).value == changed, (node, namespace, name)
        n.destroy_node()
    finally:
        rclpy.shutdown(context=context)


@pytest.mark.parametrize('node', sorted(NODES))
def test_every_parameter_is_described_ranged_and_honest_about_being_live(node: str) -> None:
    # what `ros2 param describe` shows, and that `ros2 param set` of a read-only
    # parameter is refused (before: every set "succeeded" and changed nothing)
    from rclpy.parameter import Parameter
    context = rclpy.Context()
    rclpy.init(context=context)
    try:
        n = construct(node, context)
        _, params = node_parameters(FILES[node])
        read_only = []
        for name, value in params.items():
            d = n.describe_parameter(name)
            assert d.description, (node, name)
            if isinstance(value, (int, float)) and not isinstance(value, bool):
                assert d.floating_point_range or d.integer_range, (node, name, 'no range')
            if d.read_only:
                read_only.append(name)
        assert read_only, node
        name = read_only[0]
        (result,) = n.set_parameters([Parameter(name, value=params[name])])
        assert not result.successful and 'read-only' in result.reason
        n.destroy_node()
    finally:
        rclpy.shutdown(context=context)

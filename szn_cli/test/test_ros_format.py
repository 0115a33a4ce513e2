"""`szn launch` reading ROS 2 YAML launch files (szn_cli.launch.ros_format): the meaning
``ros2 launch`` gives each construct of the subset, scenes that include such files, and
one line naming the construct for anything outside the subset."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from szn_cli.launch import ros_format
from szn_cli.launch.ros_format import Context, FormatError, Sub, parse_template
from szn_cli.launch.spec import LaunchError, command_line, load, node_parameters


def write(folder: Path, name: str, text: str) -> Path:
    path = folder / name
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    return path


@pytest.fixture
def share(tmp_path: Path):
    """A fake share tree: share/<pkg>/config/<pkg>.yaml for packages pkg_a, pkg_b."""
    for pkg in ('pkg_a', 'pkg_b'):
        write(tmp_path / 'share' / pkg / 'config', 'p.yaml', '{}\n')

    def find(pkg: str) -> Path:
        if pkg not in ('pkg_a', 'pkg_b'):
            raise LaunchError(f'package {pkg!r} not found in the ament index')
        return tmp_path / 'share' / pkg
    return find


NODE_A = """
launch:
  - arg: {name: use_sim_time, default: 'false'}
  - arg: {name: namespace, default: ''}
  - arg: {name: mode, default: fast}
  - node:
      pkg: pkg_a
      exec: node_a
      name: alpha
      namespace: $(var namespace)
      output: screen
      respawn: 'true'
      respawn_delay: 2.5
      param:
        - from: $(find-pkg-share pkg_a)/config/p.yaml
        - {name: use_sim_time, value: $(var use_sim_time)}
        - {name: mode, value: $(var mode)}
        - {name: label, value: plain text}
        - {name: count, value: 3}
        - {name: start, value: [0.0, 1.5]}
        - {name: gain, value: '$(var mode)_2'}
      remap:
        - {from: input, to: /robot/input}
"""


def test_substitution_templates_follow_the_launch_grammar() -> None:
    assert parse_template('plain') == ['plain']
    assert parse_template('$(var a)/x') == [Sub('var', [['a']]), '/x']
    nested = parse_template('$(find-pkg-share $(var pkg))/launch')
    assert nested == [Sub('find-pkg-share', [[Sub('var', [['pkg']])]]), '/launch']
    assert parse_template('$(env HOME /tmp)') == [Sub('env', [['HOME'], ['/tmp']])]
    assert parse_template(r'a\$b') == ['a$b']             # an escaped '$' is text
    assert parse_template("$(env X 'a b')") == [Sub('env', [['X'], ['a b']])]
    for bad, message in [('$(var a', 'unclosed'), ('$(eval 1+1)', r'\$\(eval\) is not one'),
                         ('$(var)', 'takes 1 argument'), ('cost $5', "a '\\$' that opens"),
                         ("it's", 'quote character'), ('$(var a  b)', 'empty argument'),
                         ('$( var a)', 'needs a name')]:
        with pytest.raises(FormatError, match=message):
            parse_template(bad)


def test_a_node_reads_as_ros2_launch_starts_it(tmp_path: Path, share) -> None:
    path = write(tmp_path, 'a.launch.yaml', NODE_A)
    ctx = Context(configurations={'namespace': 'robot1', 'mode': 'slow'}, share=share)
    (node,) = ros_format.read(path, ctx)
    assert node['package'] == 'pkg_a' and node['executable'] == 'node_a'
    assert node['name'] == node['node_name'] == 'alpha'
    assert node['namespace'] == '/robot1'               # relative: made absolute
    assert node['respawn'] is True and node['respawn_delay'] == 2.5
    assert node['parameter_files'] == [str(tmp_path / 'share/pkg_a/config/p.yaml')]
    # substituted values are read as YAML, plain text stays text, YAML scalars keep types
    assert node['parameters'] == {'use_sim_time': False, 'mode': 'slow', 'label': 'plain text',
                                  'count': 3, 'start': [0.0, 1.5], 'gain': 'slow_2'}
    assert node['remappings'] == {'input': '/robot/input'}
    assert ctx.configurations == {'namespace': 'robot1', 'mode': 'slow',
                                  'use_sim_time': 'false'}     # given values kept


@pytest.mark.parametrize('text, expected', [
    # how launch 3.4.3 coerces respawn's text (coerce_to_type(text, bool)), checked with it
    ("'true'", True), ("'True'", True), ("'TRUE'", True), ("'yes'", True), ("'on'", True),
    ("'1'", True), ("' true'", True), ("'false'", False), ("'off'", False), ("'0'", False),
    ('$(var r)', False),
])
def test_respawn_is_text_that_launch_makes_a_boolean(tmp_path: Path, share, text: str,
                                                     expected: bool) -> None:
    path = write(tmp_path, 'r.launch.yaml', 'launch:\n  - arg: {name: r, default: "0"}\n'
                 f'  - node: {{pkg: pkg_a, exec: e, respawn: {text}}}\n')
    (node,) = ros_format.read(path, Context(configurations={}, share=share))
    assert node['respawn'] is expected


def test_args_split_as_launch_splits_a_command_line(tmp_path: Path, share) -> None:
    # ExecuteProcess._parse_cmdline of launch 3.4.3 gives these (checked with it): a
    # substitution's value is one argument, text around it joins it
    path = write(tmp_path, 'a.launch.yaml', """
launch:
  - let: {name: a, value: x y}
  - let: {name: b, value: z}
  - node: {pkg: pkg_a, exec: e1, args: '--flag value'}
  - node: {pkg: pkg_a, exec: e2, args: '$(var a) $(var b)'}
  - node: {pkg: pkg_a, exec: e3, args: 'pre$(var a)post tail'}
  - node: {pkg: pkg_a, exec: e4, args: ' $(var b)'}
  - node: {pkg: pkg_a, exec: e5, args: 'one  two   three'}
""")
    nodes = ros_format.read(path, Context(configurations={}, share=share))
    assert [n['args'] for n in nodes] == [['--flag', 'value'], ['x y', 'z'],
                                          ['prex ypost', 'tail'], ['', 'z'],
                                          ['one', 'two', 'three']]


def test_the_command_line_is_files_then_values_then_remaps_name_and_namespace(
        tmp_path: Path, share) -> None:
    write(tmp_path, 'a.launch.yaml', NODE_A)
    spec = load(tmp_path / 'a.launch.yaml', {'use_sim_time': 'true', 'namespace': '/r1'},
                share=share)
    assert spec.use_sim_time and not spec.use_sim_time_to_every_node
    (node,) = spec.nodes
    params = node_parameters(spec, node, viewer=None)
    argv = command_line(Path('/lib/node_a'), node, [Path(f) for f in node.parameter_files],
                        params)
    assert argv[:4] == ['/lib/node_a', '--ros-args', '--params-file',
                        str(tmp_path / 'share/pkg_a/config/p.yaml')]
    assert argv[4:6] == ['-p', 'use_sim_time:=true']
    assert argv[-6:] == ['-r', 'input:=/robot/input', '-r', '__node:=alpha', '-r', '__ns:=/r1']


def test_includes_set_configurations_for_the_rest_of_the_run(tmp_path: Path, share) -> None:
    write(tmp_path, 'a.launch.yaml', NODE_A)
    write(tmp_path, 'b.launch.yaml', """
launch:
  - node: {pkg: pkg_b, exec: node_b, namespace: $(var namespace)}
""")
    top = write(tmp_path, 'top.launch.yaml', """
launch:
  - arg: {name: namespace, default: top}
  - include:
      file: $(dirname)/a.launch.yaml
      arg: [{name: mode, value: 'from_top'}]
  - let: {name: namespace, value: other}
  - include: {file: $(dirname)/b.launch.yaml}
""")
    ctx = Context(configurations={}, share=share)
    a, b = ros_format.read(top, ctx)
    assert a['namespace'] == '/top' and a['parameters']['mode'] == 'from_top'
    assert b['namespace'] == '/other' and 'name' not in b and 'node_name' not in b
    assert b['parameters'] == {} and b['respawn'] is False
    assert 'respawn_delay' not in b             # szn launch's default for a scene to use
    assert ctx.configurations['mode'] == 'from_top'      # includes are not scoped
    assert {'namespace', 'mode', 'use_sim_time'} <= ctx.declared


@pytest.mark.parametrize('text, message', [
    ('launch: []\nnodes: []\n', 'expected one root key'),
    ('ros: []\n', "root key must be 'launch'"),
    ('launch:\n  - group: []\n', "action 'group' is not one szn launch reads"),
    ('launch:\n  - node: {pkg: p, exec: e, if: $(var x)}\n', 'attribute if is not one'),
    ('launch:\n  - node: {pkg: p, exec: e, ros_args: -r a:=b}\n', 'attribute ros_args'),
    ('launch:\n  - node: {exec: e}\n', "missing 'pkg'"),
    # launch_yaml reads respawn as text: a YAML boolean is its TypeError
    ('launch:\n  - node: {pkg: p, exec: e, respawn: true}\n', 'respawn is read as text'),
    ('launch:\n  - node: {pkg: p, exec: e, respawn: maybe}\n', 'must be true or false'),
    ('launch:\n  - node: {pkg: p, exec: e, respawn: "2"}\n', 'must be true or false'),
    ('launch:\n  - node: {pkg: p, exec: e, respawn: ""}\n', 'must be true or false'),
    ('launch:\n  - node: {pkg: p, exec: e, respawn: "true", respawn_delay: 1}\n',
     'must be a YAML float'),
    ('launch:\n  - node: {pkg: p, exec: e, respawn: "true", respawn_delay: "1.0"}\n',
     'must be a YAML float'),
    ('launch:\n  - node: {pkg: p, exec: e, respawn: "true", respawn_delay: -1.0}\n',
     'must be finite and >= 0'),
    ('launch:\n  - node: {pkg: p, exec: e, output: true}\n', 'output must be a string'),
    ('launch:\n  - arg: {name: x, default: "", description: 3}\n',
     'description must be a string'),
    ('launch:\n  - node: {pkg: p, exec: e, param: [{name: a, value: [1, 2.0]}]}\n',
     'items of one type'),
    ('launch:\n  - node: {pkg: p, exec: e, param: [{name: a, value: [1, a]}]}\n',
     'items of one type'),
    ('launch:\n  - node: {pkg: p, exec: e, param: [{name: a, value: [[1]]}]}\n',
     'a scalar or a list of scalars'),
    ('launch:\n  - node: {pkg: p, exec: e, param: [{name: a, value: null}]}\n',
     'a parameter value is a scalar'),
    ('launch:\n  - arg: {name: x, default: false}\n', 'default must be a string'),
    ('launch:\n  - node: {pkg: p, exec: e, param: [{name: a, value: 1}, {from: /f.yaml}]}\n',
     'parameter file after a single value'),
    ('launch:\n  - node: {pkg: p, exec: e, param: [{from: config/f.yaml}]}\n',
     'is relative'),
    ('launch:\n  - node: {pkg: p, exec: e, param: [{name: a, param: [{name: b, value: 1}]}]}\n',
     'attribute param is not one'),
    ('launch:\n  - node: {pkg: p, exec: e, name: $(eval 1)}\n', r'\$\(eval\)'),
    ('launch:\n  - node: {pkg: p, exec: e, name: $(var missing)}\n',
     "no launch argument 'missing'"),
    ('launch:\n  - arg: {name: needed}\n', "'needed' has no default"),
    ('launch:\n  - include: {file: /nowhere/x.launch.yaml}\n', 'not found'),
    ('launch:\n  - include: {file: $(find-pkg-share pkg_z)/x.launch.yaml}\n',
     "package 'pkg_z' not found"),
    ('launch:\n  - node: {pkg: p, exec: e, remap: [{from: a}]}\n', 'expected from: A and to: B'),
])
def test_constructs_outside_the_subset_are_one_error_naming_them(
        tmp_path: Path, share, text: str, message: str) -> None:
    path = write(tmp_path, 'bad.launch.yaml', text)
    with pytest.raises(LaunchError, match=message) as info:
        load(path, share=share)
    assert '\n' not in str(info.value) and str(path) in str(info.value)


def test_an_include_error_names_both_files(tmp_path: Path, share) -> None:
    write(tmp_path, 'inner.launch.yaml', 'launch:\n  - timer: {period: 1.0}\n')
    outer = write(tmp_path, 'outer.launch.yaml',
                  'launch:\n  - include: {file: $(dirname)/inner.launch.yaml}\n')
    with pytest.raises(LaunchError, match=r'inner.launch.yaml: .*timer.*included by .*outer'):
        load(outer, share=share)


def test_a_scene_includes_standard_files_and_overrides_their_nodes(tmp_path: Path,
                                                                   share) -> None:
    write(tmp_path, 'a.launch.yaml', NODE_A)
    scene = write(tmp_path, 'scene.yaml', """
use_sim_time: true
include:
  - {file: a.launch.yaml, arg: {mode: 2.5}}
nodes:
  - {package: pkg_b, executable: node_b}
set:
  alpha: {count: 4}
node_options:
  alpha: {wait_for: [/topic], respawn_limit: 1}
""")
    spec = load(scene, share=share)
    alpha, node_b = spec.nodes                          # included nodes first
    assert alpha.parameters['use_sim_time'] is True     # the scene's use_sim_time passed
    assert alpha.parameters['mode'] == 2.5 and alpha.parameters['count'] == 4
    assert alpha.wait_for == ['/topic'] and alpha.respawn_limit == 1 and alpha.required
    assert alpha.respawn and alpha.respawn_delay == 2.5
    assert node_b.name == 'node_b' and node_b.node_name == ''   # scene nodes as before
    assert node_parameters(spec, node_b, None) == {'use_sim_time': True}
    with pytest.raises(LaunchError, match='launch arguments .* are for ROS 2 launch files'):
        load(scene, {'mode': 'x'}, share=share)
    bad = write(tmp_path, 'bad_scene.yaml', 'include: [a.launch.yaml]\nset: {beta: {x: 1}}\n')
    with pytest.raises(LaunchError, match="set: no node named 'beta'"):
        load(bad, share=share)


def test_szn_launch_prints_one_line_for_an_unread_construct(tmp_path: Path) -> None:
    path = write(tmp_path, 'x.launch.yaml', """
launch:
  - node: {pkg: szn_planner, exec: szn_mpc, launch-prefix: gdb -ex run --args}
""")
    proc = subprocess.run([sys.executable, '-m', 'szn_cli.main', 'launch', str(path),
                           '--print'], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and 'launch-prefix is not one szn launch reads' in lines[0]
    assert 'Traceback' not in proc.stderr

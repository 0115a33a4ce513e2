"""The packages' ROS 2 launch files (``<pkg>/launch/*.launch.yaml``, installed to
``share/<pkg>/launch``) and the scenes of `szn launch` (``szn_bringup/scenes/*.yaml``) that include
them: one description of the node graph for ``ros2 launch`` and `szn launch`.

- every node executable has its launch file, installed as written, plus the onboard
  graph (szn_planner) and the simulated world (szn_sim);
- every launch file keeps the real format's rules, checked here from the rules of the
  ``launch`` / ``launch_ros`` front ends (root key, the attributes of each action and
  their types, the substitution syntax), without the ``launch`` package, which is not on
  the package index this workspace installs from, and without `szn launch`'s reader;
- each scene starts exactly the nodes of the files it includes, with their parameter
  files, remappings, node names, namespaces and parameters (a scene only adds overrides
  with ``set``), i.e. what ``ros2 launch`` starts from the same files;
- `szn launch PACKAGE FILE NAME:=VALUE` on an installed launch file starts its nodes,
  named and namespaced as the file says, with their parameter files.
"""
from __future__ import annotations

import argparse
import os
import re
import signal
import subprocess
import time
from pathlib import Path

import pytest
from domains import domain as new_domain
import yaml

ROOT = Path(__file__).resolve().parents[1]
SCENES = sorted((ROOT / 'szn_bringup' / 'scenes').glob('*.yaml'))
NODE_PACKAGES = ('szn_perception', 'szn_planner', 'szn_lowlevel', 'szn_sim', 'szn_bringup')
LAUNCH_FILES = sorted(p for pkg in NODE_PACKAGES for p in (ROOT / pkg / 'launch').glob('*'))
GRAPHS = {
    ('szn_bringup', 'onboard.launch.yaml'): ['pedestrian_tracker', 'szn_prediction', 'szn_mpc'],
    ('szn_sim', 'world.launch.yaml'): ['digit_bridge', 'crowd_sim'],
}
ENV = {**os.environ, 'OMP_NUM_THREADS': '1'}

# The real format, as the Jazzy front ends parse it (launch 3.4.3, launch_ros 0.26.6; read
# from their sources and checked with them, docs/results.md "The launch files under the
# real ros2 launch"): launch_yaml's Entity.get_attr checks a YAML value's type without
# coercing it, and the type is str unless the parser asks for another; Action.parse reads
# if/unless, ExecuteProcess.parse and launch_ros Node.parse the node's keys; an unread key
# is an error. 'sub': a string the parser reads as a substitution template; 'text': a
# string read as is; 'list': a list of mappings (sub-entities); 'bool_text': a string
# (substituted) that launch coerces to a boolean when the node starts (respawn); 'bool',
# 'int', 'float': a YAML value of that type (float: >= 0).
COMMON = {'if': 'sub', 'unless': 'sub'}
REAL_ACTIONS: dict[str, dict[str, str]] = {
    'arg': {'name': 'text', 'default': 'sub', 'description': 'text', 'choice': 'list',
            **COMMON},
    'let': {'name': 'sub', 'value': 'sub', **COMMON},
    'include': {'file': 'sub', 'arg': 'list', **COMMON},
    'node': {'pkg': 'sub', 'exec': 'sub', 'name': 'sub', 'namespace': 'sub', 'args': 'sub',
             'ros_args': 'sub', 'exec_name': 'sub', 'node-name': 'sub', 'param': 'list',
             'remap': 'list', 'output': 'sub', 'respawn': 'bool_text',
             'respawn_delay': 'float', 'respawn_max_retries': 'int', 'launch-prefix': 'sub',
             'cwd': 'sub', 'on_exit': 'text', 'shell': 'bool', 'emulate_tty': 'bool',
             'sigterm_timeout': 'float', 'sigkill_timeout': 'float', 'env': 'list',
             **COMMON},
    'group': {'scoped': 'bool', 'forwarding': 'bool', 'keep': 'list', 'children': 'list',
              **COMMON},
}
REAL_ENTITIES = {
    ('node', 'param'): ({'from': 'sub', 'allow_substs': 'bool'},
                        {'name': 'sub', 'type': 'text', 'value': 'value', 'param': 'list'}),
    ('node', 'remap'): ({'from': 'sub', 'to': 'sub'},),
    ('node', 'env'): ({'name': 'sub', 'value': 'sub'},),
    ('include', 'arg'): ({'name': 'sub', 'value': 'sub'},),
    ('group', 'keep'): ({'name': 'sub', 'value': 'sub'},),
    ('arg', 'choice'): ({'value': 'text'},),
}


def launch_bool(text: str) -> bool | None:
    """What launch makes of a boolean attribute's text when the action runs
    (launch.utilities.type_utils.coerce_to_type(text, bool)): '1' / '0', else a YAML 1.1
    boolean; None where launch raises (ValueError: Cannot convert value)."""
    text = {'1': 'true', '0': 'false'}.get(text, text)
    try:
        value = yaml.safe_load(text) if text else None
    except yaml.YAMLError:
        return None
    return value if isinstance(value, bool) else None


# substitutions of launch and launch_ros in Jazzy -> (least, most) arguments
REAL_SUBSTITUTIONS = {'var': (1, 1), 'env': (1, 2), 'optenv': (1, 2), 'find-pkg-share': (1, 1),
                      'find-pkg-prefix': (1, 1), 'find-exec': (1, 1), 'dirname': (0, 0),
                      'filename': (0, 0), 'anon': (1, 1), 'eval': (1, 1), 'command': (1, 2),
                      'exec-in-pkg': (2, 2), 'parameter': (1, 1)}


def substitution_problems(text: str) -> list[str]:
    """What the front end's grammar rejects in a template: an unclosed or unknown $(...),
    a wrong argument count, a '$' or a quote outside $(...) without a backslash."""
    problems, i, depth, counts = [], 0, 0, []
    while i < len(text):
        if text[i] == '\\':
            i += 2
            continue
        if text.startswith('$(', i):
            name = re.match(r'[A-Za-z][A-Za-z0-9_-]*', text[i + 2:])
            if not name or name.group() not in REAL_SUBSTITUTIONS:
                problems.append(f'unknown substitution at {text[i:i + 20]!r}')
                return problems
            counts.append([name.group(), 0])
            depth += 1
            i += 2 + name.end()
            continue
        if depth and text[i] == ' ':
            counts[-1][1] += 1
        elif depth and text[i] == ')':
            name, n = counts.pop()
            least, most = REAL_SUBSTITUTIONS[name]
            if not least <= n <= most:
                problems.append(f'$({name}) with {n} arguments')
            depth -= 1
        elif not depth and text[i] in '$\'"':
            problems.append(f'unescaped {text[i]!r} in {text!r}')
        i += 1
    if depth:
        problems.append(f'unclosed $( in {text!r}')
    return problems


def value_problems(value, kind: str, where: str) -> list[str]:
    """A value against its attribute's kind in REAL_ACTIONS / REAL_ENTITIES."""
    if kind in ('sub', 'text'):
        if not isinstance(value, str):
            return [f'{where}: a string attribute holds {type(value).__name__} {value!r} '
                    '(launch_yaml does not coerce: quote it)']
        return [f'{where}: {p}' for p in substitution_problems(value)] if kind == 'sub' else []
    if kind == 'bool_text':
        if not isinstance(value, str):
            return [f'{where}: a string attribute holds {type(value).__name__} {value!r} '
                    "(launch_yaml reads it as text: quote it, 'true')"]
        if '$(' not in value and launch_bool(value) is None:
            return [f'{where}: launch cannot make a boolean of {value!r}']
        return [f'{where}: {p}' for p in substitution_problems(value)]
    if kind == 'bool':
        # a string passes launch_yaml's check and reaches the action as a (truthy) string
        return [] if isinstance(value, bool) else [f'{where}: expected a YAML boolean']
    if kind == 'int':
        return [] if isinstance(value, int) else [f'{where}: expected a YAML int']
    if kind == 'float':
        # an int fails launch_yaml's check, a string ExecuteProcess.parse's '< 0.0'
        return [] if isinstance(value, float) and value >= 0.0 else \
            [f'{where}: expected a YAML float >= 0']
    if kind == 'value':
        # a scalar, or a list whose items are one scalar type (launch's type check and
        # parse_if_substitutions refuse a mixed or nested list)
        items = value if isinstance(value, list) else [value]
        if not items or not all(type(v) is type(items[0]) and
                                isinstance(v, (bool, int, float, str)) for v in items):
            return [f'{where}: a parameter value is a scalar or a list of one scalar type']
        return [p for v in items if isinstance(v, str)
                for p in value_problems(v, 'sub', where)]
    if not (isinstance(value, list) and value and all(isinstance(e, dict) for e in value)):
        return [f'{where}: expected a non-empty list of mappings']
    return []


def format_problems(raw, path: Path) -> list[str]:
    """Every rule of the real format a launch file's document breaks."""
    if not path.name.endswith('.launch.yaml'):
        return [f'{path.name}: the YAML front end takes *.launch.yaml']
    if not isinstance(raw, dict) or list(raw) != ['launch']:
        return ["the document must be one root key 'launch' ('Expected only one root')"]
    if not isinstance(raw['launch'], list):
        return ["'launch' must hold a list of actions"]
    problems = []
    for i, entry in enumerate(raw['launch']):
        where = f'launch[{i}]'
        if not isinstance(entry, dict) or len(entry) != 1:
            problems.append(f'{where}: an action is a mapping with one key')
            continue
        (kind, attrs), = entry.items()
        if kind not in REAL_ACTIONS or not isinstance(attrs, dict):
            problems.append(f'{where}: no action {kind!r} with attributes')
            continue
        for key, value in attrs.items():
            if key not in REAL_ACTIONS[kind]:
                problems.append(f'{where}.{kind}: unknown attribute {key!r}')
                continue
            problems += value_problems(value, REAL_ACTIONS[kind][key], f'{where}.{kind}.{key}')
            shapes = REAL_ENTITIES.get((kind, key))
            for j, entity in enumerate(value if shapes and isinstance(value, list) else []):
                shape = next((s for s in shapes if set(entity) <= set(s)), None)
                if shape is None or not entity:
                    problems.append(f'{where}.{kind}.{key}[{j}]: attributes {sorted(entity)}')
                    continue
                for k, v in entity.items():
                    problems += value_problems(v, shape[k], f'{where}.{kind}.{key}[{j}].{k}')
        required = {'node': ('exec',), 'arg': ('name',), 'let': ('name', 'value'),
                    'include': ('file',)}.get(kind, ())
        problems += [f'{where}.{kind}: missing {k!r}' for k in required if k not in attrs]
    return problems


def source_share(text: str) -> str:
    """A template with $(find-pkg-share PKG) pointing at the package in this repository."""
    return re.sub(r'\$\(find-pkg-share ([a-z_]+)\)', lambda m: str(ROOT / m.group(1)), text)


def raw_nodes(path: Path) -> list[dict]:
    """The node entries of a launch file and its includes, read as plain YAML (with the
    package folders of this repository for $(find-pkg-share)), not by `szn launch`."""
    out = []
    for entry in yaml.safe_load(path.read_text())['launch']:
        (kind, attrs), = entry.items()
        if kind == 'node':
            out.append(attrs)
        elif kind == 'include':
            out += raw_nodes(Path(source_share(attrs['file'])))
    return out


def test_every_node_has_an_installed_launch_file_and_the_graphs_have_theirs() -> None:
    from szn_cli.run_cmd import executables
    for pkg in NODE_PACKAGES:
        share = ROOT / 'install' / pkg / 'share' / pkg / 'launch'
        for exe in sorted(executables(pkg)):
            path = ROOT / pkg / 'launch' / f'{exe}.launch.yaml'
            assert path.is_file(), f'{pkg} node {exe} has no {path.relative_to(ROOT)}'
            assert [(n['pkg'], n['exec']) for n in raw_nodes(path)] == [(pkg, exe)]
        for path in (ROOT / pkg / 'launch').glob('*.launch.yaml'):
            installed = share / path.name
            assert installed.is_file(), f'{path.name} is not installed to {share}'
            assert installed.read_bytes() == path.read_bytes(), f'{installed} is stale'
    for (pkg, name), nodes in GRAPHS.items():
        assert [n['exec'] for n in raw_nodes(ROOT / pkg / 'launch' / name)] == nodes


@pytest.mark.parametrize('path', LAUNCH_FILES, ids=lambda p: p.name)
def test_launch_files_keep_the_real_formats_rules(path: Path) -> None:
    raw = yaml.safe_load(path.read_text())
    assert format_problems(raw, path) == []
    for node in raw_nodes(path):
        # the parameter files come first (szn launch passes single values after them)
        kinds = ['from' in p for p in node.get('param', [])]
        assert kinds == sorted(kinds, reverse=True), node['exec']
        for param in node.get('param', []):
            if 'from' in param:
                assert Path(source_share(param['from'])).is_file(), param['from']
            elif isinstance(param['value'], str) and '$(' not in param['value']:
                # plain text stays a string to launch_ros: never write a number so
                assert isinstance(yaml.safe_load(param['value']), str), param
    for entry in raw['launch']:
        if 'include' in entry:
            assert Path(source_share(entry['include']['file'])).is_file()


@pytest.mark.parametrize('text, expected', [
    ('description: x\nnodes: []\n', "one root key 'launch'"),        # a szn scene
    ('launch:\n  - arg: {name: a, default: false}\n', 'a string attribute holds bool'),
    # launch 3.4.3: "Attribute 'respawn' of Entity 'node' expected to be of type str"
    ('launch:\n  - node: {exec: e, respawn: true}\n', 'a string attribute holds bool'),
    ('launch:\n  - node: {exec: e, respawn: maybe}\n', 'launch cannot make a boolean'),
    ('launch:\n  - node: {exec: e, respawn_delay: 1}\n', 'expected a YAML float'),
    ('launch:\n  - node: {exec: e, respawn_delay: "1.0"}\n', 'expected a YAML float'),
    ('launch:\n  - node: {exec: e, output: true}\n', 'a string attribute holds bool'),
    ('launch:\n  - include: {file: f, let: [{name: a, value: b}]}\n',
     "unknown attribute 'let'"),
    ('launch:\n  - node: {exec: e, param: [{name: a, value: [1, 2.0]}]}\n', 'one scalar type'),
    ('launch:\n  - node: {exec: e, executable: x}\n', "unknown attribute 'executable'"),
    ('launch:\n  - node: {exec: $(var a}\n', 'unclosed $('),
    ('launch:\n  - node: {exec: $(find-package-share a)}\n', 'unknown substitution'),
    ('launch:\n  - node: {exec: e, remap: [{from: a, into: b}]}\n', "attributes ['from', 'into']"),
    ('launch:\n  - include: {file: "$(var a) \'b\'"}\n', "unescaped \"'\""),
    ('launch:\n  - node: {pkg: p}\n', "missing 'exec'"),
])
def test_the_format_check_finds_what_the_real_format_rejects(text: str, expected: str) -> None:
    problems = format_problems(yaml.safe_load(text), Path('x.launch.yaml'))
    assert any(expected in p for p in problems), problems


def test_installed_launch_files_parse_in_the_real_front_end() -> None:
    """The decisive check where the real tools are there (an apt install of Jazzy; the
    wheels of `make setup` have no launch package, so CI skips it): launch_yaml's parser
    reads every installed file (Node.parse type-checks each attribute) and launch makes a
    boolean of every respawn, as ``ros2 launch`` does before it starts a node."""
    pytest.importorskip('launch_ros.actions', reason='the launch / launch_ros packages of '
                        'ROS 2 are not installed here (not on the package index of make setup)')
    from launch.frontend import Parser
    from launch.utilities.type_utils import coerce_to_type
    for path in LAUNCH_FILES:
        pkg = path.parent.parent.name
        installed = ROOT / 'install' / pkg / 'share' / pkg / 'launch' / path.name
        root, parser = Parser.load(str(installed))
        parser.parse_description(root)         # includes are parsed as files of their own
    for path in LAUNCH_FILES:
        for node in raw_nodes(path):
            if '$(' not in node.get('respawn', '$('):
                # what ExecuteLocal.prepare does with it (a ValueError if it cannot)
                assert isinstance(coerce_to_type(node['respawn'], bool), bool)


def scene_chain(path: Path) -> list[dict]:
    """A scene and the scenes it extends, the scene first, as plain YAML."""
    raw = yaml.safe_load(path.read_text())
    return [raw] + (scene_chain(path.parent / raw['extends']) if 'extends' in raw else [])


def argvs(spec) -> dict[str, list[str]]:
    """The command line of each node of a spec, as `szn launch` starts it."""
    from szn_cli.launch_cmd import build_children
    args = argparse.Namespace(viewer=None, only=None, exclude=None, record=None)
    children, _ = build_children(spec, args, {})
    return {c.name: c.argv for c in children}


def split(argv: list[str]) -> tuple[list[str], list[str], dict[str, str]]:
    """(parameter files, remap rules, -p values) of a command line."""
    files, remaps, params = [], [], {}
    for flag, value in zip(argv, argv[1:]):
        if flag == '--params-file':
            files.append(value)
        elif flag == '-r':
            remaps.append(value)
        elif flag == '-p':
            name, _, text = value.partition(':=')
            params[name] = text
    return files, remaps, params


@pytest.mark.parametrize('scene', SCENES, ids=lambda p: p.stem)
def test_a_scene_starts_the_nodes_of_the_launch_files_it_includes(scene: Path) -> None:
    from szn_cli.launch.spec import load
    chain = scene_chain(scene)
    assert not any('nodes' in raw for raw in chain), \
        f'{scene.name} lists nodes itself: include the packages\' launch files instead'
    raw = next(raw for raw in chain if 'include' in raw)
    use_sim_time = next(raw['use_sim_time'] for raw in chain if 'use_sim_time' in raw)
    spec = load(scene)
    started = argvs(spec)
    # what ros2 launch starts from the included files, with the arguments the scene gives
    standard: dict[str, list[str]] = {}
    sources: list[dict] = []
    for entry in raw['include']:
        file = entry if isinstance(entry, str) else entry['file']
        pkg, _, rel = file[len('package://'):].partition('/')
        path = ROOT / 'install' / pkg / 'share' / pkg / rel
        args = {'use_sim_time': str(use_sim_time).lower()}
        if isinstance(entry, dict):
            args.update({k: str(v) for k, v in entry.get('arg', {}).items()})
        standard.update(argvs(load(path, args)))
        sources += raw_nodes(ROOT / pkg / rel)
    assert list(started) == list(standard), 'the scene starts other nodes'
    assert [(n.package, n.executable) for n in spec.nodes] == \
        [(n['pkg'], n['exec']) for n in sources]
    overridden = {name: set(params) for raw in chain for name, params in
                  (raw.get('set') or {}).items()}
    if spec.scenario:
        overridden.setdefault(spec.crowd_node, set()).add('scenario')
    for name, argv in started.items():
        files, remaps, params = split(argv)
        want_files, want_remaps, want_params = split(standard[name])
        assert argv[0] == standard[name][0], name
        assert files == want_files and remaps == want_remaps, name
        source = next(n for n in sources if n['exec'] == standard[name][0].rsplit('/', 1)[1])
        assert [Path(f).name for f in files] == \
            [Path(p['from']).name for p in source['param'] if 'from' in p]
        for param, value in want_params.items():
            if param not in overridden.get(name, set()):
                assert params.get(param) == value, f'{name}: {param}'
        assert set(params) - set(want_params) <= overridden.get(name, set()), name
        node = spec.node(name)
        options = {k for raw in chain for k in (raw.get('node_options') or {}).get(name, {})}
        if 'respawn' not in options:
            assert node.respawn == launch_bool(source.get('respawn', 'false')), name


def node_names(node, wanted: set[str], timeout: float) -> set[str]:
    """The fully qualified node names of the graph once ``wanted`` are all in it (or at
    the timeout)."""
    deadline = time.monotonic() + timeout
    while True:
        names = {f'{ns.rstrip("/")}/{n}' for n, ns in node.get_node_names_and_namespaces()}
        if wanted <= names or time.monotonic() > deadline:
            return names
        time.sleep(0.2)


def test_szn_launch_starts_an_installed_launch_file_as_ros2_launch_would() -> None:
    import rclpy
    from rcl_interfaces.srv import GetParameters
    from rclpy.executors import SingleThreadedExecutor
    domain = new_domain()
    proc = subprocess.Popen(['szn', 'launch', 'szn_bringup', 'onboard.launch.yaml',
                             'namespace:=robot1', 'use_sim_time:=false', '--timeout', '120',
                             '--domain-id', str(domain), '--color', 'never'],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            env=ENV)
    context = rclpy.Context()
    rclpy.init(context=context, domain_id=domain)
    try:
        node = rclpy.create_node('launch_file_probe', context=context)
        wanted = {'/robot1/pedestrian_tracker', '/robot1/szn_prediction', '/robot1/szn_mpc'}
        assert wanted <= node_names(node, wanted, 90.0)
        # the parameter file applies under the namespace; use_sim_time is the argument's
        client = node.create_client(GetParameters, '/robot1/szn_mpc/get_parameters')
        assert client.wait_for_service(timeout_sec=20.0)
        future = client.call_async(GetParameters.Request(names=['mode', 'use_sim_time']))
        executor = SingleThreadedExecutor(context=context)
        executor.add_node(node)
        executor.spin_until_future_complete(future, timeout_sec=20.0)
        mode, use_sim_time = future.result().values
        assert mode.string_value == 'decoupled' and use_sim_time.bool_value is False
        executor.shutdown()
        node.destroy_node()
    finally:
        rclpy.shutdown(context=context)
        proc.send_signal(signal.SIGINT)
        out, _ = proc.communicate(timeout=60)
    assert proc.returncode == 130, out            # interrupted, no goal in the file
    assert 'ROS 2 launch file onboard.launch.yaml (3 nodes' in out
    assert 'Traceback' not in out

"""Launch files of `szn launch`: a YAML description of a node graph (ROS-free).

A launch file lists the nodes (package, executable, parameter files, parameter overrides,
remappings, respawn), the global ``use_sim_time``, the goal the launcher publishes and
the crowd scenario; see ``szn_bringup/scenes/paper_scene.yaml`` for a commented example::

    description: one line
    use_sim_time: true
    goal: {position: [6.0, 12.0], frame_id: world, tolerance: 0.5}
    scenario: paper_open_space        # crowd scenario: name (szn_sim) or path
    crowd_node: crowd_sim             # the node that gets `scenario` as a parameter
    viewer: {node: digit_bridge, parameter: viewer}
    record: [/mocap/pedestrians, /robot/lip_state, {topic: /robot/odom, max_rate: 20}]
    nodes:
      - package: szn_sim
        executable: digit_bridge
        name: digit_bridge            # log prefix and key of --only/--exclude
        parameter_files: [package://szn_sim/config/digit_bridge.yaml]
        parameters: {mode: lockstep, use_sim_time: false}
        remappings: {robot/odom: /sim/odom}
        namespace: ''
        respawn: false
        respawn_delay: 1.0            # [s], doubled after each quick failure
        respawn_limit: 3              # failures in a row (each < 10 s after the start)
        required: true                # its exit ends the launch (when not respawned)
        wait_for: [/mocap/pedestrians]  # start once these topics have a publisher

A scene takes its nodes from the ROS 2 launch files the packages install (the one
description of the graph that ``ros2 launch`` runs too, read by ``ros_format``) with
``include``, and lists only what is its own in ``nodes``::

    include:
      - package://szn_sim/launch/world.launch.yaml
      - {file: package://szn_bringup/launch/onboard.launch.yaml, arg: {namespace: ''}}

Each include is read with the scene's ``use_sim_time`` as the launch argument
``use_sim_time`` (unless its ``arg`` gives one) and one set of launch configurations for
all of the scene's includes, as one ROS 2 launch file including them would have; the
included nodes come first, in order, then ``nodes``.

A launch file may ``extends: other.yaml`` (relative to itself): it then takes the other
file's keys, replaces those it gives itself, ``set: {node: {param: value}}`` adds
parameter overrides to nodes of the base or of its includes and ``node_options: {node:
{respawn_delay: 4}}`` replaces node keys (``nodes`` or ``include`` replace the whole list).

Parameter files and includes are paths relative to the launch file, absolute paths, or
``package://<package>/<path>`` in the package's share directory. Nothing from a launch
file is executed: it names executables that the ament index lookup of ``szn run`` finds.

``load`` also reads a ROS 2 launch file (``*.launch.yaml``, root key ``launch``) on its
own, with launch arguments ``NAME:=VALUE``, as ``ros2 launch`` would start it.
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

from szn_cli.launch import ros_format
from szn_util.safe_yaml import YamlFileError, clip, load_yaml, short

NODE_KEYS = {'package', 'executable', 'name', 'node_name', 'parameter_files', 'parameters',
             'remappings', 'namespace', 'respawn', 'respawn_delay', 'respawn_limit',
             'required', 'args', 'wait_for'}
TOP_KEYS = {'description', 'use_sim_time', 'goal', 'scenario', 'crowd_node', 'viewer',
            'record', 'nodes', 'include', 'duration', 'extends', 'set', 'node_options'}


class LaunchError(ValueError):
    """A launch file that cannot be used; the message says what and where."""


@dataclass
class NodeSpec:
    """One process of the graph."""

    package: str
    executable: str
    name: str                       # log prefix, key of --only / --exclude / --set
    node_name: str = ''             # ROS node name (-r __node:=); '' keeps the node's own
    parameter_files: list[str] = field(default_factory=list)
    parameters: dict[str, Any] = field(default_factory=dict)
    remappings: dict[str, str] = field(default_factory=dict)
    namespace: str = ''
    respawn: bool = False
    respawn_delay: float = 1.0      # [s] wall time between an exit and the restart
    respawn_limit: int = 3          # quick failures in a row that are still respawned
    required: bool = True
    args: list[str] = field(default_factory=list)
    wait_for: list[str] = field(default_factory=list)   # topics that must have a publisher


@dataclass
class Goal:
    """The navigation goal published on /goal_pose (x, y [m] in frame_id)."""

    x: float
    y: float
    frame_id: str = 'world'
    tolerance: float = 0.5          # the robot within this of the goal has reached it [m]


@dataclass
class LaunchSpec:
    """A parsed launch file."""

    path: Path
    description: str
    nodes: list[NodeSpec]
    use_sim_time: bool = False
    goal: Goal | None = None
    scenario: str = ''
    crowd_node: str = 'crowd_sim'
    viewer_node: str = ''
    viewer_parameter: str = 'viewer'
    record_topics: list[str] = field(default_factory=list)
    record_rates: dict[str, float] = field(default_factory=dict)   # topic -> max [Hz]
    duration: float = math.inf      # default --duration [s of the graph clock]
    # a scene gives every node use_sim_time; a ROS 2 launch file gives what it says
    use_sim_time_to_every_node: bool = True
    warnings: list[str] = field(default_factory=list)

    def node(self, name: str) -> NodeSpec | None:
        """The node with this name, or None."""
        return next((n for n in self.nodes if n.name == name), None)

    def select(self, only: list[str] | None, exclude: list[str] | None) -> list[NodeSpec]:
        """The nodes to start: ``only`` these names (all if None) minus ``exclude``."""
        names = {n.name for n in self.nodes}
        unknown = sorted((set(only or []) | set(exclude or [])) - names)
        if unknown:
            raise LaunchError(f'no node named {", ".join(unknown)} in {self.path} '
                              f'(nodes: {", ".join(n.name for n in self.nodes)})')
        return [n for n in self.nodes
                if (only is None or n.name in only) and n.name not in (exclude or [])]


def _expect(value, kind, where: str):
    if not isinstance(value, kind):
        names = kind.__name__ if isinstance(kind, type) else '/'.join(k.__name__ for k in kind)
        raise LaunchError(f'{where}: expected {names}, got {type(value).__name__} '
                          f'({short(value)})')
    return value


def _keys(keys) -> str:
    """Unknown keys for an error message (each and the list cut short)."""
    return clip(', '.join(short(k, 40).strip("'") for k in sorted(keys, key=str)), 120)


def _node(raw, index: int) -> NodeSpec:
    where = f'nodes[{index}]'
    _expect(raw, dict, where)
    extra = set(raw) - NODE_KEYS
    if extra:
        raise LaunchError(f'{where}: unknown keys {_keys(extra)} '
                          f'(allowed: {", ".join(sorted(NODE_KEYS))})')
    for key in ('package', 'executable'):
        if key not in raw:
            raise LaunchError(f'{where}: missing {key!r}')
    spec = NodeSpec(
        package=_expect(raw['package'], str, f'{where}.package'),
        executable=_expect(raw['executable'], str, f'{where}.executable'),
        name=_expect(raw.get('name', raw['executable']), str, f'{where}.name'),
        node_name=_expect(raw.get('node_name', ''), str, f'{where}.node_name'),
        parameter_files=[_expect(f, str, f'{where}.parameter_files')
                         for f in _expect(raw.get('parameter_files', []), list,
                                          f'{where}.parameter_files')],
        parameters=dict(_expect(raw.get('parameters', {}) or {}, dict,
                                f'{where}.parameters')),
        remappings={str(k): str(v) for k, v in
                    _expect(raw.get('remappings', {}) or {}, dict,
                            f'{where}.remappings').items()},
        namespace=_expect(raw.get('namespace', ''), str, f'{where}.namespace'),
        respawn=_expect(raw.get('respawn', False), bool, f'{where}.respawn'),
        respawn_delay=float(_expect(raw.get('respawn_delay', 1.0), (int, float),
                                    f'{where}.respawn_delay')),
        respawn_limit=_expect(raw.get('respawn_limit', 3), int, f'{where}.respawn_limit'),
        required=_expect(raw.get('required', True), bool, f'{where}.required'),
        args=[str(a) for a in _expect(raw.get('args', []), list, f'{where}.args')],
        wait_for=[_expect(t, str, f'{where}.wait_for') for t in
                  _expect(raw.get('wait_for', []), list, f'{where}.wait_for')])
    if not 0 <= spec.respawn_delay < math.inf:
        raise LaunchError(f'{where}.respawn_delay must be >= 0 [s]')
    if spec.respawn_limit < 0 or isinstance(spec.respawn_limit, bool):
        raise LaunchError(f'{where}.respawn_limit must be an integer >= 0')
    return spec


def _goal(raw) -> Goal | None:
    if raw is None:
        return None
    _expect(raw, dict, 'goal')
    pos = _expect(raw.get('position'), list, 'goal.position')
    if len(pos) != 2 or not all(isinstance(v, (int, float)) and math.isfinite(v)
                                for v in pos):
        raise LaunchError(f'goal.position must be two finite numbers [x, y] [m], got {short(pos)}')
    tol = float(_expect(raw.get('tolerance', 0.5), (int, float), 'goal.tolerance'))
    if not tol > 0:
        raise LaunchError('goal.tolerance must be > 0 [m]')
    return Goal(float(pos[0]), float(pos[1]),
                _expect(raw.get('frame_id', 'world'), str, 'goal.frame_id'), tol)


def ament_share(pkg: str) -> Path:
    """A package's share directory from the ament index; LaunchError if it is not there."""
    from ament_index_python.packages import PackageNotFoundError, \
        get_package_share_directory
    try:
        return Path(get_package_share_directory(pkg))
    except (PackageNotFoundError, ValueError):
        raise LaunchError(f'package {pkg!r} not found in the ament index (is the workspace '
                          'built and sourced?)') from None


def _read(path: Path):
    try:
        return load_yaml(path)
    except YamlFileError as exc:
        raise LaunchError(str(exc)) from None


def is_ros_launch(raw) -> bool:
    """Whether a file's document is a ROS 2 launch file (its root key ``launch``)."""
    return isinstance(raw, dict) and ros_format.ROOT in raw


def _includes(raw, path: Path, share: Callable[[str], Path], use_sim_time) -> list[dict]:
    """The node mappings of a scene's ``include`` list (see the module docstring)."""
    ctx = ros_format.Context(configurations={}, share=share)
    nodes: list[dict] = []
    for i, entry in enumerate(_expect(raw, list, f'{path}: include')):
        where = f'{path}: include[{i}]'
        if isinstance(entry, str):
            entry = {'file': entry}
        _expect(entry, dict, where)
        extra = set(entry) - {'file', 'arg'}
        if extra or 'file' not in entry:
            raise LaunchError(f'{where}: expected a file, or {{file: FILE, arg: {{NAME: '
                              'VALUE}}}}')
        file = resolve_file(_expect(entry['file'], str, f'{where}.file'), path.parent, share,
                            what='included launch file')
        args = dict(_expect(entry.get('arg', {}) or {}, dict, f'{where}.arg'))
        if use_sim_time is not None:
            args.setdefault('use_sim_time', use_sim_time)
        try:
            for name, value in args.items():
                ctx.configurations[str(name)] = ros_format.configuration_text(value)
            nodes += ros_format.read(file, ctx)
        except ros_format.FormatError as exc:
            raise LaunchError(f'{exc} (included by {where})' if exc.located
                              else f'{where}: {exc}') from None
    return nodes


def _raw(path: Path, share: Callable[[str], Path], seen: tuple[Path, ...] = ()) -> dict:
    """The scene's mapping with ``extends``, ``include`` and ``set`` resolved."""
    if path.resolve() in seen:
        raise LaunchError(f'{path}: extends itself (through {", ".join(map(str, seen))})')
    raw = _read(path)
    _expect(raw, dict, str(path))
    if is_ros_launch(raw):
        raise LaunchError(f'{path}: a ROS 2 launch file cannot be extended; include it')
    extra = set(raw) - TOP_KEYS
    if extra:
        raise LaunchError(f'{path}: unknown keys {_keys(extra)} '
                          f'(allowed: {", ".join(sorted(TOP_KEYS))})')
    own = {k: v for k, v in raw.items()
           if k not in ('extends', 'set', 'node_options', 'include')}
    if 'extends' in raw:
        base_path = path.parent / _expect(raw['extends'], str, f'{path}: extends')
        merged = {**_raw(base_path, share, seen + (path.resolve(),)), **own}
    elif ('set' in raw or 'node_options' in raw) and 'include' not in raw:
        raise LaunchError(f'{path}: set and node_options need extends or include')
    else:
        merged = own
    if 'include' in raw:
        merged['nodes'] = _includes(raw['include'], path, share, merged.get('use_sim_time')) \
            + list(_expect(raw.get('nodes', []) or [], list, 'nodes'))
    if 'set' not in raw and 'node_options' not in raw:
        return merged
    sets = _expect(raw.get('set', {}) or {}, dict, f'{path}: set')
    nodes = [dict(n) for n in _expect(merged.get('nodes'), list, 'nodes')]
    by_name = {n.get('name', n.get('executable')): n for n in nodes if isinstance(n, dict)}
    for name, params in sets.items():
        if name not in by_name:
            raise LaunchError(f'{path}: set: no node named {short(name)} '
                              f'(nodes: {", ".join(map(str, by_name))})')
        by_name[name]['parameters'] = {**(by_name[name].get('parameters') or {}),
                                       **_expect(params, dict, f'{path}: set.{name}')}
    options = _expect(raw.get('node_options', {}) or {}, dict, f'{path}: node_options')
    for name, keys in options.items():
        if name not in by_name:
            raise LaunchError(f'{path}: node_options: no node named {short(name)}')
        by_name[name].update(_expect(keys, dict, f'{path}: node_options.{name}'))
    merged['nodes'] = nodes
    return merged


def _nodes(raw_nodes, path: Path) -> list[NodeSpec]:
    nodes = [_node(n, i) for i, n in enumerate(_expect(raw_nodes, list, 'nodes'))]
    if not nodes:
        raise LaunchError(f'{path}: no nodes')
    names = [n.name for n in nodes]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise LaunchError(f'{path}: node names must be unique ({", ".join(dup)} repeated; '
                          "set 'name')")
    return nodes


def load(path: str | Path, arguments: dict[str, str] | None = None,
         share: Callable[[str], Path] | None = None) -> LaunchSpec:
    """Read and check a scene, or a ROS 2 launch file with its launch ``arguments``;
    LaunchError with the offending key on any problem. ``share(pkg)`` finds a package's
    share directory (default: the ament index)."""
    path = Path(path)
    share = share or ament_share
    if str(path).endswith(ros_format.SUFFIX) or is_ros_launch(_read(path)):
        return load_ros(path, arguments or {}, share)
    if arguments:
        given = ', '.join(f'{k}:={v}' for k, v in arguments.items())
        raise LaunchError(f'launch arguments ({clip(given, 80)}) are for ROS 2 launch files; '
                          f'{path} is a scene: use --set NODE.PARAM=VALUE')
    raw = _raw(path, share)
    nodes = _nodes(raw.get('nodes'), path)
    viewer = _expect(raw.get('viewer', {}) or {}, dict, 'viewer')
    duration = raw.get('duration', None)
    topics, rates = _record(raw.get('record', []) or [])
    return LaunchSpec(
        path=path, description=str(raw.get('description', '')), nodes=nodes,
        use_sim_time=_expect(raw.get('use_sim_time', False), bool, 'use_sim_time'),
        goal=_goal(raw.get('goal')),
        scenario=_expect(raw.get('scenario', '') or '', str, 'scenario'),
        crowd_node=_expect(raw.get('crowd_node', 'crowd_sim'), str, 'crowd_node'),
        viewer_node=_expect(viewer.get('node', ''), str, 'viewer.node'),
        viewer_parameter=_expect(viewer.get('parameter', 'viewer'), str, 'viewer.parameter'),
        record_topics=topics, record_rates=rates,
        duration=math.inf if duration is None else float(
            _expect(duration, (int, float), 'duration')))


def load_ros(path: Path, arguments: dict[str, str],
             share: Callable[[str], Path]) -> LaunchSpec:
    """A ROS 2 launch file as ``ros2 launch FILE NAME:=VALUE ...`` would start it: its
    nodes, and the graph on sim time when its ``use_sim_time`` argument says so."""
    ctx = ros_format.Context(configurations=dict(arguments), share=share)
    try:
        raw_nodes = ros_format.read(path, ctx)
    except ros_format.FormatError as exc:
        raise LaunchError(str(exc) if exc.located else f'{path}: {exc}') from None
    use_sim_time = ros_format.configuration_bool(ctx.configurations.get('use_sim_time',
                                                                        'false'))
    if use_sim_time is None:
        raise LaunchError(f'use_sim_time:={ctx.configurations["use_sim_time"]}: expected '
                          'true or false')
    unknown = sorted(set(arguments) - ctx.declared)
    return LaunchSpec(
        path=path, description=f'ROS 2 launch file {path.name}',
        nodes=_nodes(raw_nodes, path), use_sim_time=use_sim_time,
        use_sim_time_to_every_node=False,
        warnings=[f'launch argument {name!r} is declared by no file it reads '
                  f'(declared: {", ".join(sorted(ctx.declared)) or "none"})'
                  for name in unknown])


def _record(raw) -> tuple[list[str], dict[str, float]]:
    """The ``record`` list: topic names, or ``{topic: NAME, max_rate: HZ}`` for a topic
    written at most HZ times a second (the robot's 500 Hz odometry)."""
    topics: list[str] = []
    rates: dict[str, float] = {}
    for i, entry in enumerate(_expect(raw, list, 'record')):
        where = f'record[{i}]'
        if isinstance(entry, dict):
            extra = set(entry) - {'topic', 'max_rate'}
            if extra or 'topic' not in entry:
                raise LaunchError(f'{where}: expected {{topic: NAME, max_rate: HZ}}')
            name = _expect(entry['topic'], str, f'{where}.topic')
            hz = _expect(entry.get('max_rate', math.inf), (int, float), f'{where}.max_rate')
            if not hz > 0 or isinstance(hz, bool):
                raise LaunchError(f'{where}.max_rate must be > 0 [Hz]')
            if math.isfinite(hz):
                rates[name] = float(hz)
        else:
            name = _expect(entry, str, where)
        topics.append(name)
    return topics, rates


def resolve_file(name: str, base: Path, share: Callable[[str], Path],
                 what: str = 'parameter file') -> Path:
    """A file a launch file names: ``package://pkg/rel``, absolute, or relative to the
    launch file's folder ``base``. ``share(pkg)`` gives a package's share directory."""
    if name.startswith('package://'):
        pkg, _, rel = name[len('package://'):].partition('/')
        path = share(pkg) / rel
    else:
        path = Path(name) if Path(name).is_absolute() else base / name
    if not path.is_file():
        raise LaunchError(f'{what} {short(name)} not found ({clip(str(path), 120)})')
    return path


def node_parameters(spec: LaunchSpec, node: NodeSpec, viewer: bool | None,
                    scenario: str | None = None) -> dict[str, Any]:
    """Parameter overrides of one node: use_sim_time (a scene's, to every node), the
    scenario (crowd node), then the node's own ``parameters`` (which win), then the viewer
    switch."""
    out: dict[str, Any] = {'use_sim_time': spec.use_sim_time} \
        if spec.use_sim_time_to_every_node else {}
    scenario = spec.scenario if scenario is None else scenario
    if node.name == spec.crowd_node and scenario:
        out['scenario'] = scenario
    out.update(node.parameters)
    if viewer is not None and node.name == spec.viewer_node:
        out[spec.viewer_parameter] = viewer
    return out


def parameter_value(value: Any) -> str:
    """A parameter value as ``-p name:=VALUE`` text (YAML: a float keeps its decimal point,
    a list stays a list; NaN and inf in YAML's spelling)."""
    if isinstance(value, bool):
        return 'true' if value else 'false'
    if isinstance(value, float):
        if math.isnan(value):
            return '.nan'
        if math.isinf(value):
            return '.inf' if value > 0 else '-.inf'
        return repr(value)
    if isinstance(value, int):
        return str(value)
    if isinstance(value, str):
        return json.dumps(value)       # a quoted YAML string: '1' stays a string
    if isinstance(value, (list, tuple)):
        return '[' + ', '.join(parameter_value(v) for v in value) + ']'
    raise LaunchError(f'parameter value {short(value)}: only bool, int, float, str and lists')


def command_line(executable: Path, node: NodeSpec, parameter_files: list[Path],
                 parameters: dict[str, Any]) -> list[str]:
    """argv of a node: the executable, its args, then --ros-args with the parameter files,
    the overrides (``-p``, which win over every file), remappings, node name and
    namespace."""
    argv = [str(executable), *node.args, '--ros-args']
    for f in parameter_files:
        argv += ['--params-file', str(f)]
    for name, value in parameters.items():
        argv += ['-p', f'{name}:={parameter_value(value)}']
    for src, dst in node.remappings.items():
        argv += ['-r', f'{src}:={dst}']
    if node.node_name:
        argv += ['-r', f'__node:={node.node_name}']
    if node.namespace:
        argv += ['-r', f'__ns:={node.namespace}']
    return argv

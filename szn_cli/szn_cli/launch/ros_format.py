"""Reader of ROS 2 YAML launch files (``*.launch.yaml``, the ``launch_yaml`` front end with
``launch_ros``'s ``node``) for `szn launch`, which cannot use the ``launch`` package itself
(it is not on the package index this workspace installs from).

The packages install their node graphs as such files (``share/<pkg>/launch``), so
``ros2 launch szn_bringup onboard.launch.yaml`` works on an apt install of ROS 2; the
scenes in ``launch/`` include the same files, so the graph is described once. This module
reads the subset of the format those files use, with the meaning ``ros2 launch`` gives it,
and turns every ``node`` into the node mapping of a `szn launch` scene
(``szn_cli.launch.spec``). Anything outside the subset is a LaunchError naming the
construct, never a guess. The subset::

    launch:                                   # the one root key, a list of actions
      - arg: {name: N, default: 'TEXT', description: TEXT}   # default: a string
      - let: {name: N, value: 'TEXT'}
      - include:
          file: $(find-pkg-share pkg)/launch/other.launch.yaml
          arg: [{name: N, value: 'TEXT'}]
      - node:
          pkg: P
          exec: E
          name: N                             # the ROS node name (-r __node:=N)
          namespace: $(var namespace)         # relative: made absolute, as launch_ros does
          output: screen                      # accepted; szn launch prints every node
          args: 'TEXT'                        # command-line arguments before --ros-args
          respawn: 'true'                     # text: 'true' / 'false' (1 / 0, yes / no)
          respawn_delay: 1.0                  # a YAML float >= 0 [s]
          param:                              # files first, then single values
            - from: $(find-pkg-share pkg)/config/file.yaml
            - {name: use_sim_time, value: $(var use_sim_time)}
          remap: [{from: A, to: B}]

Every attribute has the type the real front end gives it (``ros_types``: launch_yaml
checks types and never coerces, so ``respawn: true`` is refused there and here, and
``respawn: 'true'`` is read). Substitutions: ``$(var N)``, ``$(find-pkg-share P)``,
``$(env N [DEFAULT])``, ``$(optenv N [DEFAULT])`` and ``$(dirname)`` (the folder of the
file being read).

Semantics kept from ``launch`` / ``launch_ros``:

- launch configurations are one mapping for the whole run: an include's ``arg`` values
  are evaluated where the include is and then set (they stay set after it, includes are
  not scoped); ``arg`` sets its default only where no value is set yet (command line or
  an including file); ``let`` always sets;
- a parameter ``value`` that is a YAML scalar keeps its YAML type; one that contains a
  substitution is substituted and then read as YAML (``$(var use_sim_time)`` with
  ``true`` is the boolean true); plain text stays a string;
- ``param`` entries are passed in their order, later ones winning; `szn launch` passes
  the files as ``--params-file`` and the values as ``-p`` after them, which is the same
  only while every ``from`` comes before every ``name``/``value``, so that is required;
- a node's ``name`` renames the node (``-r __node:=NAME``); the namespace is ``''`` (none)
  or made absolute (``robot1`` -> ``/robot1``, ``-r __ns:=/robot1``);
- ``respawn`` restarts the node after ``respawn_delay`` seconds (0 when not given).
  (A node without ``respawn`` keeps `szn launch`'s default delay of 1 s, for a scene
  that turns respawn on.)

`szn launch` adds to each node what the format has no words for, with its defaults:
``required: true`` (its exit ends the launch), ``respawn_limit: 3``; a scene may change
them and add ``wait_for`` (``node_options``).
"""
from __future__ import annotations

from pathlib import Path
from typing import Any

from szn_util.safe_yaml import YamlFileError, clip, load_yaml, loads_yaml, short

# the grammar and the typed attributes; re-exported, spec.py and the tests use them here
from szn_cli.launch.ros_types import (  # noqa: F401
    SUBSTITUTIONS, Context, FormatError, Sub, Template, boolean_text, command_line,
    configuration_bool, configuration_text, has_substitution, nonnegative_float,
    parse_template)

ROOT = 'launch'
SUFFIX = '.launch.yaml'
MAX_INCLUDE_DEPTH = 16
# the keys of each action this reader knows, with the real format's meaning
ACTION_KEYS: dict[str, set[str]] = {
    'arg': {'name', 'default', 'description'},
    'let': {'name', 'value'},
    'include': {'file', 'arg'},
    'node': {'pkg', 'exec', 'name', 'namespace', 'param', 'remap', 'respawn',
             'respawn_delay', 'output', 'args'},
}
OUTPUTS = {'screen', 'log', 'both', 'own_log'}


# ---------------------------------------------------------------------------------------
# the file and its actions

def actions(raw: Any) -> list[tuple[str, dict]]:
    """The root's actions as (type, attributes); FormatError unless the file is one
    ``launch`` key holding a list of one-key mappings."""
    if not isinstance(raw, dict) or len(raw) != 1:
        keys = ', '.join(map(str, raw)) if isinstance(raw, dict) else type(raw).__name__
        raise FormatError(f"expected one root key 'launch' (found {clip(keys, 80)}); "
                          "ros2 launch says 'Expected only one root' otherwise")
    (root, body), = raw.items()
    if root != ROOT:
        raise FormatError(f"the root key must be 'launch', not {short(root)}")
    if not isinstance(body, list):
        raise FormatError("'launch' must hold a list of actions (- node: ..., - arg: ...)")
    out = []
    for i, entry in enumerate(body):
        if not isinstance(entry, dict) or len(entry) != 1:
            raise FormatError(f'launch[{i}]: each action is a mapping with one key, its '
                              f'type (node, arg, include, let), got {short(entry)}')
        (kind, attrs), = entry.items()
        if kind not in ACTION_KEYS:
            raise FormatError(f'launch[{i}]: action {short(kind)} is not one szn launch '
                              f'reads (it reads {", ".join(ACTION_KEYS)})')
        if not isinstance(attrs, dict):
            raise FormatError(f'launch[{i}].{kind}: expected a mapping of attributes, got '
                              f'{short(attrs)}')
        extra = set(attrs) - ACTION_KEYS[kind]
        if extra:
            raise FormatError(f'launch[{i}].{kind}: attribute '
                              f'{", ".join(sorted(map(str, extra)))} is not one szn launch '
                              f'reads (it reads {", ".join(sorted(ACTION_KEYS[kind]))})')
        out.append((kind, attrs))
    return out


def _entities(attrs: dict, key: str, where: str, allowed: set[str]) -> list[dict]:
    """A list attribute of mappings (``param``, ``remap``, an include's ``arg``)."""
    value = attrs.get(key, [])
    if not isinstance(value, list) or not all(isinstance(e, dict) for e in value):
        raise FormatError(f'{where}.{key} must be a list of mappings, got {short(value)}')
    for j, entity in enumerate(value):
        extra = set(entity) - allowed
        if extra:
            raise FormatError(f'{where}.{key}[{j}]: attribute '
                              f'{", ".join(sorted(map(str, extra)))} is not one szn launch '
                              f'reads (it reads {", ".join(sorted(allowed))})')
    return value


def read(path: Path, ctx: Context) -> list[dict]:
    """The nodes of one launch file (and of the files it includes), in order, as scene
    node mappings; the actions run in order against ``ctx`` like ``ros2 launch`` runs
    them. LaunchError-ready FormatError messages carry the file."""
    if not str(path).endswith(SUFFIX):
        raise FormatError(f'{path}: szn launch reads ROS 2 launch files in the YAML format '
                          f'(*{SUFFIX}), not {path.name}', located=True)
    if ctx.depth > MAX_INCLUDE_DEPTH:
        raise FormatError(f'{path}: includes nested deeper than {MAX_INCLUDE_DEPTH} '
                          '(a file that includes itself?)', located=True)
    try:
        raw = load_yaml(path)
    except YamlFileError as exc:
        raise FormatError(str(exc), located=True) from None
    previous = ctx.file
    ctx.file = path
    nodes: list[dict] = []
    try:
        for i, (kind, attrs) in enumerate(actions(raw)):
            where = f'launch[{i}].{kind}'
            if kind == 'arg':
                _arg(attrs, where, ctx)
            elif kind == 'let':
                # let's name is a substitution template in launch, an arg's is not
                name = _name(attrs, where, ctx)
                ctx.configurations[name] = ctx.text(attrs.get('value'), f'{where}.value')
            elif kind == 'include':
                nodes += _include(attrs, where, ctx)
            else:
                nodes.append(_node(attrs, where, ctx))
    except FormatError as exc:
        if exc.located:
            raise
        raise FormatError(f'{path}: {exc}', located=True) from None
    finally:
        ctx.file = previous
    return nodes


def _name(attrs: dict, where: str, ctx: Context | None = None) -> str:
    """A ``name`` attribute: a non-empty string, substituted where ``ctx`` is given (``let``
    and an include's ``arg`` substitute it, ``arg`` reads it as is)."""
    name = attrs.get('name')
    if not isinstance(name, str) or not name:
        raise FormatError(f'{where}.name: expected a non-empty string, got {short(name)}')
    return ctx.text(name, f'{where}.name') if ctx else name


def _arg(attrs: dict, where: str, ctx: Context) -> None:
    name = _name(attrs, where)
    if not isinstance(attrs.get('description', ''), str):
        raise FormatError(f'{where}.description must be a string, got '
                          f'{short(attrs["description"])}')
    ctx.declared.add(name)
    if name in ctx.configurations:
        return
    if 'default' not in attrs:
        raise FormatError(f'launch argument {name!r} has no default and was not given '
                          f'({name}:=VALUE)')
    ctx.configurations[name] = ctx.text(attrs['default'], f'{where}.default')


def _include(attrs: dict, where: str, ctx: Context) -> list[dict]:
    if 'file' not in attrs:
        raise FormatError(f"{where}: missing 'file'")
    target = Path(ctx.text(attrs['file'], f'{where}.file'))
    if not target.is_absolute():
        raise FormatError(f'{where}.file {short(str(target))} is relative; ros2 launch '
                          'reads it against its working folder: start it with '
                          '$(find-pkg-share PKG) or $(dirname)')
    for j, entity in enumerate(_entities(attrs, 'arg', where, {'name', 'value'})):
        name = _name(entity, f'{where}.arg[{j}]', ctx)
        ctx.configurations[name] = ctx.text(entity.get('value'),
                                            f'{where}.arg[{j}].value')
    if not target.is_file():
        raise FormatError(f'{where}: included file {clip(str(target), 120)} not found')
    ctx.depth += 1
    try:
        return read(target, ctx)
    except FormatError as exc:
        raise FormatError(f'{exc} (included by {ctx.file}, {where})', located=True) from None
    finally:
        ctx.depth -= 1


SCALARS = (bool, int, float, str)


def _uniform(values: list, what: str) -> list:
    """A list parameter as launch_ros takes one: non-empty, every item one scalar type
    (launch's type check and ``parse_if_substitutions`` refuse a mixed list)."""
    if not values or not all(type(v) is type(values[0]) and isinstance(v, SCALARS)
                             for v in values):
        raise FormatError(f'{what}: a list parameter needs items of one type (bool, int, '
                          f'float or str), got {short(values)}')
    return values


def _parameter_value(value: Any, what: str, ctx: Context) -> Any:
    """A ``param`` value with launch_ros's meaning (see the module docstring)."""
    if isinstance(value, list):
        return _uniform([_parameter_item(v, what, ctx) for v in value], what)
    result = _parameter_item(value, what, ctx)
    return _uniform(result, what) if isinstance(result, list) else result


def _parameter_item(value: Any, what: str, ctx: Context) -> Any:
    """A scalar of a ``param`` value: YAML scalars keep their type, plain text stays text,
    text with a substitution is substituted and read as YAML (as launch_ros's
    ``evaluate_parameter_dict`` reads it: a scalar, or a list of one scalar type)."""
    if isinstance(value, SCALARS) and not isinstance(value, str):
        return value
    if not isinstance(value, str):
        raise FormatError(f'{what}: a parameter value is a scalar or a list of scalars, '
                          f'got {short(value)}')
    parts = parse_template(value)
    text = ctx.evaluate(parts)
    if not has_substitution(parts) or not text:
        return text
    try:
        loaded = loads_yaml(text, what)
    except YamlFileError as exc:
        raise FormatError(str(exc)) from None
    if not isinstance(loaded, (*SCALARS, list)):
        raise FormatError(f'{what}: {short(text)} reads as YAML {type(loaded).__name__}, '
                          'not a scalar or a list of scalars')
    return loaded


def _namespace(text: str) -> str:
    """launch_ros's node namespace: '' stays none, a relative one is made absolute."""
    ns = ('/' + text).rstrip('/') if not text.startswith('/') else text
    return '' if ns in ('', '/') else ns


def _node(attrs: dict, where: str, ctx: Context) -> dict:
    for key in ('pkg', 'exec'):
        if key not in attrs:
            raise FormatError(f"{where}: missing '{key}' (szn launch starts nodes of "
                              'packages only)')
    node: dict[str, Any] = {
        'package': ctx.text(attrs['pkg'], f'{where}.pkg'),
        'executable': ctx.text(attrs['exec'], f'{where}.exec'),
    }
    if 'name' in attrs:
        node['name'] = node['node_name'] = ctx.text(attrs['name'], f'{where}.name')
    node['namespace'] = _namespace(ctx.text(attrs.get('namespace', ''),
                                            f'{where}.namespace'))
    if 'output' in attrs and ctx.text(attrs['output'], f'{where}.output') not in OUTPUTS:
        raise FormatError(f'{where}.output must be one of {", ".join(sorted(OUTPUTS))}')
    if 'args' in attrs:
        node['args'] = command_line(attrs['args'], f'{where}.args', ctx)
    respawn = ('respawn' in attrs
               and boolean_text(attrs['respawn'], f'{where}.respawn', ctx))
    node['respawn'] = respawn
    if 'respawn_delay' in attrs or respawn:
        # launch restarts at once without a delay; a node the file does not respawn keeps
        # szn launch's default, for a scene that turns respawn on
        node['respawn_delay'] = nonnegative_float(attrs.get('respawn_delay', 0.0),
                                                  f'{where}.respawn_delay')
    files: list[str] = []
    parameters: dict[str, Any] = {}
    for j, entity in enumerate(_entities(attrs, 'param', where, {'from', 'name', 'value'})):
        what = f'{where}.param[{j}]'
        if 'from' in entity:
            if set(entity) != {'from'}:
                raise FormatError(f'{what}: from takes no name or value (name and from are '
                                  'exclusive)')
            if parameters:
                raise FormatError(f'{what}: a parameter file after a single value; '
                                  'szn launch passes the values after every file, so list '
                                  'the files first')
            path = Path(ctx.text(entity['from'], f'{what}.from'))
            if not path.is_absolute():
                raise FormatError(f'{what}.from {short(str(path))} is relative; start it '
                                  'with $(find-pkg-share PKG) or $(dirname)')
            files.append(str(path))
        elif 'name' in entity:
            if 'value' not in entity:
                raise FormatError(f'{what}: a name needs a value (nested param lists are '
                                  'not read by szn launch)')
            parameters[ctx.text(entity['name'], f'{what}.name')] = _parameter_value(
                entity['value'], f'{what}.value', ctx)
        else:
            raise FormatError(f'{what}: expected from: FILE or name: N with value: V')
    node['parameter_files'] = files
    node['parameters'] = parameters
    remappings: dict[str, str] = {}
    for j, entity in enumerate(_entities(attrs, 'remap', where, {'from', 'to'})):
        if set(entity) != {'from', 'to'}:
            raise FormatError(f'{where}.remap[{j}]: expected from: A and to: B')
        remappings[ctx.text(entity['from'], f'{where}.remap[{j}].from')] = ctx.text(
            entity['to'], f'{where}.remap[{j}].to')
    node['remappings'] = remappings
    return node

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
          respawn: true                       # a YAML boolean
          respawn_delay: 1.0                  # a YAML float [s]
          param:                              # files first, then single values
            - from: $(find-pkg-share pkg)/config/file.yaml
            - {name: use_sim_time, value: $(var use_sim_time)}
          remap: [{from: A, to: B}]

Substitutions: ``$(var N)``, ``$(find-pkg-share P)``, ``$(env N [DEFAULT])``,
``$(optenv N [DEFAULT])`` and ``$(dirname)`` (the folder of the file being read).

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

import os
import re
import shlex
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Mapping

from szn_util.safe_yaml import YamlFileError, clip, load_yaml, loads_yaml, short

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
# substitution name -> (least, most) arguments
SUBSTITUTIONS: dict[str, tuple[int, int]] = {
    'var': (1, 1), 'find-pkg-share': (1, 1), 'env': (1, 2), 'optenv': (1, 2),
    'dirname': (0, 0),
}
IDENTIFIER = re.compile(r'[A-Za-z][A-Za-z0-9_-]*')


class FormatError(ValueError):
    """A construct of a ROS 2 launch file that this reader does not read, or that the
    real format does not accept; the message names it, and the file once ``located``."""

    def __init__(self, message: str, located: bool = False) -> None:
        super().__init__(message)
        self.located = located


def _plural(n: int) -> str:
    return f'{n} argument' + ('' if n == 1 else 's')


# ---------------------------------------------------------------------------------------
# substitutions: $(name arg arg) with the launch front end's grammar (launch/frontend/
# grammar.lark): arguments are separated by one space, may be substitutions themselves or
# quoted text; outside $(...) a backslash escapes the next character, and quote characters
# and a '$' that does not open a substitution need one

@dataclass
class Sub:
    """One ``$(name args)``; each argument is a template (list of str and Sub)."""

    name: str
    args: list[list[str | Sub]] = field(default_factory=list)


Template = list  # of str and Sub


def parse_template(text: str) -> Template:
    """The parts of a substitution template, text and ``Sub``; FormatError on bad syntax
    or an unknown substitution."""
    parts, i = _parse_parts(text, 0, top=True)
    if i != len(text):
        raise FormatError(f'unexpected {text[i]!r} at character {i + 1} of {short(text)}')
    return parts


def _parse_parts(text: str, i: int, top: bool) -> tuple[Template, int]:
    """Text and substitutions from ``i`` up to the end (top level) or to the space or
    ')' that ends a substitution argument."""
    parts: Template = []
    buf: list[str] = []
    while i < len(text):
        c = text[i]
        if c == '\\' and i + 1 < len(text):
            buf.append(text[i + 1])
            i += 2
        elif text.startswith('$(', i):
            if buf:
                parts.append(''.join(buf))
                buf = []
            sub, i = _parse_sub(text, i)
            parts.append(sub)
        elif c == '$':
            raise FormatError(f"a '$' that opens no $(...) needs a backslash: {short(text)}")
        elif c in '\'"':
            if top:
                raise FormatError(f'a quote character needs a backslash: {short(text)}')
            end = text.find(c, i + 1)
            if end < 0:
                raise FormatError(f'unclosed quote in {short(text)}')
            if '$(' in text[i + 1:end]:
                raise FormatError(f'szn launch reads no substitution inside quotes: '
                                  f'{short(text)}')
            buf.append(text[i + 1:end])
            i = end + 1
        elif not top and c in ' ()':
            if c == '(':
                raise FormatError(f"an unescaped '(' in a substitution argument: "
                                  f'{short(text)}')
            break
        else:
            buf.append(c)
            i += 1
    if buf:
        parts.append(''.join(buf))
    return parts, i


def _parse_sub(text: str, i: int) -> tuple[Sub, int]:
    start = i
    i += 2
    match = IDENTIFIER.match(text, i)
    if not match:
        raise FormatError(f'a substitution needs a name after $( in {short(text)}')
    name = match.group()
    i = match.end()
    args: list[Template] = []
    while i < len(text) and text[i] == ' ':
        arg, i = _parse_parts(text, i + 1, top=False)
        if not arg:
            raise FormatError(f'an empty argument (two spaces?) in {short(text[start:])}')
        args.append(arg)
    if i >= len(text) or text[i] != ')':
        raise FormatError(f'unclosed $( in {short(text)}')
    if name not in SUBSTITUTIONS:
        raise FormatError(f'substitution $({name}) is not one szn launch reads '
                          f'(it reads {", ".join(f"$({n})" for n in SUBSTITUTIONS)})')
    least, most = SUBSTITUTIONS[name]
    if not least <= len(args) <= most:
        want = _plural(least) if least == most else f'{least} to {most} arguments'
        raise FormatError(f'$({name}) takes {want}, got {len(args)}: {short(text)}')
    return Sub(name, args), i + 1


def has_substitution(parts: Template) -> bool:
    """Whether a parsed template contains a substitution (its value is then read as YAML
    where a parameter value is concerned)."""
    return any(isinstance(p, Sub) for p in parts)


@dataclass
class Context:
    """What substitutions see: the launch configurations (one mapping for the whole run,
    as in ``launch``), the file being read, and how to find a package's share folder."""

    configurations: dict[str, str]
    share: Callable[[str], Path]
    environ: Mapping[str, str] = field(default_factory=lambda: os.environ)
    file: Path = Path('.')
    declared: set[str] = field(default_factory=set)
    depth: int = 0

    def evaluate(self, parts: Template) -> str:
        """A parsed template's text."""
        return ''.join(p if isinstance(p, str) else self._sub(p) for p in parts)

    def text(self, value: Any, what: str) -> str:
        """A string attribute (the format's ``str`` type), substituted."""
        if not isinstance(value, str):
            raise FormatError(f'{what} must be a string (quote it), got '
                              f'{type(value).__name__} {short(value)}')
        return self.evaluate(parse_template(value))

    def _sub(self, sub: Sub) -> str:
        args = [self.evaluate(a) for a in sub.args]
        if sub.name == 'var':
            if args[0] not in self.configurations:
                raise FormatError(f'$(var {args[0]}): no launch argument {args[0]!r} is '
                                  'set (declare it with arg, or pass NAME:=VALUE)')
            return self.configurations[args[0]]
        if sub.name == 'find-pkg-share':
            try:
                return str(self.share(args[0]))
            except (LookupError, ValueError) as exc:    # LaunchError is a ValueError
                raise FormatError(f'$(find-pkg-share {args[0]}): {exc}') from None
        if sub.name in ('env', 'optenv'):
            if args[0] in self.environ:
                return self.environ[args[0]]
            if len(args) == 2:
                return args[1]
            if sub.name == 'optenv':
                return ''
            raise FormatError(f'$(env {args[0]}): the environment variable is not set')
        return str(self.file.resolve().parent)      # dirname


def configuration_text(value: Any) -> str:
    """A launch configuration (always text in ``launch``) from a YAML value of a scene:
    booleans as ``true``/``false``, numbers and strings as written."""
    if isinstance(value, bool):
        return 'true' if value else 'false'
    if isinstance(value, (int, float, str)):
        return str(value)
    raise FormatError(f'a launch argument value must be a string, number or boolean, got '
                      f'{short(value)}')


def configuration_bool(text: str) -> bool | None:
    """A launch configuration read as a boolean the way launch conditions read one
    (true/false, 1/0, any case), or None."""
    low = text.strip().lower()
    return True if low in ('true', '1') else False if low in ('false', '0') else None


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
                ctx.configurations[_name(attrs, where)] = ctx.text(attrs.get('value'),
                                                                   f'{where}.value')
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


def _name(attrs: dict, where: str) -> str:
    name = attrs.get('name')
    if not isinstance(name, str) or not name:
        raise FormatError(f'{where}.name: expected a non-empty string, got {short(name)}')
    return name


def _arg(attrs: dict, where: str, ctx: Context) -> None:
    name = _name(attrs, where)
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
        name = _name(entity, f'{where}.arg[{j}]')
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


def _parameter_value(value: Any, what: str, ctx: Context) -> Any:
    """A ``param`` value with launch_ros's meaning (see the module docstring)."""
    if isinstance(value, list):
        return [_parameter_value(v, what, ctx) for v in value]
    if isinstance(value, bool) or isinstance(value, (int, float)):
        return value
    if not isinstance(value, str):
        raise FormatError(f'{what}: a parameter value is a scalar or a list of scalars, '
                          f'got {short(value)}')
    parts = parse_template(value)
    if not has_substitution(parts):
        return ctx.evaluate(parts)
    text = ctx.evaluate(parts)
    try:
        loaded = loads_yaml(text, what)
    except YamlFileError as exc:
        raise FormatError(str(exc)) from None
    return '' if loaded is None else loaded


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
        node['args'] = shlex.split(ctx.text(attrs['args'], f'{where}.args'))
    respawn = attrs.get('respawn', False)
    if not isinstance(respawn, bool):
        raise FormatError(f'{where}.respawn must be a YAML boolean (true / false; a string '
                          f'such as "false" is truthy to launch), got {short(respawn)}')
    node['respawn'] = respawn
    if 'respawn_delay' in attrs or respawn:
        # launch restarts at once without a delay; a node the file does not respawn keeps
        # szn launch's default, for a scene that turns respawn on
        delay = attrs.get('respawn_delay', 0.0)
        if not isinstance(delay, float) or not 0 <= delay < float('inf'):
            raise FormatError(f'{where}.respawn_delay must be a YAML float >= 0 [s] (1.0, '
                              f'not 1), got {short(delay)}')
        node['respawn_delay'] = delay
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

"""The attribute types of the ROS 2 launch front end (Jazzy: launch 3.4, launch_yaml 3.4,
launch_ros 0.26) as `szn launch`'s reader of YAML launch files (``ros_format``) applies
them: the substitution grammar, the launch configurations substitutions see, and the
typed attributes.

launch_yaml's ``Entity.get_attr`` checks a YAML value's type and never coerces it, and
every attribute is ``str`` unless its parser asks for another type. So, attribute by
attribute, as ``launch.actions.ExecuteProcess.parse``, ``launch_ros.actions.Node.parse``
and the ``arg`` / ``let`` / ``include`` parsers read them:

- text (a YAML string, substituted): ``pkg``, ``exec``, ``name``, ``namespace``,
  ``output``, ``args``, ``respawn``, a parameter's ``from`` and ``name``, a remap's
  ``from`` and ``to``, ``arg`` ``default``, ``let`` / include ``arg`` ``name`` and
  ``value``; ``arg`` ``name`` and ``description`` are strings read as is (escapes only);
- ``respawn`` is text that ``launch`` coerces to a boolean when the node starts
  (``coerce_to_type(text, bool)``): ``'1'`` / ``'0'``, else what YAML 1.1 reads as a
  boolean (``'true'``, ``'False'``, ``'yes'``, ``'off'``, ...); anything else is an
  error. A YAML boolean (``respawn: true``) is refused by the type check;
- ``respawn_delay`` is a YAML float (``1.0``; ``1`` is an int and refused, ``'1.0'``
  passes the check and then fails launch's ``< 0.0`` comparison), never negative;
- a parameter ``value`` is a scalar or a non-empty list of one scalar type (``ros_format``).

`szn launch` refuses a non-finite ``respawn_delay`` (``.inf`` / ``.nan``), which launch
would accept, rather than give it a meaning.
"""
from __future__ import annotations

import math
import os
import re
import shlex
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Mapping

from szn_util.safe_yaml import YamlFileError, loads_yaml, short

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
# typed attributes (what launch_yaml's get_attr checks and launch then makes of them)

def boolean_text(value: Any, what: str, ctx: Context) -> bool:
    """A boolean attribute that the real front end reads as text (``respawn``): the YAML
    value must be a string; its substituted text becomes a boolean as
    ``launch.utilities.type_utils.coerce_to_type(text, bool)`` makes it."""
    if not isinstance(value, str):
        raise FormatError(f"{what} is read as text by the launch front end: quote it "
                          f"('true' / 'false'), got {type(value).__name__} {short(value)}")
    text = ctx.text(value, what)
    # launch maps '1' / '0' first, then lets YAML decide (so 'yes' and 'Off' count too)
    text = {'1': 'true', '0': 'false'}.get(text, text)
    try:
        result = loads_yaml(text, what) if text else None
    except YamlFileError:
        result = None
    if not isinstance(result, bool):
        raise FormatError(f"{what} must be true or false (or 1 / 0), got {short(text)}")
    return result


def nonnegative_float(value: Any, what: str) -> float:
    """A float attribute (``respawn_delay``): a YAML float >= 0, as launch_yaml's type
    check and ExecuteProcess.parse's range check accept it, and finite."""
    if not isinstance(value, float):
        raise FormatError(f'{what} must be a YAML float >= 0 [s] (1.0, not 1 or "1.0"), '
                          f'got {type(value).__name__} {short(value)}')
    if not 0.0 <= value < math.inf:
        raise FormatError(f'{what} must be finite and >= 0 [s], got {short(value)}')
    return value


def command_line(value: Any, what: str, ctx: Context) -> list[str]:
    """A node's ``args`` as the arguments launch passes, split the way
    ``ExecuteProcess._parse_cmdline`` splits them: the text between substitutions is
    split like a shell (``shlex``), a substitution's value is never split, and a
    substitution joins the text it touches (``pre$(var a)post`` is one argument)."""
    if not isinstance(value, str):
        raise FormatError(f'{what} must be a string (quote it), got '
                          f'{type(value).__name__} {short(value)}')
    result: list[str] = []
    arg: list[str] = []

    def flush() -> None:
        # launch appends the pending argument even when it is empty: text that is only
        # spaces before a substitution gives an empty argument (' $(var b)' -> '', b)
        result.append(''.join(arg))
        arg.clear()

    for part in parse_template(value):
        if isinstance(part, Sub):
            arg.append(ctx.evaluate([part]))
            continue
        tokens = shlex.split(part)
        if not tokens:
            flush()
            continue
        if part[0].isspace() and arg:
            flush()
        arg.append(tokens[0])
        if len(tokens) > 1:
            flush()
            result.extend(tokens[1:-1])
            arg.append(tokens[-1])
        if part[-1].isspace():
            flush()
    if arg:
        result.append(''.join(arg))
    return result

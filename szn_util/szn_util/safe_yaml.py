"""Bounded YAML for the files users hand us (launch files, scenarios): yaml.safe_load with
limits, and every failure one short line.

Limits: the file's size, the nesting depth (PyYAML composes recursively, so 20,000
nested brackets ended in a RecursionError traceback), and no aliases at all (``*name``
references share one node many times: nine levels of ``[*a, *a, ...]`` expand to 1e9
entries, which took 2 GB and minutes to walk). Invalid UTF-8 is reported with its byte
offset. Error messages quote values through :func:`short`, never whole.
"""
from __future__ import annotations

from pathlib import Path

import yaml

MAX_BYTES = 1 << 20      # far above any hand-written launch file or scenario
MAX_DEPTH = 64           # nesting levels of mappings and lists


class YamlFileError(ValueError):
    """A YAML file that cannot be read within the limits; the message is one line."""


def clip(text: str, limit: int = 80) -> str:
    """``text`` cut to ``limit`` characters."""
    return text if len(text) <= limit else text[:limit - 3] + '...'


def short(value: object, limit: int = 80) -> str:
    """``repr(value)`` cut to ``limit`` characters (for error messages)."""
    return clip(repr(value), limit)


class _BoundedLoader(yaml.SafeLoader):
    """SafeLoader that refuses aliases and nesting deeper than MAX_DEPTH."""

    max_depth = MAX_DEPTH

    def __init__(self, stream) -> None:
        super().__init__(stream)
        self._depth = 0

    def compose_node(self, parent, index):
        if self.check_event(yaml.AliasEvent):
            event = self.peek_event()
            raise yaml.composer.ComposerError(
                None, None, f'aliases (*{clip(event.anchor, 40)}) are not allowed',
                event.start_mark)
        self._depth += 1
        try:
            if self._depth > self.max_depth:
                raise yaml.composer.ComposerError(
                    None, None, f'nested deeper than {self.max_depth} levels',
                    self.peek_event().start_mark)
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1


def load_yaml(path: str | Path, max_bytes: int = MAX_BYTES, max_depth: int = MAX_DEPTH):
    """The document of a YAML file (safe types only); YamlFileError naming the file and,
    where it applies, the line and column."""
    path = Path(path)
    try:
        with open(path, 'rb') as f:
            data = f.read(max_bytes + 1)
    except OSError as exc:
        raise YamlFileError(f'cannot read {path}: {exc.strerror or exc}') from None
    if len(data) > max_bytes:
        raise YamlFileError(f'{path} is larger than {max_bytes} bytes: not a file of ours')
    try:
        text = data.decode('utf-8')
    except UnicodeDecodeError as exc:
        raise YamlFileError(f'{path} is not UTF-8 text (byte {exc.start}: '
                            f'{data[exc.start:exc.start + 1]!r})') from None
    return loads_yaml(text, str(path), max_depth)


def loads_yaml(text: str, what: str = 'value', max_depth: int = MAX_DEPTH):
    """The document of YAML text under the same limits; YamlFileError naming ``what``."""
    loader = _BoundedLoader(text)
    loader.max_depth = max_depth
    try:
        return loader.get_single_data()
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        where = f' (line {mark.line + 1}, column {mark.column + 1})' if mark else ''
        problem = ' '.join(str(exc.problem or exc.context or 'invalid').split())
        raise YamlFileError(f'{what} is not valid YAML: {clip(problem, 120)}{where}') \
            from None
    except yaml.YAMLError as exc:
        raise YamlFileError(f'{what} is not valid YAML: {clip(str(exc), 120)}') from None
    except RecursionError:            # a construct deeper than Python's stack: refuse
        raise YamlFileError(f'{what} is nested too deeply') from None
    finally:
        loader.dispose()

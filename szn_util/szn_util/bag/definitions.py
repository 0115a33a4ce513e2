"""Message type names and their ``ros2msg`` definitions, from the ament index.

A bag stores, for every type, the full text of its ``.msg`` file followed by the text of
every message type it depends on, each introduced by a line of 80 ``=`` and
``MSG: pkg/Type`` (the layout rosbag2 writes and the mcap, Foxglove and rosbag2 readers
parse). The files come from ``share/<pkg>/msg/<Type>.msg`` of the interface packages
registered in the ament index (resource type ``rosidl_interfaces``); nothing is imported.
"""
from __future__ import annotations

import json
import re
from pathlib import Path

from ament_index_python.packages import get_resource

from szn_util.bag import BagError

# `pkg/msg/Type` or `pkg/Type`: ROS package names and message names, nothing else (this
# name comes from a bag or the graph and ends up in an import).
TYPE_NAME = re.compile(r'^([a-z][a-z0-9_]*)/(?:msg/)?([A-Z][A-Za-z0-9]*)$')
PRIMITIVES = frozenset({
    'bool', 'byte', 'char', 'float32', 'float64', 'int8', 'uint8', 'int16', 'uint16',
    'int32', 'uint32', 'int64', 'uint64', 'string', 'wstring'})
SEPARATOR = '=' * 80
INTERFACE_RESOURCE = 'rosidl_interfaces'


def split_type(name: str) -> tuple[str, str]:
    """(package, message) of a ``pkg/msg/Type`` or ``pkg/Type`` name; BagError otherwise."""
    match = TYPE_NAME.match(name)
    if match is None:
        raise BagError(f'{name!r} is not a message type name (expected pkg/msg/Type)')
    return match.group(1), match.group(2)


def full_type_name(name: str) -> str:
    """The ``pkg/msg/Type`` spelling rosbag2 stores as schema name and topic type."""
    package, message = split_type(name)
    return f'{package}/msg/{message}'


def msg_file(name: str) -> Path:
    """The installed ``.msg`` file of a message type registered in the ament index."""
    package, message = split_type(name)
    try:
        content, prefix = get_resource(INTERFACE_RESOURCE, package)
    except LookupError:
        raise BagError(f'{package} is not an interface package in the ament index '
                       '(is its workspace sourced?)') from None
    if f'msg/{message}.msg' not in content.split():
        raise BagError(f'{package} defines no message {message} (no msg/{message}.msg)')
    path = Path(prefix) / 'share' / package / 'msg' / f'{message}.msg'
    if not path.is_file():
        raise BagError(f'{path} is listed in the ament index but missing')
    return path


def installed_type_hash(name: str) -> str:
    """The installed type's RIHS01 hash (``RIHS01_<hex>``, what rosbag2 stores as a
    channel's ``topic_type_hash``) from the ``share/<pkg>/msg/<Type>.json`` type
    description rosidl generates; '' when that file is missing or unreadable."""
    package, message = split_type(name)
    path = msg_file(name).with_suffix('.json')
    try:
        hashes = json.loads(path.read_text())['type_hashes']
        return next((h['hash_string'] for h in hashes
                     if h['type_name'] == f'{package}/msg/{message}'), '')
    except (OSError, ValueError, KeyError, TypeError):
        return ''


def field_types(text: str, package: str) -> list[str]:
    """The ``pkg/Type`` names of the non-primitive fields of a ``.msg`` text, in order."""
    found: list[str] = []
    for line in text.splitlines():
        tokens = line.split('#', 1)[0].split()
        if len(tokens) < 2:
            continue
        # Strip array ([], [3], [<=3]) and bounded string (string<=5) suffixes.
        base = re.split(r'[\[<]', tokens[0], maxsplit=1)[0]
        if base in PRIMITIVES:
            continue
        dep = base if '/' in base else f'{package}/{base}'
        pkg, msg = split_type(dep)
        if f'{pkg}/{msg}' not in found:
            found.append(f'{pkg}/{msg}')
    return found


def message_definition(name: str) -> str:
    """The full ``ros2msg`` definition of a type: its text, then each dependency's once."""
    root_text = msg_file(name).read_text()
    parts = [root_text]
    seen = {'/'.join(split_type(name))}
    stack = list(reversed(field_types(root_text, split_type(name)[0])))
    while stack:  # depth first, in field order, like rosbag2
        dep = stack.pop()
        if dep in seen:
            continue
        seen.add(dep)
        text = msg_file(dep).read_text()
        parts.append(f'{SEPARATOR}\nMSG: {dep}\n{text}')
        stack.extend(reversed(field_types(text, dep.split('/')[0])))
    return '\n'.join(p.rstrip('\n') for p in parts) + '\n'


def definition_structure(text: str, name: str) -> dict[str, tuple[str, ...]]:
    """Type (``pkg/Type``) -> its field lines with comments and spacing removed, for a
    full ``ros2msg`` definition of ``name``: what two definitions must share for the CDR
    bytes written with one to decode as the other (the fields a RIHS01 type hash covers;
    comments, constants and dependency order do not count)."""
    sections: dict[str, tuple[str, ...]] = {}
    current, lines = '/'.join(split_type(name)), []
    for line in text.splitlines():
        if line.startswith('MSG: '):
            sections[current] = tuple(lines)
            current, lines = '/'.join(split_type(line[5:].strip())), []
        elif not line.startswith(SEPARATOR):
            body = ' '.join(line.split('#', 1)[0].split())
            if body and '=' not in body:      # a constant (``uint8 OK = 0``) is no field
                lines.append(body)
    sections[current] = tuple(lines)
    return sections


def definition_mismatch(name: str, recorded: str) -> str:
    """'' when a bag's stored definition of type ``name`` has the installed structure,
    else what differs (the first type, and a field only one side has)."""
    mine = definition_structure(message_definition(name), name)
    theirs = definition_structure(recorded, name)
    for type_name in [t for t in mine if t in theirs] + sorted(set(mine) ^ set(theirs)):
        a, b = mine.get(type_name), theirs.get(type_name)
        if a == b:
            continue
        if a is None or b is None:
            return f'{type_name} only in the {"bag" if a is None else "installed"} definition'
        only_bag = [x for x in b if x not in a]
        only_installed = [x for x in a if x not in b]
        detail = '; '.join(part for part in (
            f'bag has {only_bag[0]!r}' if only_bag else '',
            f'installed has {only_installed[0]!r}' if only_installed else '') if part)
        return f'{type_name}: {detail or "fields in another order"}'
    return ''


def matching_installed_hash(name: str, definition: str) -> str:
    """The installed type's RIHS01 hash when ``definition`` (a bag's full ``ros2msg``
    text of type ``name``) has the installed structure, else '' (also when the type is not
    installed): the hash then describes the bytes written with that definition, since
    RIHS01 covers fields and nested types, not comments or constants."""
    try:
        return installed_type_hash(name) if not definition_mismatch(name, definition) else ''
    except BagError:
        return ''

#!/usr/bin/env python3
"""Rewrite a bag's messages of types that gained fields into the installed definitions.

  python tools/migrate_bag.py szn_bringup/bags/mocap_crowd30.mcap [more.mcap ...]

Each message of a type whose recorded definition differs from the installed one is
decoded with the definition stored in the bag (mcap_ros2's dynamic decoder), copied field
by field into the installed type (fields the recording lacks keep their defaults: e.g.
LipState.lateral_velocity 0, which is what a run without side steps had) and serialized
again; every other message is copied as stored. Topics keep their recorded QoS (stored
in the Jazzy form, policies by name) and get the installed type's hash; the new file
closes with the rosbag2 metadata record `ros2 bag info` reads (BagWriter writes it), so
migrating a bag without one adds it. The file is replaced in place (written next to it
first).
"""
from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path


def _copy_into(src, dst) -> None:
    """Field-by-field copy of a decoded message (nested ones too) into an rclpy one."""
    for name in dst.get_fields_and_field_types():
        if not hasattr(src, name):
            continue                     # a field the recording predates: default
        value = getattr(src, name)
        target = getattr(dst, name)
        if hasattr(target, 'get_fields_and_field_types'):
            _copy_into(value, target)
        elif isinstance(target, list) and value and hasattr(value[0], '__slots__') \
                and not isinstance(value[0], (int, float, str, bytes)):
            items = []
            for v in value:
                item = _element_type(dst, name)()
                _copy_into(v, item)
                items.append(item)
            setattr(dst, name, items)
        else:
            setattr(dst, name, value)


def _element_type(msg, field: str):
    """The class of the elements of a sequence field of an rclpy message."""
    from szn_util.bag.ros import message_class
    spec = msg.get_fields_and_field_types()[field]
    inner = spec[spec.index('<') + 1:spec.rindex('>')] if '<' in spec else spec.split('[')[0]
    return message_class(inner)


def migrate(path: Path) -> dict[str, int]:
    from mcap_ros2.decoder import DecoderFactory
    from rclpy.serialization import serialize_message
    from szn_util.bag.definitions import installed_type_hash, message_definition
    from szn_util.bag.mcap_io import BagReader
    from szn_util.bag.mcap_writer import BagWriter
    from szn_util.bag.ros import message_class

    # written under the bag's own name (the rosbag2 record names its file) in a scratch
    # directory beside it, then moved over it
    rewritten: dict[str, int] = {}
    with tempfile.TemporaryDirectory(dir=path.parent, prefix='.migrating_') as scratch:
        out = Path(scratch) / path.name
        with BagReader(path) as reader, BagWriter(out) as writer:
            convert = {}
            for t in reader.summary.topics:
                installed = message_definition(t.type)
                writer.add_topic(t.name, t.type, installed, t.offered_qos,
                                 type_hash=installed_type_hash(t.type))
                if installed.strip() != t.definition.strip():
                    cls = message_class(t.type)
                    decoder = DecoderFactory().decoder_for('cdr', _Schema(t.type, t.definition))
                    convert[t.name] = (cls, decoder)
                    rewritten[t.name] = 0
            for topic, data, log_ns, pub_ns in reader.messages():
                if topic in convert:
                    cls, decoder = convert[topic]
                    msg = cls()
                    _copy_into(decoder(data), msg)
                    data = serialize_message(msg)
                    rewritten[topic] += 1
                writer.write(topic, data, log_ns, pub_ns)
        out.replace(path)
    return rewritten


class _Schema:
    """The two attributes mcap_ros2's decoder factory reads of an MCAP schema."""

    def __init__(self, name: str, definition: str) -> None:
        self.name = name
        self.encoding = 'ros2msg'
        self.data = definition.encode()
        self.id = 1


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('bags', nargs='+', type=Path)
    args = parser.parse_args(argv)
    for bag in args.bags:
        counts = migrate(bag)
        print(f'{bag}: ' + (', '.join(f'{k} {v}' for k, v in counts.items())
                            or 'every message as stored') + '; rewritten with the rosbag2 record')
    return 0


if __name__ == '__main__':
    sys.exit(main())

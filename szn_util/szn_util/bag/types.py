"""Message classes by type name, safely: only ``<pkg>.msg`` modules of interface packages
registered in the ament index are imported, and only message classes are returned."""
from __future__ import annotations

import importlib

from szn_util.bag import BagError
from szn_util.bag.definitions import msg_file, split_type


def message_class(type_name: str) -> type:
    """The generated Python class of ``pkg/msg/Type``; BagError when there is none.

    The name is checked against a strict pattern and the ament index before anything is
    imported, so a bag or a graph cannot make this load an arbitrary module."""
    package, message = split_type(type_name)
    msg_file(type_name)  # registered in the ament index, or BagError
    try:
        module = importlib.import_module(f'{package}.msg')
    except ImportError as exc:
        raise BagError(f'{package} has no Python message module ({exc}): is it built for '
                       'Python?') from None
    cls = getattr(module, message, None)
    if not (isinstance(cls, type) and hasattr(cls, 'get_fields_and_field_types')
            and hasattr(type(cls), '__import_type_support__')):
        raise BagError(f'{package}.msg.{message} is not a message class')
    return cls

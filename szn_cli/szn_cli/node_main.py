"""The entry point every szn node's console script shares (the Jazzy pattern)."""
from __future__ import annotations

from typing import Callable

import rclpy
from rclpy.executors import ExternalShutdownException
from rclpy.logging import get_logger
from rclpy.node import Node


def spin_node(factory: Callable[[], Node], name: str, args=None) -> None:
    """Init rclpy, build the node, spin until Ctrl-C or an external shutdown, clean up.

    A ValueError while building the node (a bad parameter, scenario or weight file) is
    reported as one FATAL line and exit code 2 instead of a traceback.
    """
    rclpy.init(args=args)
    node = None
    try:
        try:
            node = factory()
        except ValueError as exc:
            get_logger(name).fatal(str(exc))
            raise SystemExit(2)
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()

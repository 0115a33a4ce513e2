"""The GLFW library that the ``glfw`` wheel ships, named to pyGLFW before it loads.

Without ``PYGLFW_LIBRARY``, pyGLFW (imported by ``import mujoco``) finds its library by
starting a ``python -c`` child per candidate file to read its version. That child is in
the node's process group: a Ctrl-C to the group in the first second of a MuJoCo node's
start reached it too and printed its KeyboardInterrupt traceback (1 of 20 rounds of
``tools/stop_stress.py``), and every start paid for a second interpreter. Naming the
wheel's own library, chosen as pyGLFW chooses between its X11 and Wayland builds, loads
it directly; a ``PYGLFW_LIBRARY`` set by the user is left alone.
"""
from __future__ import annotations

import importlib.util
import os
import sys


def packaged_glfw() -> str | None:
    """The path of the glfw wheel's library for this session (X11 unless
    ``PYGLFW_LIBRARY_VARIANT`` or ``XDG_SESSION_TYPE`` say Wayland), or None where there
    is none (no glfw package, not Linux)."""
    if not sys.platform.startswith('linux'):
        return None
    spec = importlib.util.find_spec('glfw')          # finds the package, runs nothing
    if spec is None or not spec.origin:
        return None
    variant = os.environ.get('PYGLFW_LIBRARY_VARIANT', '').lower()
    if variant not in ('wayland', 'x11'):
        variant = 'wayland' if os.environ.get('XDG_SESSION_TYPE') == 'wayland' else 'x11'
    path = os.path.join(os.path.dirname(spec.origin), variant, 'libglfw.so')
    return path if os.path.isfile(path) else None


def use_packaged_glfw() -> None:
    """Set ``PYGLFW_LIBRARY`` to :func:`packaged_glfw` unless it is set already."""
    if not os.environ.get('PYGLFW_LIBRARY'):
        path = packaged_glfw()
        if path:
            os.environ['PYGLFW_LIBRARY'] = path

"""The node entry points name the glfw wheel's library to pyGLFW, which then loads it
without starting a probe process (a child that a group Ctrl-C at start also reached)."""
import os
import subprocess
import sys

import pytest

from szn_util.glfw_library import packaged_glfw

pytest.importorskip('glfw')

# a fresh interpreter that counts the processes started while glfw is imported
COUNT_CHILDREN = '''
import subprocess, sys
started = []
class Counted(subprocess.Popen):
    def __init__(self, *args, **kwargs):
        started.append(args)
        super().__init__(*args, **kwargs)
subprocess.Popen = Counted
if sys.argv[1] == 'entry':
    from szn_util.glfw_library import use_packaged_glfw
    use_packaged_glfw()
import glfw
print(len(started), glfw._glfw is not None)
'''


def _children_at_import(mode: str) -> str:
    env = {k: v for k, v in os.environ.items() if k != 'PYGLFW_LIBRARY'}
    return subprocess.run([sys.executable, '-c', COUNT_CHILDREN, mode], env=env,
                          capture_output=True, text=True, check=True).stdout.split()


def test_with_the_packaged_library_named_glfw_loads_without_a_probe_process() -> None:
    assert _children_at_import('plain')[0] != '0'       # pyGLFW's own search: a child
    assert _children_at_import('entry') == ['0', 'True']


def test_the_variant_follows_pyglfw_and_a_users_library_is_kept(monkeypatch) -> None:
    monkeypatch.delenv('PYGLFW_LIBRARY_VARIANT', raising=False)
    monkeypatch.setenv('XDG_SESSION_TYPE', 'x11')
    assert packaged_glfw().endswith(os.path.join('x11', 'libglfw.so'))
    monkeypatch.setenv('PYGLFW_LIBRARY_VARIANT', 'wayland')
    path = packaged_glfw()
    assert path is None or path.endswith(os.path.join('wayland', 'libglfw.so'))
    from szn_util.glfw_library import use_packaged_glfw
    monkeypatch.setenv('PYGLFW_LIBRARY', '/opt/my/libglfw.so')
    use_packaged_glfw()
    assert os.environ['PYGLFW_LIBRARY'] == '/opt/my/libglfw.so'

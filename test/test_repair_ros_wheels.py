"""tools/repair_ros_wheels.py rewrites exactly the wheel builder's paths, for this Python only."""
import importlib.util
import subprocess
import sys
from pathlib import Path

import pytest

SCRIPT = Path(__file__).resolve().parents[1] / 'tools' / 'repair_ros_wheels.py'
spec = importlib.util.spec_from_file_location('repair_ros_wheels', SCRIPT)
repair = importlib.util.module_from_spec(spec)
sys.modules[spec.name] = repair
spec.loader.exec_module(repair)

PY = '/usr/real/include/python3.11'
NP = '/venv/lib/python3.11/site-packages/numpy/_core/include'
BUILDER_311 = ('INTERFACE_INCLUDE_DIRECTORIES "/opt/python/cp311-cp311/include/python3.11;'
               '/opt/python/cp311-cp311/lib/python3.11/site-packages/numpy/_core/include"\n')


def make_prefix(tmp_path: Path, files: dict[str, str]) -> Path:
    for rel, text in files.items():
        path = tmp_path / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
    (tmp_path / 'share' / 'ament_cmake').mkdir(parents=True, exist_ok=True)
    return tmp_path


def test_rewrites_python_and_numpy_includes(tmp_path: Path) -> None:
    prefix = make_prefix(tmp_path, {'share/std_msgs/cmake/export_py.cmake': BUILDER_311})
    report = repair.repair_tree(prefix, PY, NP, (3, 11))
    text = (prefix / 'share/std_msgs/cmake/export_py.cmake').read_text()
    assert text == f'INTERFACE_INCLUDE_DIRECTORIES "{PY};{NP}"\n'
    assert report.replacements == 2 and len(report.changed) == 1 and not report.foreign


def test_second_run_changes_nothing(tmp_path: Path) -> None:
    prefix = make_prefix(tmp_path, {'share/a/cmake/x.cmake': BUILDER_311})
    repair.repair_tree(prefix, PY, NP, (3, 11))
    again = repair.repair_tree(prefix, PY, NP, (3, 11))
    assert again.replacements == 0 and again.changed == [] and again.scanned == 1


def test_other_python_versions_are_left_and_flagged(tmp_path: Path) -> None:
    other = BUILDER_311.replace('cp311-cp311', 'cp312-cp312').replace('3.11', '3.12')
    prefix = make_prefix(tmp_path, {'share/a/cmake/x.cmake': other})
    report = repair.repair_tree(prefix, PY, NP, (3, 11))
    assert report.replacements == 0
    assert (prefix / 'share/a/cmake/x.cmake').read_text() == other
    assert report.foreign == [prefix / 'share/a/cmake/x.cmake']


def test_numpy1_layout_and_no_partial_matches(tmp_path: Path) -> None:
    text = ('"/opt/python/cp311-cp311/lib/python3.11/site-packages/numpy/core/include" '
            '"/opt/python/cp311-cp311/include/python3.11d" unrelated /opt/pythonic\n')
    prefix = make_prefix(tmp_path, {'share/a/cmake/x.cmake': text})
    repair.repair_tree(prefix, PY, NP, (3, 11))
    out = (prefix / 'share/a/cmake/x.cmake').read_text()
    assert out.startswith(f'"{NP}" ')
    assert '/opt/python/cp311-cp311/include/python3.11d' in out  # a debug build: not ours


def test_dry_run_writes_nothing(tmp_path: Path) -> None:
    prefix = make_prefix(tmp_path, {'share/a/cmake/x.cmake': BUILDER_311})
    report = repair.repair_tree(prefix, PY, NP, (3, 11), dry_run=True)
    assert report.changed and (prefix / 'share/a/cmake/x.cmake').read_text() == BUILDER_311


def test_only_cmake_exports_are_touched(tmp_path: Path) -> None:
    prefix = make_prefix(tmp_path, {'share/a/cmake/x.cmake': BUILDER_311,
                                    'share/a/package.xml': BUILDER_311,
                                    'lib/a/x.cmake': BUILDER_311})
    repair.repair_tree(prefix, PY, NP, (3, 11))
    assert (prefix / 'share/a/package.xml').read_text() == BUILDER_311
    assert (prefix / 'lib/a/x.cmake').read_text() == BUILDER_311


@pytest.mark.parametrize('args, code', [([], 0), (['--check'], 1)])
def test_command_line(tmp_path: Path, args: list, code: int) -> None:
    prefix = make_prefix(tmp_path, {'share/a/cmake/x.cmake': BUILDER_311})
    proc = subprocess.run([sys.executable, str(SCRIPT), '--prefix', str(prefix), *args],
                          capture_output=True, text=True)
    assert proc.returncode == code, proc.stderr
    assert '1 ' in proc.stdout and 'scanned 1 CMake files' in proc.stdout


def test_command_line_rejects_a_prefix_without_ros(tmp_path: Path) -> None:
    proc = subprocess.run([sys.executable, str(SCRIPT), '--prefix', str(tmp_path)],
                          capture_output=True, text=True)
    assert proc.returncode == 2 and 'make setup' in proc.stderr


def test_the_workspace_venv_is_repaired() -> None:
    proc = subprocess.run([sys.executable, str(SCRIPT), '--check'], capture_output=True,
                          text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr

#!/usr/bin/env python3
"""Repair the CMake export files of the ROS 2 Jazzy PyPI wheels for this interpreter.

The ``ros-jazzy-*`` wheels are built in a manylinux container whose Python lives under
``/opt/python/cpXY-cpXY``. Their installed CMake exports (``share/*/cmake/*.cmake``) keep
that builder's Python include directory and numpy include directory, so building any
interface package of our own (``rosidl_generator_py``) fails with missing ``Python.h`` or
``numpy/ndarrayobject.h``. This script rewrites exactly those two paths to the running
interpreter's ``sysconfig`` include directory and ``numpy.get_include()``.

It is keyed on the Python version: only the builder paths for *this* interpreter's
``X.Y`` are rewritten, so a venv for another Python is never silently "repaired" into
pointing at the wrong headers. Running it again changes nothing (idempotent).

Usage: python tools/repair_ros_wheels.py [--prefix VENV] [--check]
"""
from __future__ import annotations

import argparse
import re
import sys
import sysconfig
from dataclasses import dataclass, field
from pathlib import Path

BUILDER_ROOT = '/opt/python'


def builder_patterns(version: tuple[int, int]) -> tuple[re.Pattern[str], re.Pattern[str]]:
    """Return regexes for the wheel builder's Python and numpy include dirs of ``version``."""
    major, minor = version
    tag = f'cp{major}{minor}-cp{major}{minor}'
    base = re.escape(f'{BUILDER_ROOT}/{tag}')
    py = re.escape(f'python{major}.{minor}')
    python_include = re.compile(base + r'/include/' + py + r'(?![\w.])')
    # numpy >= 2 keeps its headers in numpy/_core/include, numpy 1.x in numpy/core/include.
    numpy_include = re.compile(
        base + r'/lib/' + py + r'/site-packages/numpy/_?core/include(?![\w.])')
    return python_include, numpy_include


@dataclass
class RepairReport:
    """What a repair run found and changed."""

    scanned: int = 0
    changed: list[Path] = field(default_factory=list)
    replacements: int = 0
    foreign: list[Path] = field(default_factory=list)  # builder paths of another Python


def repair_tree(prefix: Path, python_include: str, numpy_include: str,
                version: tuple[int, int], dry_run: bool = False) -> RepairReport:
    """Rewrite builder include paths in ``prefix/share/*/cmake/*.cmake``.

    ``python_include`` and ``numpy_include`` are the real directories to substitute.
    With ``dry_run`` nothing is written; the report says what would change.
    """
    py_re, np_re = builder_patterns(version)
    report = RepairReport()
    for path in sorted((prefix / 'share').glob('*/cmake/*.cmake')):
        report.scanned += 1
        text = path.read_text(encoding='utf-8')
        new, n_py = py_re.subn(python_include, text)
        new, n_np = np_re.subn(numpy_include, new)
        if n_py + n_np:
            report.replacements += n_py + n_np
            report.changed.append(path)
            if not dry_run:
                path.write_text(new, encoding='utf-8')
        if BUILDER_ROOT + '/' in new:
            report.foreign.append(path)
    return report


def _numpy_include(prefix: Path) -> str:
    try:
        import numpy
    except ImportError as exc:  # numpy comes with the ROS wheels; its absence is a broken venv
        raise SystemExit(
            f'error: numpy is not importable ({exc}); run this script with the venv python '
            f'({prefix}/bin/python) after installing requirements.txt') from exc
    return numpy.get_include()


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('--prefix', type=Path, default=Path(sys.prefix),
                        help='environment whose share/ holds the ROS wheels (default: this '
                             'interpreter\'s prefix, i.e. the active venv)')
    parser.add_argument('--check', action='store_true',
                        help='only report; exit 1 if any file still needs repair')
    args = parser.parse_args(argv)

    prefix = args.prefix.resolve()
    if not (prefix / 'share' / 'ament_cmake').is_dir():
        print(f'error: {prefix}/share/ament_cmake not found: the ROS wheels are not installed '
              f'in this prefix (run `make setup`)', file=sys.stderr)
        return 2
    python_include = sysconfig.get_paths()['include']
    if not (Path(python_include) / 'Python.h').is_file():
        print(f'error: Python.h not found in {python_include}: install the Python '
              f'{sys.version_info.major}.{sys.version_info.minor} development headers',
              file=sys.stderr)
        return 2
    report = repair_tree(prefix, python_include, _numpy_include(prefix),
                         sys.version_info[:2], dry_run=args.check)
    verb = 'need repair' if args.check else 'repaired'
    print(f'repair_ros_wheels: scanned {report.scanned} CMake files in {prefix}/share, '
          f'{len(report.changed)} {verb} ({report.replacements} paths)')
    for path in report.foreign:
        print(f'warning: {path} still names {BUILDER_ROOT}/ for another Python version',
              file=sys.stderr)
    return 1 if (args.check and report.changed) else 0


if __name__ == '__main__':
    sys.exit(main())

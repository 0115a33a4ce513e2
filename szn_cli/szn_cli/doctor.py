"""Check that this shell can build and run the SZN-MPC workspace, and say how to fix
what cannot.

Checks the Python version, the virtual environment, the ROS 2 Jazzy wheels and their
CMake repair, the RMW implementation (by starting a real rclpy context), DDS discovery
scope, the build tools, that every workspace package is built and found in the ament
index, and where the ETH/UCY data and the shipped network weights are.

Exit code 0 when nothing is broken (warnings allowed), 1 otherwise.
"""
from __future__ import annotations

import argparse
import importlib.util
import json
import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Callable

from szn_util.workspace import default_data_dir, workspace_root

HELP = 'check the installation and say how to fix what is broken'

OK, WARN, FAIL = 'ok', 'warn', 'fail'
REQUIRED_PYTHON = (3, 11)
MIN_CMAKE = (3, 16)
WEIGHTS_PACKAGE = 'szn_planner'
FIX_SETUP = 'run `make setup` in the workspace root, then `source env.sh`'


@dataclass
class Check:
    """The outcome of one check."""

    name: str
    status: str
    detail: str
    fix: str = ''


def check_python(version: tuple[int, ...] = tuple(sys.version_info)) -> Check:
    """Python must be 3.11: the ROS Jazzy wheels and the torch wheel are cp311 builds."""
    found = '.'.join(map(str, version[:3]))
    if tuple(version[:2]) == REQUIRED_PYTHON:
        return Check('python', OK, f'Python {found} ({sys.executable})')
    want = '.'.join(map(str, REQUIRED_PYTHON))
    return Check('python', FAIL, f'Python {found}, but the ROS 2 Jazzy wheels need {want}',
                 f'install Python {want} and run `make setup PYTHON=python{want}`')


def check_venv(root: Path | None) -> Check:
    """Running inside the workspace's .venv (or at least some virtual environment)."""
    prefix = Path(sys.prefix).resolve()
    if prefix == Path(sys.base_prefix).resolve():
        return Check('venv', FAIL, f'not in a virtual environment ({prefix})', FIX_SETUP)
    if root is not None and prefix != (root / '.venv').resolve():
        return Check('venv', WARN, f'{prefix} is not this workspace\'s {root / ".venv"}',
                     'source env.sh of this workspace')
    return Check('venv', OK, str(prefix))


def check_ros() -> Check:
    """The ROS 2 Jazzy wheels are installed (the RMW check imports them)."""
    from importlib.metadata import PackageNotFoundError, version
    if importlib.util.find_spec('rclpy') is None:
        return Check('ros', FAIL, 'rclpy is not installed in this environment', FIX_SETUP)
    try:
        ver = version('ros-jazzy-rclpy')
    except PackageNotFoundError:
        return Check('ros', WARN, 'rclpy imports but is not the ros-jazzy-rclpy wheel '
                     '(an apt install of ROS 2?)', '')
    return Check('ros', OK, f'ros-jazzy-rclpy {ver}')


RMW_PROBE = """
import rclpy
context = rclpy.Context()
rclpy.init(context=context)
print(rclpy.get_rmw_implementation_identifier())
rclpy.shutdown(context=context)
"""


def check_rmw() -> Check:
    """Start and stop a real rclpy context with the configured RMW implementation.

    Done in a child process: rcl calls exit() while loading when RMW_IMPLEMENTATION names
    an implementation that is not installed, which would end the doctor itself.
    """
    wanted = os.environ.get('RMW_IMPLEMENTATION', '')
    try:
        probe = subprocess.run([sys.executable, '-c', RMW_PROBE], capture_output=True,
                               text=True, timeout=30)
    except subprocess.TimeoutExpired:
        return Check('rmw', FAIL, 'starting an rclpy context took over 30 s', FIX_SETUP)
    if probe.returncode != 0:
        last = (probe.stderr.strip().splitlines() or ['no output'])[-1]
        return Check('rmw', FAIL, f'RMW_IMPLEMENTATION={wanted or "(unset)"} does not load '
                     f'(exit {probe.returncode}): {last[:200]}',
                     'export RMW_IMPLEMENTATION=rmw_fastrtps_cpp (env.sh does), or '
                     '`make setup` to install it')
    got = probe.stdout.strip()
    if not wanted:
        return Check('rmw', WARN, f'{got} (RMW_IMPLEMENTATION unset: the default was used)',
                     'source env.sh')
    return Check('rmw', OK, got)


def check_discovery() -> Check:
    """DDS discovery stays on this machine unless the user asked for more."""
    scope = os.environ.get('ROS_AUTOMATIC_DISCOVERY_RANGE', '')
    domain = os.environ.get('ROS_DOMAIN_ID', '0')
    if scope == 'LOCALHOST':
        return Check('discovery', OK, f'localhost only, domain {domain}')
    if not scope:
        return Check('discovery', WARN, 'ROS_AUTOMATIC_DISCOVERY_RANGE unset: nodes discover '
                     'peers on the whole subnet', 'source env.sh (sets LOCALHOST)')
    return Check('discovery', WARN, f'ROS_AUTOMATIC_DISCOVERY_RANGE={scope}, domain {domain}: '
                 'nodes talk to other machines', 'fine for a multi-host setup; otherwise '
                 'export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST')


def check_wheel_repair(root: Path | None, prefix: Path = Path(sys.prefix)) -> Check:
    """No ROS CMake export still points at the wheel builder's Python."""
    script = root / 'tools' / 'repair_ros_wheels.py' if root else None
    if script is None or not script.is_file():
        return Check('wheel-repair', WARN, 'tools/repair_ros_wheels.py not found: not checked',
                     'source env.sh of the workspace')
    spec = importlib.util.spec_from_file_location('repair_ros_wheels', script)
    repair = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = repair  # dataclasses look their module up while defining
    spec.loader.exec_module(repair)
    import sysconfig
    try:
        import numpy
        numpy_include = numpy.get_include()
    except ImportError:
        return Check('wheel-repair', FAIL, 'numpy does not import', FIX_SETUP)
    report = repair.repair_tree(prefix, sysconfig.get_paths()['include'],
                                numpy_include, sys.version_info[:2], dry_run=True)
    if report.changed:
        return Check('wheel-repair', FAIL,
                     f'{len(report.changed)} CMake files still name the wheel builder\'s '
                     f'Python (e.g. {report.changed[0]})',
                     f'{sys.executable} {script}')
    return Check('wheel-repair', OK, f'{report.scanned} CMake export files point at this Python')


def check_build_tools(which: Callable[[str], str | None] = shutil.which) -> Check:
    """cmake >= 3.16, a C++ compiler and make: needed to (re)build szn_msgs."""
    missing = [tool for tool in ('cmake', 'c++', 'make') if which(tool) is None]
    if missing:
        return Check('build-tools', FAIL, f'not found: {", ".join(missing)}',
                     'install them, e.g. `apt-get install cmake g++ make`')
    out = subprocess.run(['cmake', '--version'], capture_output=True, text=True).stdout
    match = re.search(r'(\d+)\.(\d+)', out)
    if not match or tuple(map(int, match.groups())) < MIN_CMAKE:
        return Check('build-tools', FAIL, f'cmake too old: {out.splitlines()[:1]}',
                     f'install cmake >= {MIN_CMAKE[0]}.{MIN_CMAKE[1]}')
    return Check('build-tools', OK, f'cmake {".".join(match.groups())}, c++, make')


def workspace_packages(root: Path) -> list[str]:
    """Names of the packages in the workspace root (one folder each, with package.xml)."""
    names = []
    for xml in sorted(root.glob('*/package.xml')):
        name = ET.parse(xml).getroot().findtext('name')
        if name:
            names.append(name.strip())
    return names


def check_packages(root: Path | None) -> list[Check]:
    """Every workspace package is built into install/ and found in the ament index."""
    from ament_index_python.packages import PackageNotFoundError, get_package_prefix
    if root is None:
        return [Check('packages', FAIL, 'SZN_WORKSPACE is not set: cannot list packages',
                      'source env.sh of the workspace')]
    checks = []
    for name in workspace_packages(root):
        try:
            prefix = Path(get_package_prefix(name)).resolve()
        except PackageNotFoundError:
            checks.append(Check(f'package {name}', FAIL, 'not found in the ament index',
                                'run `make setup` (colcon build), then `source env.sh`'))
            continue
        install = (root / 'install').resolve()
        if install not in prefix.parents and prefix != install:
            checks.append(Check(f'package {name}', WARN, f'found at {prefix}, outside '
                                f'{install}: another build shadows this workspace',
                                'source only this workspace\'s env.sh'))
        else:
            checks.append(Check(f'package {name}', OK, str(prefix)))
    return checks


def check_dataset(data_dir: Path | None) -> Check:
    """The ETH/UCY leave-one-out splits (needed by `szn train` and `szn eval` only)."""
    fix = ('point --data-dir or SZN_DATA_DIR at the eth_ucy folder (with splits.json); '
           'only training and evaluation need it, the demo runs on the shipped weights')
    if data_dir is None or not (data_dir / 'splits.json').is_file():
        return Check('eth-ucy-data', WARN, f'not found at {data_dir}', fix)
    held_out = sorted(p.name for p in data_dir.iterdir() if (p / 'test').is_dir())
    return Check('eth-ucy-data', OK, f'{data_dir} (held-out splits: {", ".join(held_out)})')


def check_weights() -> Check:
    """The trained network weights shipped in szn_planner's share folder."""
    from ament_index_python.packages import PackageNotFoundError, get_package_share_directory
    try:
        share = Path(get_package_share_directory(WEIGHTS_PACKAGE))
    except PackageNotFoundError:
        return Check('weights', WARN, f'{WEIGHTS_PACKAGE} is not built: no shipped weights',
                     f'build {WEIGHTS_PACKAGE} (`make setup`) once it is in the workspace')
    files = sorted((share / 'weights').glob('*.npz'))
    if not files:
        return Check('weights', FAIL, f'no weights in {share / "weights"}',
                     'rebuild the workspace (`make setup`); train your own with `szn train`')
    return Check('weights', OK, ', '.join(f.name for f in files))


def run_checks(data_dir: Path | None = None) -> list[Check]:
    """Run every check, in the order a user would fix them."""
    root = workspace_root()
    checks = [check_python(), check_venv(root), check_build_tools(), check_ros()]
    if checks[-1].status == FAIL:  # nothing below can work without rclpy
        return checks
    checks += [check_rmw(), check_discovery(), check_wheel_repair(root)]
    checks += check_packages(root)
    checks += [check_dataset(data_dir or default_data_dir(root)), check_weights()]
    return checks


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of `szn doctor`."""
    parser.add_argument('--data-dir', type=Path, default=None,
                        help='ETH/UCY folder to check (default: $SZN_DATA_DIR, else '
                             'the splits shipped in data/eth_ucy)')
    parser.add_argument('--json', action='store_true', help='print the results as JSON')


def run(args: argparse.Namespace) -> int:
    """Print one line per check, with a fix under each problem; 1 if anything failed."""
    checks = run_checks(args.data_dir)
    failed = [c for c in checks if c.status == FAIL]
    if args.json:
        print(json.dumps([asdict(c) for c in checks], indent=2))
    else:
        width = max(len(c.name) for c in checks)
        for c in checks:
            print(f'[{c.status.upper():>4}] {c.name:<{width}}  {c.detail}')
            if c.status != OK and c.fix:
                print(f'       {"":<{width}}  fix: {c.fix}')
        warned = sum(c.status == WARN for c in checks)
        print(f'szn doctor: {len(checks)} checks, {len(failed)} failed, {warned} warnings')
    return 1 if failed else 0

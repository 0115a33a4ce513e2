"""Run an executable of a package: the `ros2 run` lookup for installs without ros2cli.

  szn run szn_planner szn_prediction --ros-args -p use_sim_time:=true
  szn run szn_planner          # lists the package's executables

The package is looked up in the ament index (AMENT_PREFIX_PATH) and the executable in
its prefix's lib/<package>/; it then replaces this process, with every argument after
the executable passed through unchanged (so --ros-args ... reaches the node).
"""
from __future__ import annotations

import argparse
import os
import shlex
import sys
from pathlib import Path

HELP = 'run an executable of a package (like `ros2 run`)'


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of `szn run`."""
    parser.add_argument('--prefix', default=None, metavar='CMD',
                        help="prefix command, e.g. 'gdb -ex run --args' or 'time'")
    parser.add_argument('package', help='package name')
    parser.add_argument('executable', nargs='?', default=None,
                        help='executable in the package (omit to list them)')
    parser.add_argument('argv', nargs=argparse.REMAINDER,
                        help='arguments for the executable (e.g. --ros-args -p x:=1)')


def package_prefix(package: str) -> Path:
    """The install prefix of a package in the ament index; LookupError if absent."""
    from ament_index_python.packages import PackageNotFoundError, get_package_prefix
    try:
        return Path(get_package_prefix(package))
    except (PackageNotFoundError, ValueError):
        raise LookupError(package) from None


def executables(package: str) -> dict[str, Path]:
    """Name -> path of every executable file under <prefix>/lib/<package>/."""
    base = package_prefix(package) / 'lib' / package
    found: dict[str, Path] = {}
    if base.is_dir():
        for root, dirs, files in os.walk(base):
            dirs[:] = sorted(d for d in dirs if d != '__pycache__')
            for name in sorted(files):
                path = Path(root) / name
                if os.access(path, os.X_OK) and path.is_file():
                    found.setdefault(name, path)
    return found


def listing(package: str, found: dict[str, Path]) -> str:
    """The executables of a package, one `package executable` line each."""
    if not found:
        return f'{package} has no executables in lib/{package}/'
    return '\n'.join(f'{package} {name}' for name in sorted(found))


def run(args: argparse.Namespace) -> int:
    """List or exec; clear errors (exit 1) for an unknown package or executable."""
    try:
        found = executables(args.package)
    except LookupError:
        print(f'szn run: error: package {args.package!r} not found in the ament index '
              '(AMENT_PREFIX_PATH); is the workspace built and `source env.sh` done?',
              file=sys.stderr)
        return 1
    if args.executable is None:
        print(listing(args.package, found))
        return 0
    path = found.get(args.executable)
    if path is None:
        print(f'szn run: error: no executable {args.executable!r} in package '
              f'{args.package!r}; available:\n' + listing(args.package, found),
              file=sys.stderr)
        return 1
    command = (shlex.split(args.prefix) if args.prefix else []) + [str(path), *args.argv]
    sys.stdout.flush()
    sys.stderr.flush()
    try:
        os.execvp(command[0], command)
    except OSError as exc:
        print(f'szn run: error: cannot execute {command[0]}: {exc}', file=sys.stderr)
        return 1
    return 0  # not reached: exec replaced this process

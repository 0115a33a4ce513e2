"""`szn`: one command line whose subcommands come from the workspace's packages.

A package contributes a subcommand through the ``szn.commands`` entry-point group
(``name = package.module``). The module must define:

- ``HELP``: one line shown in ``szn --help``;
- ``add_arguments(parser)``: fill the subcommand's ``argparse`` parser
  (its ``description`` is the module docstring);
- ``run(args) -> int``: do the work and return the exit code.

Modules are imported on every call, so they keep heavy imports (torch, casadi, mujoco)
inside ``run``.
"""
from __future__ import annotations

import argparse
import sys
from importlib.metadata import entry_points
from types import ModuleType

ENTRY_POINT_GROUP = 'szn.commands'


def discover_commands() -> tuple[dict[str, ModuleType], list[str]]:
    """Load every registered subcommand module; return (name -> module, load errors)."""
    commands: dict[str, ModuleType] = {}
    errors: list[str] = []
    for ep in sorted(entry_points(group=ENTRY_POINT_GROUP), key=lambda e: e.name):
        if ep.name in commands:
            continue  # the same package found twice on the path: first one wins
        try:
            module = ep.load()
        except Exception as exc:  # a broken plugin must not take the whole CLI down
            errors.append(f'{ep.name} ({ep.value}): {type(exc).__name__}: {exc}')
            continue
        missing = [a for a in ('HELP', 'add_arguments', 'run') if not hasattr(module, a)]
        if missing:
            errors.append(f'{ep.name} ({ep.value}): missing {", ".join(missing)}')
            continue
        commands[ep.name] = module
    return commands, errors


def build_parser(commands: dict[str, ModuleType]) -> argparse.ArgumentParser:
    """The top-level parser with one subparser per discovered command."""
    parser = argparse.ArgumentParser(
        prog='szn',
        description='SZN-MPC: socially acceptable bipedal navigation. '
                    'Run `szn <command> --help` for the options of a command.')
    sub = parser.add_subparsers(dest='command', metavar='<command>')
    for name, module in commands.items():
        p = sub.add_parser(name, help=module.HELP, description=module.__doc__,
                           formatter_class=argparse.RawDescriptionHelpFormatter)
        module.add_arguments(p)
        p.set_defaults(_run=module.run)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Entry point of the `szn` console script."""
    commands, errors = discover_commands()
    for err in errors:
        print(f'szn: warning: could not load subcommand {err}', file=sys.stderr)
    parser = build_parser(commands)
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help()
        return 2
    try:
        return int(args._run(args) or 0)
    except KeyboardInterrupt:
        print('szn: interrupted', file=sys.stderr)
        return 130


if __name__ == '__main__':
    sys.exit(main())

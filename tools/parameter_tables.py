#!/usr/bin/env python3
"""A node's parameter table as Markdown: name | default | range/choices | live | description.

    python tools/parameter_tables.py szn_mpc            # one node's table
    python tools/parameter_tables.py                    # every node's, each under a heading
    python tools/parameter_tables.py --update           # rewrite the packages' READMEs

The tables are the nodes' own (``szn_util.parameters.table`` of their config dataclasses),
read from the built workspace (``source env.sh``). A package README holds a node's table
between ``<!-- parameters NODE -->`` and ``<!-- /parameters -->``; ``--update`` rewrites
every such block and ``test/test_parameter_files.py`` fails when one differs from the
declaration.
"""
from __future__ import annotations

import argparse
import re
import sys
from importlib import import_module
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
BLOCK = re.compile(r'(<!-- parameters (\w+) -->\n)(.*?)(<!-- /parameters -->)', re.S)

# node -> (module, its table): what the node declares
TABLES = {
    'szn_mpc': ('szn_planner.pipeline', 'MPC_PARAMETERS'),
    'szn_prediction': ('szn_planner.pipeline', 'PREDICTION_PARAMETERS'),
    'lowlevel_controller': ('szn_lowlevel.lowlevel_parameters', 'LOWLEVEL_PARAMETERS'),
    'pedestrian_tracker': ('szn_perception.tracker_config', 'PEDESTRIAN_TRACKER_PARAMETERS'),
    'crowd_sim': ('szn_sim.crowd_node', 'CROWD_PARAMETERS'),
    'digit_bridge': ('szn_sim.bridge_node', 'BRIDGE_PARAMETERS'),
}


def node_table(node: str) -> tuple:
    """The parameter table node ``node`` declares."""
    module, name = TABLES[node]
    return getattr(import_module(module), name)


def render(nodes: list[str]) -> str:
    """The Markdown of ``nodes``' tables (several: each under a ``### node`` heading)."""
    from szn_util.parameters import markdown
    if len(nodes) == 1:
        return markdown(node_table(nodes[0]))
    return '\n'.join(f'### {node}\n\n{markdown(node_table(node))}' for node in nodes)


def readme_blocks() -> dict[Path, list[tuple[str, str]]]:
    """{README: [(node, the table it holds)]} of every package README with a block."""
    out = {}
    for readme in sorted(ROOT.glob('szn_*/README.md')):
        blocks = [(m.group(2), m.group(3)) for m in BLOCK.finditer(readme.read_text())]
        if blocks:
            out[readme] = blocks
    return out


def update_readmes() -> list[Path]:
    """Rewrite every README block with its node's declared table; the files changed."""
    changed = []
    for readme in readme_blocks():
        text = readme.read_text()
        new = BLOCK.sub(lambda m: m.group(1) + render([m.group(2)]) + m.group(4), text)
        if new != text:
            readme.write_text(new)
            changed.append(readme)
    return changed


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('nodes', nargs='*', metavar='NODE',
                        help=f'default: all of {", ".join(TABLES)}')
    parser.add_argument('--update', action='store_true',
                        help='rewrite the parameter blocks of the packages\' READMEs')
    args = parser.parse_args(argv)
    if args.update:
        for readme in update_readmes():
            print(f'updated {readme.relative_to(ROOT)}')
        return 0
    unknown = [n for n in args.nodes if n not in TABLES]
    if unknown:
        print(f'parameter_tables: no node {", ".join(unknown)} (choose from '
              f'{", ".join(TABLES)})', file=sys.stderr)
        return 2
    sys.stdout.write(render(args.nodes or list(TABLES)))
    return 0


if __name__ == '__main__':
    sys.exit(main())

#!/usr/bin/env python3
"""A node's parameter table as Markdown: name | default | range/choices | live | description.

    python tools/parameter_tables.py szn_mpc            # one node's table
    python tools/parameter_tables.py                    # every node's, each under a heading

The tables are the nodes' own (``szn_util.parameters.table`` of their config dataclasses),
read from the built workspace (``source env.sh``); paste the output into a README to
document the parameters as the nodes declare them.
"""
from __future__ import annotations

import argparse
import sys
from importlib import import_module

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


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('nodes', nargs='*', metavar='NODE',
                        help=f'default: all of {", ".join(TABLES)}')
    args = parser.parse_args(argv)
    unknown = [n for n in args.nodes if n not in TABLES]
    if unknown:
        print(f'parameter_tables: no node {", ".join(unknown)} (choose from '
              f'{", ".join(TABLES)})', file=sys.stderr)
        return 2
    sys.stdout.write(render(args.nodes or list(TABLES)))
    return 0


if __name__ == '__main__':
    sys.exit(main())

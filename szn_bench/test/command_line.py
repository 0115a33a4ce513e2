"""Run one of this package's `szn` subcommands in-process, as `szn` itself would (the
parser the module fills, then its run), without importing the CLI package above this one."""
import argparse
from importlib import import_module

COMMANDS = {'bench': 'szn_bench.bench_cmd', 'walk-test': 'szn_bench.walking.walk_test_cmd',
            'train-gp': 'szn_bench.walking.train_gp_cmd'}


def main(argv: list[str]) -> int:
    """``szn ARGV`` for a command of szn_bench; returns its exit code."""
    module = import_module(COMMANDS[argv[0]])
    parser = argparse.ArgumentParser(prog=f'szn {argv[0]}', description=module.__doc__)
    module.add_arguments(parser)
    return int(module.run(parser.parse_args(argv[1:])) or 0)

"""The `szn` entry point: subcommand discovery, help, and exit codes."""
import subprocess
import sys
import types

import pytest

from szn_cli import main as cli


def test_installed_szn_lists_doctor() -> None:
    out = subprocess.run(['szn', '--help'], capture_output=True, text=True, check=True).stdout
    assert 'doctor' in out and 'check the installation' in out


def test_no_command_prints_help_and_exits_2(capsys) -> None:
    assert cli.main([]) == 2
    assert 'usage: szn' in capsys.readouterr().out


def test_unknown_command_is_an_argparse_error() -> None:
    with pytest.raises(SystemExit) as exc:
        cli.main(['no-such-command'])
    assert exc.value.code == 2


class _EntryPoint:
    def __init__(self, name, loader):
        self.name, self.value, self._loader = name, f'fake.{name}', loader

    def load(self):
        return self._loader()


def _good_module():
    mod = types.ModuleType('good')
    mod.__doc__ = 'A good command.'
    mod.HELP = 'does good things'
    mod.add_arguments = lambda p: p.add_argument('--times', type=int, default=1)
    mod.run = lambda args: 3 * args.times
    return mod


def _raise():
    raise ImportError('torch is missing')


def test_broken_plugins_are_reported_not_fatal(monkeypatch, capsys) -> None:
    eps = [_EntryPoint('good', _good_module), _EntryPoint('broken', _raise),
           _EntryPoint('partial', lambda: types.ModuleType('partial'))]
    monkeypatch.setattr(cli, 'entry_points', lambda group: eps)
    commands, errors = cli.discover_commands()
    assert list(commands) == ['good']
    assert any('broken' in e and 'torch is missing' in e for e in errors)
    assert any('partial' in e and 'missing HELP' in e for e in errors)
    # The good command still runs and its return value is the exit code.
    assert cli.main(['good', '--times', '2']) == 6
    assert 'could not load subcommand broken' in capsys.readouterr().err


def test_cli_module_runs_as_script() -> None:
    proc = subprocess.run([sys.executable, '-m', 'szn_cli.main', 'doctor', '--help'],
                          capture_output=True, text=True)
    assert proc.returncode == 0 and '--data-dir' in proc.stdout

"""`szn bag` on bad paths and damaged bags: -o onto a directory, ending in '/', or under
a file is one error line (an IsADirectoryError / FileExistsError traceback before), a
missing directory is created, and `szn bag info` reads every chunk and checks its CRC,
so a bag with flipped bytes is reported (it said the bag was fine)."""
from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from szn_util.bag import BagError
from szn_util.bag.mcap_io import BagReader
from szn_util.bag.mcap_writer import BagWriter

ENV = {**os.environ, 'ROS_DOMAIN_ID': str(200 + (os.getpid() + 89) % 15)}


def szn(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, '-m', 'szn_cli.main', *args], capture_output=True,
                          text=True, timeout=120, env=ENV)


def small_bag(path: Path, compression: str = 'none') -> Path:
    with BagWriter(path, compression=compression) as writer:
        writer.add_topic('/a', 'std_msgs/msg/String', 'string data\n')
        for i in range(2000):
            writer.write('/a', b'\x00\x01\x00\x00' + bytes([i % 256]) * 40, i * 1000)
    return path


@pytest.mark.parametrize('compression', ['none', 'zstd'])
def test_info_finds_flipped_bytes_in_a_chunk(tmp_path: Path, compression: str) -> None:
    good = small_bag(tmp_path / 'good.mcap', compression)
    data = bytearray(good.read_bytes())
    data[len(data) // 3] ^= 0xFF                  # inside the chunk, before the summary
    bad = tmp_path / 'bad.mcap'
    bad.write_bytes(bytes(data))
    ok = szn('bag', 'info', str(good))
    assert ok.returncode == 0 and 'Integrity:         1 chunks read, CRCs ok' in ok.stdout
    proc = szn('bag', 'info', str(bad))
    assert proc.returncode == 1 and 'Traceback' not in proc.stderr
    assert proc.stderr.strip().splitlines() == [proc.stderr.strip()]
    assert 'corrupt' in proc.stderr, proc.stderr
    quick = szn('bag', 'info', '--quick', str(bad))      # what it said before: no check
    assert quick.returncode == 0 and 'not checked (--quick)' in quick.stdout
    with BagReader(bad) as reader, pytest.raises(BagError, match='corrupt'):
        reader.verify()


def test_record_refuses_a_directory_and_a_path_under_a_file(tmp_path: Path) -> None:
    # every output path that cannot be a bag is a usage error: exit 2
    (tmp_path / 'plain_file').write_text('x')
    cases = [([str(tmp_path), '--overwrite'], 2, 'is a directory: give the bag a file name'),
             ([str(tmp_path / 'new') + '/'], 2, 'is a directory'),
             ([str(tmp_path / 'plain_file' / 'run.mcap')], 2,
              'plain_file is a file, not a directory')]
    for output, code, message in cases:
        proc = szn('bag', 'record', '-o', *output, '--topics', '/x', '--duration', '0.5')
        assert proc.returncode == code and 'Traceback' not in proc.stderr, proc.stderr
        lines = proc.stderr.strip().splitlines()
        assert len(lines) == 1 and message in lines[0], proc.stderr
    assert not (tmp_path / 'new').exists()


def test_record_into_a_missing_directory_creates_it(tmp_path: Path) -> None:
    out = tmp_path / 'missing' / 'deeper' / 'run.mcap'
    proc = szn('bag', 'record', '-o', str(out), '--topics', '/x', '--duration', '0.5')
    assert proc.returncode == 0, proc.stderr
    with BagReader(out) as reader:
        assert reader.verify() == 0 and reader.summary.message_count == 0


def _stopped(setup: str, hang: str) -> tuple[subprocess.CompletedProcess, float]:
    """A process that runs ``setup``, then inside stop_on_signals(0.3) sends itself
    SIGTERM and runs ``hang`` (a teardown that does not end); its result and run time."""
    script = (f'import ctypes, os, signal, time\n{setup}\n'
              'from szn_cli.bag_cmd import stop_on_signals\n'
              'with stop_on_signals(0.3) as stop:\n'
              '    os.kill(os.getpid(), signal.SIGTERM)\n'
              '    time.sleep(0.1)\n'
              '    assert stop.is_set()\n'
              f'    {hang}\n')
    t0 = time.monotonic()
    p = subprocess.run([sys.executable, '-c', script], capture_output=True, text=True,
                       timeout=20)
    return p, time.monotonic() - t0


def test_a_stop_that_hangs_after_the_signal_is_cut_short() -> None:
    """The recorder's stop (stop_on_signals with exit_after): a process whose teardown
    still runs that long after SIGTERM exits, so it cannot outlive its launcher."""
    p, took = _stopped('', 'time.sleep(30)')
    assert p.returncode == 0 and took < 10, (p.returncode, took, p.stderr)
    assert 'still stopping 0.3 s after the signal' in p.stderr


def test_a_stop_inside_a_c_call_that_holds_the_interpreter_lock_is_cut_short() -> None:
    """The same stop where the main thread, after the signal, sits in one C call that
    keeps the interpreter lock (as rclpy's destruction of DDS entities does): no Python
    thread can run, and the hard exit ends the process with code 0 (a recorder stopped
    with its graph on a loaded machine ran 11 s to the launcher's SIGKILL without it)."""
    # PyDLL: the call keeps the interpreter lock
    p, took = _stopped('libc = ctypes.PyDLL(None)', 'libc.sleep(30)')
    assert p.returncode == 0 and took < 10, (p.returncode, took, p.stdout, p.stderr)
    assert 'inside a C call that holds the interpreter lock: exiting' in p.stdout, p.stdout

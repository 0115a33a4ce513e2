"""End-to-end faults of the launcher itself, with real processes (`szn launch`):

- `kill -9` of the launcher: every node it started dies with it (SIGTERM from the kernel,
  PR_SET_PDEATHSIG) and the recorder still closes its bag;
- a node that fails at start is respawned a limited number of times with a growing
  delay, then the launch stops with a clear message and its own exit code even though
  the graph clock never started.

Each test runs on a ROS domain of its own and a small graph (a crowd and a tracker on the
wall clock), so it takes seconds, not the minute of a walking scene.
"""
from __future__ import annotations

import os
import re
import signal
import subprocess
import threading
import time
from pathlib import Path
from domains import domain

ROOT = Path(__file__).resolve().parents[1]
WALKERS = ROOT / 'test' / 'data' / 'e2e_walkers.yaml'
ENV = {**os.environ, 'OMP_NUM_THREADS': '1'}

SMALL_GRAPH = f"""
description: crowd + tracker on the wall clock (launcher fault tests)
use_sim_time: false
scenario: {WALKERS}
record: [/mocap/pedestrians, /perception/pedestrian_tracks]
nodes:
  - package: szn_sim
    executable: crowd_sim
    parameter_files: [package://szn_sim/config/crowd_sim.yaml]
    parameters: {{kind: orca, robot_start: [0.0, 0.0], seed: 1}}
  - package: szn_perception
    executable: pedestrian_tracker
    parameter_files: [package://szn_perception/config/pedestrian_tracker.yaml]
    respawn: true
"""


def alive(pid: int) -> bool:
    """Whether a process exists and is not a zombie."""
    try:
        state = Path(f'/proc/{pid}/stat').read_text().rsplit(')', 1)[1].split()[0]
    except (FileNotFoundError, ProcessLookupError, IndexError):
        return False
    return state not in ('Z', 'X')


class Output:
    """The launcher's output lines, read on a thread; wait() blocks on a pattern."""

    def __init__(self, proc: subprocess.Popen) -> None:
        self.lines: list[str] = []
        self._cond = threading.Condition()
        self._thread = threading.Thread(target=self._read, args=(proc,), daemon=True)
        self._thread.start()

    def _read(self, proc: subprocess.Popen) -> None:
        for line in proc.stdout:
            with self._cond:
                self.lines.append(line)
                self._cond.notify_all()

    def text(self) -> str:
        with self._cond:
            return ''.join(self.lines)

    def wait(self, pattern: str, count: int = 1, timeout: float = 90.0) -> list[str]:
        """The first ``count`` matches of ``pattern``; AssertionError with the output on
        timeout."""
        deadline = time.monotonic() + timeout
        with self._cond:
            while True:
                found = re.findall(pattern, ''.join(self.lines))
                if len(found) >= count:
                    return found[:count]
                left = deadline - time.monotonic()
                assert left > 0, f'no {count} x {pattern!r} in:\n' + ''.join(self.lines)[-3000:]
                self._cond.wait(timeout=min(left, 0.5))


def test_kill_9_of_the_launcher_stops_every_node_and_the_bag_is_closed(
        tmp_path: Path) -> None:
    from szn_util.bag.mcap_io import BagReader
    launch_file, bag = tmp_path / 'small.yaml', tmp_path / 'run.mcap'
    launch_file.write_text(SMALL_GRAPH)
    p = subprocess.Popen(['szn', 'launch', str(launch_file), '--domain-id', str(domain()),
                          '--record', str(bag), '--timeout', '120', '--color', 'never'],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=ENV)
    out = Output(p)
    try:
        pids = [int(x) for x in out.wait(r'started \S+ \(pid (\d+)\)', count=3)]
        # the recorder has subscribed and the tracker has heard the crowd
        out.wait(r'recording /perception/pedestrian_tracks')
        out.wait(r'recording /mocap/pedestrians')
        p.kill()                                  # SIGKILL: the launcher cleans up nothing
        p.wait(timeout=10)
        deadline = time.monotonic() + 10.0
        while time.monotonic() < deadline and any(alive(pid) for pid in pids):
            time.sleep(0.1)
        left = [pid for pid in pids if alive(pid)]
    finally:
        for pid in pids if 'pids' in locals() else []:
            if alive(pid):
                os.kill(pid, signal.SIGKILL)
    assert not left, f'still running after the launcher died: {left}\n' + out.text()[-3000:]
    with BagReader(bag) as reader:                # not --recover: closed with its summary
        counts = {t.name: t.count for t in reader.summary.topics}
    assert '/mocap/pedestrians' in counts, counts


def test_a_node_that_fails_at_start_is_given_up_and_the_launch_stops(tmp_path: Path) -> None:
    # on sim time with no clock in the graph, so --duration can never fire: only the
    # respawn limit ends this launch (it used to respawn the node forever)
    launch_file = tmp_path / 'failing.yaml'
    launch_file.write_text(SMALL_GRAPH.replace('use_sim_time: false', 'use_sim_time: true')
                           + 'duration: 5.0\n')
    t0 = time.monotonic()
    p = subprocess.run(['szn', 'launch', str(launch_file), '--domain-id', str(domain()),
                        '--set', 'pedestrian_tracker.warn_period=soon', '--timeout', '150',
                        '--color', 'never'],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=ENV,
                       timeout=200)
    took = time.monotonic() - t0
    out = p.stdout
    assert p.returncode == 4, out[-3000:]                 # a node failed
    for delay in (1, 2, 4):                               # doubling from respawn_delay
        assert f'pedestrian_tracker exited with 2; respawning in {delay} s' in out, out
    assert 'stopping: pedestrian_tracker failed 4 times in a row, each within 10 s of its ' \
        'start (last exit code 2): not respawned again' in out, out[-3000:]
    assert out.count('started pedestrian_tracker') == 4 and took < 140, (took, out[-3000:])
    assert re.search(r'exit codes: .*crowd_sim 0.*pedestrian_tracker 2', out), out[-3000:]
    assert 'Traceback' not in out


def test_a_recording_that_fills_the_disk_is_reported_incomplete(tmp_path: Path) -> None:
    # a file-size limit on the launcher and its children stands in for a full disk: the
    # recorder's bag hits it within seconds; the launch goes on, then says so
    import json
    import resource

    from szn_util.bag.mcap_io import BagReader
    limit = 15_000             # [B]; the 12 s write about 35 kB
    launch_file, bag = tmp_path / 'small.yaml', tmp_path / 'run.mcap'
    summary = tmp_path / 'summary.json'
    launch_file.write_text(SMALL_GRAPH + 'duration: 12.0\n')
    p = subprocess.run(['szn', 'launch', str(launch_file), '--domain-id', str(domain()),
                        '--record', str(bag), '--summary', str(summary), '--timeout', '120',
                        '--color', 'never'],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=ENV,
                       timeout=200, preexec_fn=lambda: resource.setrlimit(
                           resource.RLIMIT_FSIZE, (limit, limit)))
    out = p.stdout
    assert p.returncode == 5, out[-3000:]                 # the recording is incomplete
    assert 'Traceback' not in out, out[-3000:]
    assert re.search(r'summary: .*recording INCOMPLETE \(recorder exit 1\)', out), out[-3000:]
    errors = [line for line in out.splitlines() if 'szn bag record: error' in line]
    assert len(errors) == 1 and 'messages kept' in errors[0], out[-3000:]
    assert json.loads(summary.read_text())['recording_complete'] is False
    with BagReader(bag) as reader:                        # readable, no --recover
        assert reader.summary.message_count > 0 and not reader.damage
    assert bag.stat().st_size <= limit


# a launcher whose own ROS teardown blocks inside one C call that holds the interpreter
# lock (as Fast DDS did on a shared-memory port a stopped node left locked): the patch
# goes in through sitecustomize, in the launcher only
BLOCKING_TEARDOWN = """
import sys
if sys.argv[1:2] == ['launch']:
    import ctypes
    from szn_cli.launch.monitor import LaunchMonitor

    def destroy_node(self):
        ctypes.PyDLL(None).sleep(120)

    LaunchMonitor.destroy_node = destroy_node
"""


def test_a_teardown_that_blocks_still_ends_with_the_summary_and_the_runs_code(
        tmp_path: Path) -> None:
    import json
    from szn_cli.launch_cmd import TEARDOWN_S
    (tmp_path / 'sitecustomize.py').write_text(BLOCKING_TEARDOWN)
    launch_file, summary = tmp_path / 'small.yaml', tmp_path / 'summary.json'
    launch_file.write_text(SMALL_GRAPH + 'duration: 3.0\n')
    env = {**ENV, 'PYTHONPATH': os.pathsep.join([str(tmp_path), ENV.get('PYTHONPATH', '')])}
    t0 = time.monotonic()
    p = subprocess.run(['szn', 'launch', str(launch_file), '--domain-id', str(domain()),
                        '--summary', str(summary), '--timeout', '60', '--color', 'never'],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env,
                       timeout=120)
    took, out = time.monotonic() - t0, p.stdout
    # the summary was out before the teardown, and the run's code is the exit code
    assert json.loads(summary.read_text())['reason'].startswith('duration'), out[-3000:]
    line = re.search(r"the ROS teardown did not end within \S+ s of the summary .*"
                     r"exiting with the run's code (\d+)", out)
    assert line and p.returncode == int(line.group(1)), (p.returncode, out[-3000:])
    assert out.index('summary: ') < line.start()
    assert took < 3.0 + TEARDOWN_S + 40, took

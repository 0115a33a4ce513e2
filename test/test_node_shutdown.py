"""Every node of the graph stops cleanly on SIGINT and SIGTERM, every time: exit code 0
within 2 s, no traceback (issue: 3 of 13 stops printed `RCLError: publisher's context is
invalid` or `take_message` errors, and once the low level ignored SIGINT and SIGTERM).

The six nodes run together as the short e2e scene's graph (so messages flow through every
callback while the signal arrives), started from the launch file's own command lines on
a private domain, and are signalled at a random moment after they appear in the graph:
five rounds of SIGINT and two of SIGTERM (about 40 s here); two more rounds signal at a
random moment of the start (1-8 s after the processes were started: imports, rclpy,
construction; issue 24 item 6: a Ctrl-C in crowd_sim's first seconds was cut short by the
watchdog). A stop cut short by the watchdog of `spin_node` counts as a failure too,
unless it was rclpy's teardown of the node's DDS entities that ran over (the node still
exits 0 within the 2 s: :mod:`szn_util.hard_exit`).
"""
from __future__ import annotations

import os
import random
import signal
import subprocess
import time
from pathlib import Path
from types import SimpleNamespace

import pytest
from domains import domain
from szn_util.stop import stop_cut

ROOT = Path(__file__).resolve().parents[1]
LAUNCH = ROOT / 'test' / 'data' / 'e2e_launch.yaml'
NODES = ('digit_bridge', 'lowlevel_controller', 'crowd_sim', 'pedestrian_tracker',
         'szn_prediction', 'szn_mpc')
STOP_WITHIN_S = 2.0


def graph_commands() -> dict[str, list[str]]:
    """The node command lines `szn launch` would run for the e2e scene."""
    from szn_cli.launch.spec import load
    from szn_cli.launch_cmd import build_children
    args = SimpleNamespace(only=None, exclude=None, viewer=False, record=None)
    children, _ = build_children(load(LAUNCH), args, {})
    return {c.name: c.argv for c in children}


class Probe:
    """An rclpy node on the test's domain that lists the graph's node names."""

    def __init__(self, domain_id: int) -> None:
        import rclpy
        self.context = rclpy.Context()
        rclpy.init(context=self.context, domain_id=domain_id)
        self.node = rclpy.create_node('shutdown_probe', context=self.context)

    def wait_for_nodes(self, names: tuple[str, ...], procs, timeout: float = 120.0) -> None:
        deadline = time.monotonic() + timeout
        while True:
            present = set(self.node.get_node_names())
            if present >= set(names):
                return
            dead = {n: p.returncode for n, p in procs.items() if p.poll() is not None}
            assert not dead, f'exited before the signal: {dead}'
            assert time.monotonic() < deadline, f'never in the graph: {set(names) - present}'
            time.sleep(0.1)

    def close(self) -> None:
        self.node.destroy_node()
        self.context.try_shutdown()


def run_round(commands: dict[str, list[str]], sig: int, tmp: Path, rng: random.Random,
              at_start: bool = False):
    """Start the graph, signal every node at once (``at_start``: while they start),
    return {node: (exit code, seconds to exit, output)}."""
    domain_id = domain()
    env = {**os.environ, 'ROS_DOMAIN_ID': str(domain_id), 'OMP_NUM_THREADS': '1',
           'PYTHONUNBUFFERED': '1'}
    probe = Probe(domain_id)
    procs, logs = {}, {}
    try:
        for name in NODES:
            logs[name] = open(tmp / f'{name}.log', 'w+')
            procs[name] = subprocess.Popen(commands[name], stdout=logs[name],
                                           stderr=subprocess.STDOUT, env=env,
                                           stdin=subprocess.DEVNULL, start_new_session=True)
        if at_start:
            time.sleep(rng.uniform(1.0, 8.0))  # importing, building, matching
        else:
            probe.wait_for_nodes(NODES, procs)
            time.sleep(rng.uniform(0.0, 1.5))  # anywhere in start-up or in the walk
        sent = time.monotonic()
        for p in procs.values():
            p.send_signal(sig)
        result = {}
        for name, p in procs.items():
            try:
                p.wait(timeout=max(STOP_WITHIN_S + sent - time.monotonic(), 0.0) + 10.0)
            except subprocess.TimeoutExpired:
                pass
            result[name] = [p.returncode, time.monotonic() - sent]
    finally:
        for p in procs.values():
            if p.poll() is None:
                p.kill()
                p.wait()
        probe.close()
    for name, log in logs.items():
        log.seek(0)
        result[name].append(log.read())
        log.close()
    return result


@pytest.mark.parametrize('sig, at_start', [(signal.SIGINT, False)] * 5
                         + [(signal.SIGTERM, False)] * 2 + [(signal.SIGINT, True)] * 2,
                         ids=[f'sigint-{i}' for i in range(5)] + ['sigterm-0', 'sigterm-1']
                         + ['sigint-at-start-0', 'sigint-at-start-1'])
def test_every_node_exits_0_soon_after_a_signal(sig: int, at_start: bool,
                                                tmp_path: Path) -> None:
    rng = random.Random()
    result = run_round(graph_commands(), sig, tmp_path, rng, at_start)
    bad = {name: (code, round(dt, 2), out[-4000:])
           for name, (code, dt, out) in result.items()
           if code != 0 or 'Traceback' in out or stop_cut(out) == 'elsewhere'}
    # Fast DDS blocks rclpy's teardown of a node's entities for seconds, holding the
    # interpreter lock, when a whole graph stops at once on a loaded machine (4 of 22
    # rounds here with two busy loops beside the graph); the node still exits 0 in time
    rclpy_cuts = [name for name, (_, _, out) in result.items()
                  if stop_cut(out) == 'rclpy_teardown']
    if rclpy_cuts:  # measured, not a failure: shown with -rP / -s
        print(f'rclpy teardown cut short in {rclpy_cuts}')
    if bad:     # the whole tail (pytest's assertion repr cuts the middle: the stack)
        report = '\n'.join(f'{name}: exit {code} after {dt} s\n{out}'
                           for name, (code, dt, out) in bad.items())
        pytest.fail(report, pytrace=False)
    # wall time from the signal until each had exited (every node measured in turn, so a
    # later one's figure includes the wait for the earlier ones)
    slow = {name: round(dt, 2) for name, (_, dt, _) in result.items() if dt > STOP_WITHIN_S}
    assert not slow, slow

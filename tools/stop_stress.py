#!/usr/bin/env python3
"""Stop the six-node e2e graph many times under load and count the slow or unclean stops.

Each round starts the nodes of ``test/data/e2e_launch.yaml`` from the launcher's own
command lines on a private ROS domain, waits a random time (``--delay``: from the start,
so a signal may arrive while a node is still importing or building itself, or once it is
in the graph and walking) and signals every node at once as ``szn launch`` does at a
stop: SIGINT, SIGTERM after ``--sigint-wait`` s, SIGKILL after ``--sigterm-wait`` s more.
``--busy N`` runs N busy-loop processes beside the graph (a loaded machine). Prints one
line per round and a table per node: stops, exits after SIGINT alone, needing SIGTERM or
SIGKILL, stops the watchdog cut short (in the node's code; in rclpy's teardown, which
Fast DDS blocks for seconds under load: not counted as unclean), tracebacks, and the
slowest exit.

    flock /tmp/szn-heavy.lock python tools/stop_stress.py --rounds 20 --busy 6

``--planner-only`` starts szn_mpc alone (wall clock) beside a driver node in this process
that plays the low level and the prediction (a touchdown every 0.4 s and its prediction of
12 pedestrians), so that every stop lands among solves; two processes, not the graph.
"""
from __future__ import annotations

import argparse
import json
import multiprocessing
import os
import random
import signal
import subprocess
import sys
import time
from pathlib import Path
from types import SimpleNamespace

from szn_util.stop import stop_cut

ROOT = Path(__file__).resolve().parents[1]
LAUNCH = ROOT / 'test' / 'data' / 'e2e_launch.yaml'
NODES = ('digit_bridge', 'lowlevel_controller', 'crowd_sim', 'pedestrian_tracker',
         'szn_prediction', 'szn_mpc')


def graph_commands() -> dict[str, list[str]]:
    """The node command lines `szn launch` runs for the e2e scene."""
    from szn_cli.launch.spec import load
    from szn_cli.launch_cmd import build_children
    args = SimpleNamespace(only=None, exclude=None, viewer=False, record=None)
    children, _ = build_children(load(LAUNCH), args, {})
    return {c.name: c.argv for c in children}


def planner_only_commands() -> dict[str, list[str]]:
    """szn_mpc as the e2e scene runs it, on the wall clock, paired with the driver."""
    exe, ros_args, params, path = graph_commands()['szn_mpc'][:4]   # and the file
    assert (ros_args, params) == ('--ros-args', '--params-file')
    return {'szn_mpc': [exe, ros_args, params, path, '-p', 'use_sim_time:=false', '-p',
                        'lowlevel_node:=stop_driver', '-p', 'prediction_node:=stop_driver',
                        '-r', '__node:=szn_mpc']}


class Driver:
    """The low level and the prediction for a planner alone, on a thread of this process."""

    def __init__(self, domain_id: int) -> None:
        import threading

        import rclpy
        from geometry_msgs.msg import PoseStamped
        from szn_msgs.msg import LipState, PedestrianPredictionArray, Zonotope, \
            ZonotopeSequence
        from szn_util import interfaces as ifc
        self.context = rclpy.Context()
        rclpy.init(context=self.context, domain_id=domain_id)
        self.node = rclpy.create_node('stop_driver', context=self.context)
        goal_pub = self.node.create_publisher(PoseStamped, 'goal_pose', ifc.LATCHED)
        lip_pub = self.node.create_publisher(LipState, 'robot/lip_state', 10)
        pred_pub = self.node.create_publisher(PedestrianPredictionArray,
                                              'prediction/pedestrians', 10)
        goal = PoseStamped()
        goal.header.frame_id = 'world'
        goal.pose.position.x = 8.0
        goal_pub.publish(goal)
        self.step = 0

        def touchdown() -> None:
            goal_pub.publish(goal)
            stamp = self.node.get_clock().now().to_msg()
            lip = LipState(x=0.0, y=0.0, sagittal_velocity=0.3, step_index=self.step,
                           stance_foot=self.step % 2)
            lip.header.stamp, lip.header.frame_id = stamp, 'world'
            lip_pub.publish(lip)
            pred = PedestrianPredictionArray()
            pred.header.stamp = pred.tracks_stamp = pred.latest_detection_stamp = stamp
            pred.header.frame_id = 'world'
            for k in range(12):
                seq = ZonotopeSequence(agent_id=k + 1, step_duration=0.4)
                xy = [1.0 + 0.5 * (k % 4), -1.5 + 1.0 * (k // 4)]
                box = [0.3, 0.0, 0.0, 0.3, 0.0, 0.0, 0.0, 0.0]      # 4 generators
                seq.zonotopes = [Zonotope(center=xy, generators=box) for _ in range(7)]
                pred.predictions.append(seq)
            pred_pub.publish(pred)
            self.step += 1

        self.node.create_timer(0.4, touchdown)
        self.statuses: list[int] = []       # the planner's, one per solve
        from szn_msgs.msg import PlannerStatus
        self.node.create_subscription(PlannerStatus, 'planner/status',
                                      lambda m: self.statuses.append(m.status), 10)
        from rclpy.executors import SingleThreadedExecutor
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self.thread = threading.Thread(target=self.executor.spin, daemon=True)
        self.thread.start()

    def close(self) -> None:
        self.executor.shutdown()
        self.node.destroy_node()
        self.context.try_shutdown()


def busy() -> None:
    """A busy loop (one core's worth of load) until terminated."""
    while True:
        pass


def one_round(commands: dict[str, list[str]], delay: float, domain_id: int,
              sigint_wait: float, sigterm_wait: float, logs: Path) -> dict[str, dict]:
    """Start, wait ``delay`` s, stop; {node: {code, seconds, escalation, output}}."""
    env = {**os.environ, 'ROS_DOMAIN_ID': str(domain_id), 'OMP_NUM_THREADS': '1',
           'PYTHONUNBUFFERED': '1'}
    procs, files = {}, {}
    for name in commands:
        files[name] = open(logs / f'{name}.log', 'w+')
        procs[name] = subprocess.Popen(commands[name], stdout=files[name],
                                       stderr=subprocess.STDOUT, env=env,
                                       stdin=subprocess.DEVNULL, start_new_session=True)
    time.sleep(delay)
    sent = time.monotonic()
    done: dict[str, tuple[int, float, str]] = {}
    for sig, wait in ((signal.SIGINT, sigint_wait), (signal.SIGTERM, sigterm_wait),
                      (signal.SIGKILL, 5.0)):
        live = [n for n, p in procs.items() if n not in done]
        for n in live:
            try:
                os.killpg(procs[n].pid, sig)
            except ProcessLookupError:
                pass
        deadline = time.monotonic() + wait
        while time.monotonic() < deadline and len(done) < len(procs):
            for n in live:
                if n not in done and procs[n].poll() is not None:
                    done[n] = (procs[n].returncode, time.monotonic() - sent, sig.name)
            time.sleep(0.01)
        if len(done) == len(procs):
            break
    out = {}
    for n, f in files.items():
        procs[n].wait()
        f.seek(0)
        code, dt, by = done.get(n, (procs[n].returncode, time.monotonic() - sent, 'SIGKILL'))
        out[n] = {'code': code, 'seconds': round(dt, 2), 'by': by, 'output': f.read()}
        f.close()
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--rounds', type=int, default=20)
    ap.add_argument('--busy', type=int, default=0, help='busy-loop processes beside it')
    ap.add_argument('--delay', type=float, nargs=2, default=(0.5, 15.0), metavar=('LO', 'HI'),
                    help='seconds from the start to the signal, uniform [s]')
    ap.add_argument('--sigint-wait', type=float, default=8.0, help="szn launch's: 8 s")
    ap.add_argument('--sigterm-wait', type=float, default=3.0, help="szn launch's: 3 s")
    ap.add_argument('--seed', type=int, default=None)
    ap.add_argument('--logs', type=Path, default=Path('out/stop_stress'))
    ap.add_argument('--json', type=Path, default=None, help='every round, as JSON')
    ap.add_argument('--planner-only', action='store_true',
                    help='szn_mpc alone beside a driver in this process')
    args = ap.parse_args(argv)
    rng = random.Random(args.seed)
    commands = planner_only_commands() if args.planner_only else graph_commands()
    args.logs.mkdir(parents=True, exist_ok=True)
    loops = [multiprocessing.Process(target=busy, daemon=True) for _ in range(args.busy)]
    for p in loops:
        p.start()
    rounds = []
    try:
        for i in range(args.rounds):
            delay = rng.uniform(*args.delay)
            domain_id = rng.randint(210, 230)
            driver = Driver(domain_id) if args.planner_only else None
            try:
                res = one_round(commands, delay, domain_id, args.sigint_wait,
                                args.sigterm_wait, args.logs)
            finally:
                if driver is not None:
                    driver.close()
                    res['szn_mpc']['solves'] = len(driver.statuses)
            rounds.append({'delay': round(delay, 2), 'load': os.getloadavg()[0],
                           'nodes': res})
            bad = {n: (r['code'], r['seconds'], r['by']) for n, r in res.items()
                   if r['code'] != 0 or r['by'] != 'SIGINT' or r['seconds'] > 2.0
                   or stop_cut(r['output']) == 'elsewhere' or 'Traceback' in r['output']}
            solves = f', {res["szn_mpc"]["solves"]} solves' if args.planner_only else ''
            print(f'round {i + 1}: signal at {delay:.1f} s, load {os.getloadavg()[0]:.1f}, '
                  f'slowest {max(r["seconds"] for r in res.values()):.2f} s{solves}'
                  + (f', bad {bad}' if bad else ''), flush=True)
            for n, r in res.items():
                if n in bad:
                    (args.logs / f'round{i + 1}_{n}.log').write_text(r['output'])
    finally:
        for p in loops:
            p.terminate()
    print(f'{"node":22s} stops  SIGINT  SIGTERM  SIGKILL  code!=0  watchdog  rclpy_cut  '
          'traceback  slowest [s]')
    for n in commands:
        rs = [r['nodes'][n] for r in rounds]
        print(f'{n:22s} {len(rs):5d} {sum(r["by"] == "SIGINT" for r in rs):7d} '
              f'{sum(r["by"] == "SIGTERM" for r in rs):8d} '
              f'{sum(r["by"] == "SIGKILL" for r in rs):8d} '
              f'{sum(r["code"] != 0 for r in rs):8d} '
              f'{sum(stop_cut(r["output"]) == "elsewhere" for r in rs):9d} '
              f'{sum(stop_cut(r["output"]) == "rclpy_teardown" for r in rs):10d} '
              f'{sum("Traceback" in r["output"] for r in rs):10d} '
              f'{max(r["seconds"] for r in rs):11.2f}')
    if args.json:
        for r in rounds:
            for res in r['nodes'].values():
                res['output'] = res['output'][-2000:]
        args.json.write_text(json.dumps(rounds, indent=1))
    clean = all(r['by'] == 'SIGINT' and r['code'] == 0 and stop_cut(r['output']) != 'elsewhere'
                for rd in rounds for r in rd['nodes'].values())
    return 0 if clean else 1


if __name__ == '__main__':
    sys.exit(main())

"""`szn bench --ray` and `szn walk-test --envelope --ray`: trials and envelope rows as Ray
tasks on a local Ray instance (2 CPUs, no dashboard) give what --jobs 1 gives; a head that
is not there fails in one line; nothing but --ray imports Ray."""
import json
import os
import socket
import subprocess
import sys

import pytest

from command_line import main
from szn_bench import ray_pool
from szn_bench.walking import envelope_search as es

# what depends on the machine's speed, not on the trial (and the options naming where the
# trials ran and where the JSON went)
TIMING = {'solve_times', 'solve_time_s', 'frequency_hz', 'wall_time', 'touchdown_times'}
WHERE = {'jobs', 'ray', 'json'}


@pytest.fixture(scope='module')
def local_ray():
    """The local instance `--ray` starts, of 2 CPUs, for this module (its `szn` runs join
    it rather than each starting one: a start takes ~8 s here). It starts even where
    RAY_ADDRESS names a cluster (as a `ray start` on this machine makes Ray's own default
    join it, and refuse num_cpus)."""
    os.environ['RAY_ADDRESS'] = '127.0.0.1:1'
    try:
        with ray_pool.connect('', 2) as pool:
            assert ray_pool.cluster_line() == '2 CPUs on 1 node'
            yield pool
    finally:
        del os.environ['RAY_ADDRESS']


@pytest.fixture
def submitted(monkeypatch) -> list:
    """The items handed to Ray (to see that the runs did go there)."""
    items: list = []
    submit = ray_pool.RayExecutor.submit

    def spy(self, fn, *args):
        items.append(args[0])
        return submit(self, fn, *args)
    monkeypatch.setattr(ray_pool.RayExecutor, 'submit', spy)
    return items


def _results(path) -> dict:
    """The bench JSON without its timing keys and the options naming where it ran."""
    def strip(x):
        if isinstance(x, dict):
            return {k: strip(v) for k, v in x.items() if k not in TIMING}
        if isinstance(x, list):
            return [strip(v) for v in x]
        return x
    doc = strip(json.loads(path.read_text()))
    doc['args'] = {k: v for k, v in doc['args'].items() if k not in WHERE}
    return doc


def _bench_on_ray_and_in_process(tmp_path, options: list[str]) -> tuple[dict, dict]:
    base = ['bench', *options, '--set', 'szn_mpc.time_budget=10']   # no timeouts
    assert main(base + ['--jobs', '1', '--json', str(tmp_path / 'jobs.json')]) == 0
    assert main(base + ['--ray', '--json', str(tmp_path / 'ray.json')]) == 0
    return _results(tmp_path / 'jobs.json'), _results(tmp_path / 'ray.json')


def test_a_bench_on_ray_gives_the_json_of_one_process(local_ray, submitted, tmp_path) -> None:
    jobs, ray = _bench_on_ray_and_in_process(
        tmp_path, ['--trials', '2', '--planners', 'decoupled,straight', '--pedestrians', '6',
                   '--max-steps', '10', '--seed', '4'])
    assert [(s.planner, s.seed) for s in submitted] == [
        ('decoupled', 4), ('decoupled', 5), ('straight', 4), ('straight', 5)]
    assert ray == jobs
    trials = jobs['trials']['decoupled']
    assert len(trials) == 2 and trials[0]['steps'] == 10 and trials[0]['speeds']
    assert trials[0]['start'] != trials[1]['start']          # the seeds differ


def test_the_mujoco_bench_on_ray_gives_the_json_of_one_process(local_ray, submitted,
                                                               tmp_path) -> None:
    jobs, ray = _bench_on_ray_and_in_process(
        tmp_path, ['--robot-model', 'mujoco', '--trials', '2', '--planners', 'decoupled',
                   '--pedestrians', '5', '--max-steps', '4', '--seed', '3'])
    assert len(submitted) == 2
    assert ray == jobs
    assert all(len(t['commands']) == 4 for t in jobs['trials']['decoupled'])


def test_envelope_rows_on_ray_are_the_rows_of_one_process(local_ray, submitted) -> None:
    def speeds(search):
        best = search.ladder((0.0, 0.5), lambda v: [search.case('speed', v)])
        return best, json.dumps(list(search.rows.items()), default=str)
    serial = speeds(es.Search(20))
    assert speeds(es.Search(20, pool=local_ray)) == serial
    assert [c.name for c in submitted] == ['v+0.00', 'v+0.50']   # both rows went at once
    assert serial[0] == 0.5


def test_an_item_raises_its_own_exception_through_ray(local_ray) -> None:
    with pytest.raises(ValueError, match='invalid literal') as err:
        local_ray.submit(int, 'x').result(timeout=60)
    assert type(err.value) is ValueError                    # not Ray's wrapper


def test_an_unreachable_head_is_one_line_and_exit_2(capsys) -> None:
    with socket.socket() as s:                # a port nothing listens on
        s.bind(('127.0.0.1', 0))
        port = s.getsockname()[1]
    assert main(['bench', '--ray', f'127.0.0.1:{port}', '--trials', '1']) == 2
    err = capsys.readouterr().err.strip()
    assert err == (f'szn bench: --ray 127.0.0.1:{port}: no Ray head there (connection '
                   f'refused); start one with `ray start --head --port {port}`')
    assert main(['walk-test', '--envelope', 'out.yaml', '--ray', 'ray://h:10001']) == 2
    assert 'HOST[:PORT]' in capsys.readouterr().err
    assert main(['bench', '--ray', 'h:6379', '--jobs', '2']) == 2
    assert capsys.readouterr().err.count('\n') == 1


def test_only_ray_runs_import_ray() -> None:
    code = ('import argparse, sys\n'
            'from szn_bench import bench_cmd, fault_report, parallel\n'
            'from szn_bench.walking import walk_test_cmd\n'
            'for m in (bench_cmd, walk_test_cmd):\n'
            '    p = argparse.ArgumentParser()\n'
            '    m.add_arguments(p)\n'
            '    p.parse_args(["--jobs", "2"])\n'
            'with parallel.Workers(2).pool() as pool:\n'
            '    assert pool.submit(abs, -1).result() == 1\n'
            'print(sorted(m for m in sys.modules if m == "ray" or m.startswith("ray.")))\n')
    out = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                         check=True).stdout
    assert out.strip() == '[]'

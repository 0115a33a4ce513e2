"""`szn bench --density-sweep`: crowds up to 120 in the 14 x 14 m scene, the sweep's
metrics, JSON and figure (szn_bench.density)."""
from __future__ import annotations

import json

import pytest

from command_line import main
from szn_bench.density import parse_counts, summarize_count
from szn_bench.episode import run_trial
from szn_bench.trial import TrialResult, TrialSpec


def test_counts_are_parsed_and_checked() -> None:
    assert parse_counts('120,10,30,60,30') == [10, 30, 60, 120]
    for bad in ('', '10,x', '0,10', '10,121'):
        with pytest.raises(ValueError, match='--density-sweep'):
            parse_counts(bad)


def test_a_trial_among_120_pedestrians_records_each_touchdown() -> None:
    # 120 people spawn 0.8 m apart in the 14 x 14 m scene (the bench refused more than
    # 60); the trial loop records each touchdown's latency and how many were predicted
    res = run_trial(TrialSpec('decoupled', pedestrians=120, seed=1, max_steps=3))
    assert len(res.touchdown_times) == len(res.solve_times) == len(res.pedestrians_planned) == 3
    assert all(lat >= solve > 0 for lat, solve in zip(res.touchdown_times, res.solve_times))
    # szn_prediction's cap: at most max_pedestrians (30) nearest within 4 m
    assert all(0 <= n <= 30 for n in res.pedestrians_planned)


def test_the_summary_counts_touchdowns_without_a_command() -> None:
    def trial(latencies, safe_distance, fault):
        return TrialResult(spec={}, reached=True, steps=len(latencies), start=[0, 0],
                           goal=[1, 1], solve_times=[0.5 * t for t in latencies],
                           touchdown_times=latencies, pedestrians_planned=[3] * len(latencies),
                           fallbacks=[0] * len(latencies), min_distance=safe_distance,
                           at_fault_intrusions=fault)
    s = summarize_count([trial([0.01, 0.5, 0.02], 0.7, 0), trial([0.45, 0.01], 0.3, 2)], 0.4)
    assert s['touchdowns_without_command'] == 2
    assert s['safe_rate'] == 0.5 and s['at_fault_rate'] == 0.5 and s['success_rate'] == 1.0
    assert s['solves'] == 5 and s['pedestrians_planned_max'] == 3
    assert s['solve_time_p50_s'] == pytest.approx(0.01)


def test_density_sweep_cli_writes_json_and_figure(tmp_path, capsys) -> None:
    out = tmp_path / 'density'
    assert main(['bench', '--density-sweep', '5,120', '--planners', 'decoupled',
                 '--trials', '1', '--max-steps', '2', '--out', str(out)]) == 0
    data = json.loads((out / 'density.json').read_text())
    rows = data['planners']['decoupled']
    assert set(rows) == {'5', '120'}
    for r in rows.values():
        assert r['trials'] == 1 and r['solves'] == 2
        assert r['solve_time_p99_s'] >= r['solve_time_p50_s'] > 0
    assert (out / 'density.png').stat().st_size > 10_000
    assert 'decoupled      120' in capsys.readouterr().out


@pytest.mark.parametrize('argv', [
    ['--density-sweep', '10,30'],                                    # no --out
    ['--density-sweep', '10,500', '--out', 'x'],
    ['--density-sweep', '10', '--out', 'x', '--scenario', 'hw_oncoming_pair'],
    ['--out', 'x'],                                                  # --out alone
    ['--pedestrians', '121'],
])
def test_bad_density_options_are_one_line_and_exit_2(argv, capsys) -> None:
    assert main(['bench', *argv]) == 2
    assert len(capsys.readouterr().err.strip().splitlines()) == 1

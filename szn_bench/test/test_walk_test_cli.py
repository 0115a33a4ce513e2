"""szn walk-test: the quick in-process benchmark writes its metrics and plots."""
import json

from command_line import main


def test_quick_walk_test_writes_json_and_plots(tmp_path, capsys) -> None:
    out = tmp_path / 'wt.json'
    code = main(['walk-test', '--quick', '--conditions', 'v0.4,push_lateral', '--json',
                 str(out), '--plots', str(tmp_path / 'plots'), '--quiet'])
    assert code == 0
    text = capsys.readouterr().out
    assert 'v0.4' in text and 'push_lateral' in text
    doc = json.loads(out.read_text())
    results = {r['name']: r for r in doc['results']}
    assert set(results) == {'v0.4', 'push_lateral'}
    for r in results.values():
        assert r['steps'] == 16 and r['falls'] == 0 and r['pass']['falls']
        assert r['real_time_factor'] > 0
    assert len(doc['touchdowns']['v0.4']['velocity']) == 16
    assert (tmp_path / 'plots' / 'v0.4.png').stat().st_size > 10000


def test_unknown_condition_is_a_usage_error(capsys) -> None:
    assert main(['walk-test', '--conditions', 'nope', '--quiet']) == 2
    assert 'unknown condition' in capsys.readouterr().err


def test_a_bad_envelope_cap_is_a_usage_error_before_any_row(tmp_path, capsys) -> None:
    out = tmp_path / 'env.yaml'
    assert main(['walk-test', '--envelope', str(out), '--envelope-cap', 'turn=wide',
                 '--quiet']) == 2
    assert "'turn=wide': 'wide' is not a number" in capsys.readouterr().err
    assert not out.exists()

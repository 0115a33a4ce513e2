"""ETH/UCY loading: sample windows, ego-relative frames, neighbours, bad data counted."""
import numpy as np
import pytest

from szn_planner.data.eth_ucy import DataError, LoadReport, build_samples, load_split, \
    read_tracks, split_files


def test_samples_are_ego_relative_windows(tmp_path) -> None:
    path = tmp_path / 'line.txt'
    # ped 1 walks +x at 0.5 m per step for 20 steps; ped 2 stands 1 m beside it
    rows = [f'{10 * k}\t1\t{0.5 * k}\t0\n' for k in range(20)]
    rows += [f'{10 * k}\t2\t{0.5 * k}\t1\n' for k in range(20)]
    path.write_text(''.join(sorted(rows, key=lambda r: int(r.split()[0]))))
    report = LoadReport()
    s = build_samples(read_tracks(path, report), report)
    assert len(s) == 2 * (20 - 16 + 1)
    first = np.flatnonzero(s.ped_id == 1)[0]
    np.testing.assert_allclose(s.past[first, -1], [0, 0])        # origin at the ego at t
    np.testing.assert_allclose(s.past[first, 0], [-3.5, 0])      # oldest first
    np.testing.assert_allclose(s.future[first, 0], [0.5, 0])
    np.testing.assert_allclose(s.goal[first], [0.5 * 19 - 0.5 * 7, 0])  # last track point
    assert s.frame[first] == 70
    nbr = np.flatnonzero(s.nbr_owner == first)
    assert len(nbr) == 1 and s.nbr_ped_id[nbr[0]] == 2
    np.testing.assert_allclose(s.nbr_past[nbr[0], -1], [0, 1])


def test_bad_rows_are_counted_not_fatal(tmp_path) -> None:
    path = tmp_path / 'bad.txt'
    good = [f'{10 * k}\t1\t{0.1 * k}\t0' for k in range(16)]
    path.write_text('\n'.join(good + ['garbage row', '0\t2\tnan\t1', '10\t3\t1\t2\t9',
                                      '0\t1\t5\t5', '500\t4\t1\t1']) + '\n')
    report = LoadReport()
    samples = build_samples(read_tracks(path, report), report)
    assert (report.malformed_rows, report.non_finite_rows, report.duplicate_rows) == (2, 1, 1)
    assert report.short_tracks == 1 and len(samples) == 1


def test_track_gaps_split_tracks(tmp_path) -> None:
    path = tmp_path / 'gap.txt'
    path.write_text(''.join(f'{f}\t1\t{f / 100}\t0\n' for f in list(range(0, 160, 10)) +
                            list(range(300, 460, 10))))
    report = LoadReport()
    tracks = read_tracks(path, report)
    assert report.track_gaps == 1 and [len(t.xy) for t in tracks] == [16, 16]


def test_split_errors_are_clear(tiny_data, tmp_path) -> None:
    with pytest.raises(DataError, match='splits.json'):
        split_files(tmp_path, 'univ', 'train')
    with pytest.raises(DataError, match='unknown held-out'):
        split_files(tiny_data, 'nowhere', 'train')


def test_load_split_reads_every_file(tiny_data) -> None:
    samples, report = load_split(tiny_data, 'univ', 'train')
    assert len(report.files) == 2 and len(samples) == report.samples > 0
    assert set(samples.scene) <= {'scene1', 'scene2'}
    assert np.all(np.linalg.norm(samples.nbr_past[:, -1], axis=-1) <= 4.0)

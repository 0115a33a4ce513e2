"""The ETH/UCY splits shipped in ``data/eth_ucy``: the default data folder of every
command, complete (every file ``splits.json`` names, as ``SHA256SUMS`` has it), and
overridden by ``SZN_DATA_DIR`` / ``--data-dir``. A clone of the repository evaluates,
trains and replays with nothing beside it (docs/results.md, "A fresh clone")."""
from __future__ import annotations

import hashlib
import json
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / 'data' / 'eth_ucy'
# git keeps a file under this size comfortably in every clone; the largest scene file,
# students001.txt, is about 0.9 MB
MAX_FILE_BYTES = 2_000_000


def test_the_default_data_folder_is_the_shipped_one(monkeypatch) -> None:
    from szn_util.workspace import default_data_dir
    monkeypatch.delenv('SZN_DATA_DIR', raising=False)
    assert default_data_dir(ROOT) == DATA
    monkeypatch.setenv('SZN_DATA_DIR', '/elsewhere/eth_ucy')
    assert default_data_dir(ROOT) == Path('/elsewhere/eth_ucy')


def test_every_split_file_is_shipped_as_its_checksum_says() -> None:
    sums = dict(reversed(line.split(maxsplit=1)) for line in
                (DATA / 'SHA256SUMS').read_text().splitlines())
    splits = json.loads((DATA / 'splits.json').read_text())['splits']
    assert sorted(splits) == ['eth', 'hotel', 'univ', 'zara1', 'zara2']
    named = {f for split in splits.values() for files in split.values() for f in files}
    assert named == set(sums), 'SHA256SUMS and splits.json name other files'
    for rel in sorted(named):
        data = (DATA / rel).read_bytes()
        assert hashlib.sha256(data).hexdigest() == sums[rel], rel
        assert len(data) < MAX_FILE_BYTES, rel
    shipped = {str(p.relative_to(DATA)) for p in DATA.rglob('*.txt')}
    assert shipped == named, 'a data file that no split reads'
    readme = (DATA / 'README.md').read_text()
    for citation in ('Pellegrini', 'ICCV 2009', 'Lerner', 'Crowds by example', 'Social GAN'):
        assert citation in readme, citation


@pytest.mark.parametrize('heldout', ['univ'])
def test_the_loaders_read_the_shipped_split(monkeypatch, heldout: str) -> None:
    from szn_planner.cli.common import default_data_dir
    from szn_planner.data.eth_ucy import split_files
    from szn_sim.crowd.replay import default_data_dir as replay_data_dir
    monkeypatch.delenv('SZN_DATA_DIR', raising=False)
    monkeypatch.setenv('SZN_WORKSPACE', str(ROOT))
    assert default_data_dir() == replay_data_dir() == DATA
    assert [p.name for p in split_files(DATA, heldout, 'test')] == \
        ['students001.txt', 'students003.txt']

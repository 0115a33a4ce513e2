"""Fixtures that several workspace test modules share, so that a graph run serves every
check that can be made on it."""
from __future__ import annotations

import pytest
from domains import domain
from test_e2e import replay, Replay


@pytest.fixture(scope='session')
def clean_replays() -> list[Replay]:
    """Two replays of the shipped mocap bag through the three onboard processes: the
    determinism and one-process checks of test_e2e compare their commands, and the
    perception-fault checks compare a faulty replay with the first."""
    return [replay(domain()), replay(domain())]

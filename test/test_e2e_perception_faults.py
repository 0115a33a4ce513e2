"""End to end: perception faults through the real tracker, prediction and planner nodes
(issue 13 items 3 and 4; about 30 s per replay here).

The shipped mocap bag (30 pedestrians, 13 s, the robot's touchdowns and the goal) is
copied with a fault in the mocap stream and replayed through
`szn_bringup/scenes/replay_mocap.yaml` (test_e2e's replay; the clean replay it is
compared with is the determinism test's, conftest.clean_replays):

- mocap silent, all NaN, or empty for 5 s mid-run: the planner answers PERCEPTION_STALE,
  commands no more than the stale speed cap and less than in the clean replay, stops,
  and is OK again once perception is back;
- single PoseArrays stamped +1.5 s, +1000 s and 0 among the good ones: dropped by the
  tracker, which stays on the crowd (no stale status, every command from detections
  stamped just before its touchdown).
"""
from __future__ import annotations

import math
from pathlib import Path

import pytest
from domains import domain

from test_e2e import MOCAP_BAG, replay, Replay, sec

FAULT_ON, FAULT_OFF = 16.0, 21.0        # bag time of the 5 s fault [s]
OUTLIERS = {16.0: 1.5, 18.0: 1000.0, 20.0: None}    # bag time: stamp offset (None: 0)
STALE_MAX_VELOCITY = 0.2                # szn_mpc's default [m/s]
DV = 0.2                                # the shipped envelope's speed change per step [m/s]
STATUS_PERCEPTION_STALE = 8


def faulty_bag(path: Path, fault: str) -> None:
    """The shipped bag with ``fault`` ('silent', 'nan', 'empty', 'outliers', 'none') in
    its mocap stream."""
    from geometry_msgs.msg import PoseArray
    from rclpy.serialization import deserialize_message, serialize_message
    from szn_util.bag.mcap_io import BagReader
    from szn_util.bag.mcap_writer import BagWriter
    outliers = dict(OUTLIERS)
    with BagReader(MOCAP_BAG) as reader, BagWriter(path) as writer:
        for t in reader.summary.topics:
            writer.add_topic(t.name, t.type, t.definition, t.offered_qos)
        for topic, data, log_ns, pub_ns in reader.messages():
            extra = None
            if topic == '/mocap/pedestrians':
                msg = deserialize_message(data, PoseArray)
                t = sec(msg.header.stamp)
                if fault in ('silent', 'nan', 'empty') and FAULT_ON <= t < FAULT_OFF:
                    if fault == 'silent':
                        continue
                    for pose in msg.poses:
                        pose.position.x = math.nan
                    if fault == 'empty':
                        msg.poses = []
                    data = serialize_message(msg)
                elif fault == 'outliers' and outliers and t >= min(outliers):
                    offset = outliers.pop(min(outliers))
                    stamp = 0.0 if offset is None else t + offset
                    msg.header.stamp.sec = int(stamp)
                    msg.header.stamp.nanosec = int(round((stamp % 1.0) * 1e9))
                    for pose in msg.poses:          # somewhere else: would be new tracks
                        pose.position.x += 3.0
                    extra = serialize_message(msg)
            writer.write(topic, data, log_ns, pub_ns)
            if extra is not None:
                writer.write(topic, extra, log_ns + 1, pub_ns + 1)


def by_touchdown(run: Replay) -> dict[float, tuple]:
    """{touchdown stamp: (command, status, (v at the plan's start, v commanded))} of a
    replay."""
    status = {s.step_index: s for s in run.status}
    plans = {p.first_step_index: tuple(p.com_sagittal_velocities[:2]) for p in run.plans}
    out = {sec(c.lip_state_stamp): (c, status.get(c.step_index), plans.get(c.step_index))
           for c in run.commands}
    # The bag's first touchdown comes 0.15 s (bag time) after its first mocap message,
    # and best-effort messages sent while the tracker's side of discovery completes are
    # lost (seen once in CI): that touchdown then has no detection and is stale, as it
    # should be. Every later one has detections.
    first = min(out, default=None)
    if first is not None and out[first][0].detection_stamp.sec == 0:
        del out[first]
    return out


def faulty_replay(tmp_path: Path, fault: str) -> dict[float, tuple]:
    """:func:`by_touchdown` of a replay of the bag with ``fault``."""
    bag = tmp_path / f'{fault}.mcap'
    faulty_bag(bag, fault)
    run = replay(domain(), bag=bag)
    assert 'exited with' not in run.out, run.out[-3000:]
    return by_touchdown(run)


@pytest.fixture(scope='module')
def clean(clean_replays) -> dict[float, tuple]:
    """The clean replay the determinism test made (conftest.clean_replays)."""
    return by_touchdown(clean_replays[0])


@pytest.mark.parametrize('fault', ['silent', 'nan', 'empty'])
def test_a_perception_outage_slows_then_stops_the_robot_and_recovers(
        tmp_path: Path, clean, fault: str) -> None:
    run = faulty_replay(tmp_path, fault)
    assert len(run) >= 30 and all(st is not None and v is not None
                                  for _, st, v in run.values()), len(run)
    assert all(math.isfinite(c.sagittal_velocity) for c, _, _ in run.values())
    before = [t for t in run if t < FAULT_ON]
    # stale from at most 1.5 s into the fault (the tracks coast for 1 s, the freshness
    # limit is 0.5 s) to its end
    during = [t for t in run if FAULT_ON + 1.5 <= t < FAULT_OFF]
    after = [t for t in run if t >= FAULT_OFF + 2.5]
    # (before the fault the clean replay's solves, some with fallbacks)
    assert all(run[t][1].status != STATUS_PERCEPTION_STALE for t in before), \
        [(t, run[t][1].message) for t in before]
    assert all(st.status != STATUS_PERCEPTION_STALE for _, st, _ in clean.values())
    assert len(during) >= 8 and all(run[t][1].status == STATUS_PERCEPTION_STALE
                                    for t in during), \
        [(t, run[t][1].status, run[t][1].message) for t in during]
    # the replayed robot walks as recorded, whatever is commanded: each command slows
    # from the planned start speed by at most the envelope's 0.2 m/s per step, to the
    # cap, then toward a stop
    for t in during:
        (v0, v1), message = run[t][2], run[t][1].message
        floor = 0.0 if 'stopping' in message else STALE_MAX_VELOCITY
        assert v1 == pytest.approx(run[t][0].sagittal_velocity)
        assert v1 <= max(floor, v0 - DV) + 1e-6, (t, v0, v1, message)
    assert any('stopping' in run[t][1].message for t in during)
    v = [run[t][0].sagittal_velocity for t in during]
    v_clean = [clean[t][0].sagittal_velocity for t in during if t in clean]
    assert sum(v) / len(v) < sum(v_clean) / len(v_clean) - 0.1, (v, v_clean)
    # perception is back: OK again, and walking
    assert after and all(run[t][1].status != STATUS_PERCEPTION_STALE for t in after), \
        [(t, run[t][1].message) for t in after]
    assert max(run[t][0].sagittal_velocity for t in after) > STALE_MAX_VELOCITY


def test_outlier_stamps_leave_the_tracker_on_the_crowd(tmp_path: Path, clean) -> None:
    run = faulty_replay(tmp_path, 'outliers')
    assert len(run) >= 30, len(run)
    assert all(st is not None and st.status != STATUS_PERCEPTION_STALE
               for _, st, _ in run.values()), [st.message for _, st, _ in run.values() if st]
    for t, (cmd, _, _) in run.items():
        # every command from detections stamped in the 0.2 s before its touchdown
        assert t - 0.2 <= sec(cmd.detection_stamp) <= t + 1e-9, (t, sec(cmd.detection_stamp))
    # pedestrians stayed in the problem after the outliers as in the clean replay
    late = [t for t in run if t > max(OUTLIERS) and t in clean]
    assert [run[t][1].pedestrians_considered for t in late] == \
        [clean[t][1].pedestrians_considered for t in late]

"""End to end: a crowd of 200 and a person next to the robot's start through the full
graph (issue 23 items 1 and 2; a lockstep run of `test/data/e2e_crowd.yaml`, about a
minute and a half here, and 4 s of graph time of `test/data/e2e_start_person.yaml`).

The two are separate runs: with the person standing in front of the start AND the pair
walking at it, the robot evaded the person backwards for about 1.5 s and stood in the
pair's path when it came (0.31 m, one at-fault step, in 2 of 3 runs); stepping out of an
invisible pair's way that fast needs the agility of issue 22 (0.1 m/s of side step now).

In the first, every mocap message holds 200 detections, twice the tracker's
``max_detections``: an oncoming pair walking straight at the robot at 1.2 m/s (as in
hw_oncoming_pair) and 198 people standing 15.5 to 24.5 m away; in the second one person
stands 0.75 m in front of the start, on the line to the goal. Nobody reacts to the robot.
The tracker used to track none of a message that large (the planner saw nobody, status
OK, and walked into the pair), and the prediction skipped a track until it had 4
observed samples (the person at the start was planned around only after about 2 s).
"""
from __future__ import annotations

import numpy as np
import pytest

from test_e2e import DATA, read_bag, sec
from test_e2e_safety import run_scene

STANDING = np.array([0.75, 0.1])         # the person next to the start (second run) [m]
PAIR_Y = 0.35                            # the pair's lines y = +-0.35 m


@pytest.fixture(scope='module')
def crowd_run(tmp_path_factory) -> tuple:
    """The process, the summary and the recorded topics of one run of the scene."""
    tmp = tmp_path_factory.mktemp('crowd')
    p, s, bag = run_scene(DATA / 'e2e_crowd.yaml', tmp, record=True)
    assert bag.is_file(), p.stdout[-3000:]
    topics = read_bag(bag, ['/mocap/pedestrians', '/perception/pedestrian_tracks',
                            '/prediction/pedestrians', '/planner/status',
                            '/robot/lip_state'])
    return p, s, topics


@pytest.fixture(scope='module')
def start_person_run(tmp_path_factory) -> tuple:
    """The same for 4 s of the scene with a person next to the start."""
    tmp = tmp_path_factory.mktemp('start_person')
    p, s, bag = run_scene(DATA / 'e2e_start_person.yaml', tmp, record=True)
    assert bag.is_file(), p.stdout[-3000:]
    return p, s, read_bag(bag, ['/prediction/pedestrians', '/robot/lip_state'])


def test_a_crowd_of_200_is_tracked_near_the_robot_and_the_pair_avoided(crowd_run) -> None:
    p, s, topics = crowd_run
    assert p.returncode == 0, p.stdout[-3000:]          # 0: reached (3: fell, 4: a node)
    assert s['reached_goal'] and not s['fell'], s
    assert s['at_fault_intrusions'] == 0, s
    assert {len(m.poses) for m in topics['/mocap/pedestrians']} == {200}
    arrays = [m for m in topics['/perception/pedestrian_tracks'] if m.tracks]
    assert arrays, 'no track array listed anyone'
    # the pair was tracked: both on their lines ahead of the robot in one snapshot
    pair = [sum(1 for t in m.tracks if abs(abs(t.position.y) - PAIR_Y) < 0.15
                and t.position.x > 1.5) for m in arrays]
    assert max(pair) == 2, pair
    # every snapshot reports the 100 rows a message left out, all far from the robot
    # (the nearest far person is 11.5 m from the goal)
    dropped = [m for m in topics['/perception/pedestrian_tracks'] if sec(m.header.stamp) > 1]
    assert dropped and all(m.dropped_detections > 0 and m.dropped_detections % 100 == 0
                           and m.nearest_dropped_distance > 11.0 for m in dropped)
    # farther than the planner's dropped_detection_radius (5 m): no stale perception once
    # the tracker knows where the robot is (a mocap message before the first robot pose
    # leaves it not knowing which rows are near: stale, rightly, in the first second)
    untracked = [st for st in topics['/planner/status'] if 'untracked' in st.message]
    assert all('no robot position' in st.message and sec(st.header.stamp) <= 1.0
               for st in untracked), [(sec(st.header.stamp), st.message) for st in untracked]


def test_a_person_next_to_the_start_is_planned_around_from_the_first_touchdown(
        start_person_run) -> None:
    p, s, topics = start_person_run
    assert p.returncode == 1 and not s['fell'], p.stdout[-3000:]   # 1: duration reached
    # the first prediction already holds the person standing 0.75 m from the robot (a
    # conservative set: a track of one observed sample), and the first solve among it
    first = min(topics['/prediction/pedestrians'], key=lambda m: sec(m.header.stamp))
    centers = np.array([seq.zonotopes[0].center for seq in first.predictions]).reshape(-1, 2)
    assert len(centers) and np.min(np.linalg.norm(centers - STANDING, axis=1)) < 0.1, centers
    # and the robot keeps more than the 0.5 m of an intrusion (plus a margin) from them
    # while the track is too young for PPN, its first four touchdowns: its way to the
    # goal passes 0.1 m from the person
    lips = sorted(topics['/robot/lip_state'], key=lambda m: sec(m.header.stamp))[:5]
    d = [float(np.linalg.norm([m.x, m.y] - STANDING)) for m in lips]
    assert len(d) == 5 and min(d) > 0.6, d
    assert s['at_fault_intrusions'] == 0, s

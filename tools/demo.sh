#!/usr/bin/env bash
# `make demo`: the paper's 14 x 14 m scene end to end. The MuJoCo Digit-like robot (lockstep,
# headless) walks to the goal (6, 12) through a 30-pedestrian social-force crowd under the
# full node graph (crowd_sim, pedestrian_tracker, szn_prediction, szn_mpc,
# lowlevel_controller, digit_bridge), started by `szn launch`. Writes into out/demo/: the
# bag (paper_scene.mcap), the storyboard (storyboard.png), the video of the run re-played
# in MuJoCo (demo.mp4, `szn render`), the run summary (summary.json), every node's log
# (launch.log); prints a one-line summary. Exit 0 iff the goal was reached.
set -uo pipefail
cd "$(dirname "$0")/.."
# shellcheck disable=SC1091
source env.sh || exit 1
export OMP_NUM_THREADS=1
out=out/demo
mkdir -p "$out"
# a domain of its own, so that other ROS graphs on this host cannot cross-talk with it
domain=${SZN_DEMO_DOMAIN_ID:-$((100 + RANDOM % 100))}
echo "demo: szn launch szn_bringup/scenes/paper_scene.yaml (ROS_DOMAIN_ID $domain; node logs in $out/launch.log)"
szn launch szn_bringup/scenes/paper_scene.yaml --headless --domain-id "$domain" \
    --record "$out/paper_scene.mcap" --summary "$out/summary.json" --timeout 480 --color never \
    > "$out/launch.log" 2>&1 &
pid=$!
# show the launcher's own lines while it runs (the nodes' are in the log)
tail -n +1 -f "$out/launch.log" --pid "$pid" | grep --line-buffered -E '^\[launch\] '
wait "$pid"
rc=$?
if [ -f "$out/paper_scene.mcap" ]; then
    szn plot "$out/paper_scene.mcap" -o "$out/storyboard.png" --json "$out/bag_summary.json" \
        > /dev/null || rc=1
    # 20 fps at 960 x 360 (two views) keeps the render near a minute on two CPU cores
    echo "demo: szn render $out/paper_scene.mcap --out $out/demo.mp4"
    szn render "$out/paper_scene.mcap" --out "$out/demo.mp4" --fps 20 --size 960x360 || rc=1
fi
line=$(grep '^summary: ' "$out/launch.log" | tail -n 1 | sed 's/^summary: //')
echo "demo: ${line:-no summary (see $out/launch.log)} | bag $out/paper_scene.mcap | storyboard $out/storyboard.png | video $out/demo.mp4"
exit $rc

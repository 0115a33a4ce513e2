#!/usr/bin/env bash
# The workspace test suite: every package's tests through colcon, then the workspace-level
# tests in test/. Exits non-zero if anything failed. Called by `make test`.
#
# Two streams run side by side, one per core, each on its own ROS domains:
#   A: the tests of szn_bench and szn_sim (MuJoCo walking and the simulator's nodes,
#      in-process and deterministic), then the lockstep graphs of test/ (the world waits
#      for the planner, so load changes their wall time, never their result) and the node
#      shutdown times (measured while B only replays in real time);
#   B: every other package's tests one package at a time, then the rest of test/ (the
#      real-time replays of the shipped bag, mostly waiting on the bag's clock, and the
#      conventions, bootstrap and fault checks).
# The split keeps the two streams about equally long here (each about half of the work).
# Each stream's output is printed as it comes, prefixed with its letter.
set -uo pipefail
cd "$(dirname "$0")/.."
# shellcheck disable=SC1091
source env.sh || exit 1

# The CPU-bound graphs of test/ and the shutdown timing: their own stream beside the
# real-time replays.
LOCKSTEP_TESTS=(test/test_e2e_scenes.py test/test_e2e_safety.py test/test_e2e_faults.py
                test/test_node_shutdown.py)
STREAM_A_PACKAGES=(szn_bench szn_sim)

start=$(date +%s)
# Results of an earlier run must not count in this one.
colcon test-result --delete-yes > /dev/null

stream_a() {
    local rc=0
    colcon --log-base log/test_stream_a test --packages-select "${STREAM_A_PACKAGES[@]}" \
        --parallel-workers 1 --return-code-on-test-failure \
        --event-handlers console_direct+ || rc=1
    SZN_TEST_DOMAINS=100-149 python -m pytest "${LOCKSTEP_TESTS[@]}" -ra || rc=1
    return $rc
}

stream_b() {
    local rc=0
    colcon --log-base log/test_stream_b test --packages-skip "${STREAM_A_PACKAGES[@]}" \
        --parallel-workers 1 --return-code-on-test-failure \
        --event-handlers console_direct+ || rc=1
    local deselect=()
    for t in "${LOCKSTEP_TESTS[@]}"; do deselect+=(--ignore "$t"); done
    SZN_TEST_DOMAINS=150-199 python -m pytest test "${deselect[@]}" -ra || rc=1
    return $rc
}

stream_a > >(sed -u 's/^/[A] /') 2>&1 &
pid_a=$!
stream_b > >(sed -u 's/^/[B] /') 2>&1
rc_b=$?
wait "$pid_a"
rc_a=$?

rc=0
[ "$rc_a" -eq 0 ] && [ "$rc_b" -eq 0 ] || rc=1
# Every package's results in one list (both streams wrote them under build/).
colcon test-result --verbose || rc=1
echo "tests: stream A exit $rc_a, stream B exit $rc_b, $(( $(date +%s) - start )) s in all"
exit $rc

#!/usr/bin/env bash
# The workspace test suite: every package's tests through colcon, then the workspace-level
# tests in test/. Exits non-zero if anything failed. Called by `make test`.
#
# colcon runs two packages' tests at a time (one per core) without making a package wait
# for its dependencies' tests (the drop_test_deps feature flag: every package is built
# before, so nothing needs the other's results; with the wait the chain msgs -> util ->
# ... -> cli ran mostly one package at a time). The end-to-end tests of test/ run after
# them, alone: their bag replays run in real time and judge the graph's timing, which a
# second stream of tests on this 2-core machine upset (docs/results.md, "The package
# layers").
set -uo pipefail
cd "$(dirname "$0")/.."
# shellcheck disable=SC1091
source env.sh || exit 1

start=$(date +%s)
rc=0
# Results of an earlier run must not count in this one.
colcon test-result --delete-yes > /dev/null
COLCON_FEATURE_FLAGS=drop_test_deps colcon test --return-code-on-test-failure \
    --event-handlers console_direct+ || rc=1
colcon test-result --verbose || rc=1
# Workspace-level tests (bootstrap scripts, package conventions, end-to-end graphs);
# pytest's summary is the last line of the run.
python -m pytest test -ra || rc=1
echo "tests: $(( $(date +%s) - start )) s in all"
exit $rc

#!/usr/bin/env bash
# The workspace test suite: every package's tests through colcon, then the workspace-level
# tests in test/. Exits non-zero if anything failed. Called by `make test`.
set -uo pipefail
cd "$(dirname "$0")/.."
# shellcheck disable=SC1091
source env.sh || exit 1

rc=0
# Results of an earlier run must not count in this one.
colcon test-result --delete-yes > /dev/null
colcon test --return-code-on-test-failure --event-handlers console_direct+ || rc=1
colcon test-result --verbose || rc=1
# Workspace-level tests (bootstrap scripts, package conventions); pytest's summary is the
# last line of the run.
python -m pytest test -ra || rc=1
exit $rc

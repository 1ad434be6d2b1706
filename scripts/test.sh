#!/usr/bin/env bash
# Sets everything up (Debian packages, build) and runs the whole test suite:
# unit tests (gtest), node tests and system tests (rostest). Exits non-zero
# on any failure.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
"$WS/scripts/setup.sh"
cd "$WS"
llama_source_ws
rm -rf "$WS"/build/*/test_results
echo "test: running colcon test"
# One package at a time: rostest suites each start their own master.
colcon test --parallel-workers 1 --event-handlers console_direct+ \
  --ctest-args --output-on-failure || true
set +e
colcon test-result --verbose > "$WS/log/test-result.txt" 2>&1
rc=$?
set -e
cat "$WS/log/test-result.txt"
summary=$(grep -E '^Summary: ' "$WS/log/test-result.txt" | tail -n 1)
total=$(sed -E 's/^Summary: ([0-9]+) tests?[ ,].*/\1/' <<<"$summary")
errors=$(sed -E 's/.* ([0-9]+) errors?[ ,].*/\1/' <<<"$summary")
failures=$(sed -E 's/.* ([0-9]+) failures?[ ,].*/\1/' <<<"$summary")
skipped=$(sed -E 's/.* ([0-9]+) skipped.*/\1/' <<<"$summary")
if [ -z "$summary" ] || [ "$total" -eq 0 ]; then
  echo "test: no test results found"
  exit 1
fi
failed=$((errors + failures))
echo "$((total - failed - skipped)) passed, $failed failed, $skipped skipped"
exit "$rc"

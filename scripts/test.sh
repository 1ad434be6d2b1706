#!/usr/bin/env bash
# Sets everything up (Debian packages, build) and runs the whole test suite:
# unit tests (gtest), node tests and system tests (rostest). Exits non-zero
# on any failure.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
"$WS/scripts/setup.sh"
cd "$WS"
llama_source_ws
rm -rf "$WS"/build/*/test_results
# The committed .clang-format (docs/style.md); checked first, reported with the tests' summary.
echo "test: checking the C++ formatting (clang-format $(clang-format --version | grep -oE '[0-9]+\.[0-9.]+' | head -n 1))"
set +e
mapfile -t cxx_files < <(find src test -name '*.cpp' -o -name '*.h' | sort)
clang-format --dry-run -Werror "${cxx_files[@]}" > "$WS/log/format.txt" 2>&1
format_rc=$?
if [ "$format_rc" -ne 0 ]; then
  head -n 40 "$WS/log/format.txt"
  unformatted=$(grep -oE '^[^:]+\.(cpp|h):' "$WS/log/format.txt" | sort -u | wc -l)
  echo "test: $unformatted of ${#cxx_files[@]} C++ files differ from .clang-format (clang-format -i FILE)"
else
  echo "test: all ${#cxx_files[@]} C++ files match .clang-format"
fi
set -e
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
passed=$((total - failed - skipped))
# The formatting check counts as one more test.
if [ "$format_rc" -eq 0 ]; then passed=$((passed + 1)); else failed=$((failed + 1)); rc=1; fi
echo "$passed passed, $failed failed, $skipped skipped"
exit "$rc"

#!/usr/bin/env bash
# What a new user sees: clone the committed HEAD into a temporary directory that has no ../shared next to it (so the
# independent checkers are absent), run the README's two commands there, and report the results: the example's
# exit code, the tests passed / skipped / failed, how many were skipped for lack of the outside checkers, and the
# time. Uncommitted changes are not in the clone.
# Usage: bash scripts/fresh_clone_test.sh [--keep]      (--keep: leave the clone and its logs in /tmp)
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
keep=0
[ "${1:-}" = "--keep" ] && keep=1
tmp=$(mktemp -d /tmp/hexloom_fresh_clone.XXXXXX)
clone=$tmp/main
cleanup() { if [ $keep -eq 0 ]; then rm -rf "$tmp"; else echo "kept $tmp"; fi; }
trap cleanup EXIT

head=$(git -C "$src" rev-parse HEAD)
git clone --quiet --no-hardlinks "$src" "$clone"
git -C "$clone" checkout --quiet --detach "$head"
if [ -e "$tmp/shared" ]; then echo "fresh_clone_test: $tmp/shared exists" >&2; exit 2; fi
echo "fresh clone of $(git -C "$clone" log -1 --format='%h %s' | cut -c1-80)"
echo "in $clone (no $tmp/shared)"

cd "$clone"
t0=$(date +%s)
example_rc=0
bash scripts/run_example.sh >"$tmp/example.log" 2>&1 || example_rc=$?
t1=$(date +%s)
tests_rc=0
bash scripts/run_tests.sh >"$tmp/tests.log" 2>&1 || tests_rc=$?
t2=$(date +%s)

echo
echo "== bash scripts/run_example.sh: exit $example_rc, $((t1 - t0)) s"
tail -3 "$tmp/example.log"
echo
echo "== bash scripts/run_tests.sh: exit $tests_rc, $((t2 - t1)) s (build and tests)"
grep -E "tests passed|tests failed out of|Total Test time|^tests skipped for lack" "$tmp/tests.log" || tail -20 "$tmp/tests.log"
total=$(sed -n 's/.*tests failed out of \([0-9]*\).*/\1/p' "$tmp/tests.log" | tail -1)
failed=$(sed -n 's/.* \([0-9]*\) tests failed out of.*/\1/p' "$tmp/tests.log" | tail -1)
skipped=$(grep -c "(Skipped)" "$tmp/tests.log" || true)
lack=$(sed -n 's/^tests skipped for lack of the outside checkers.*: \([0-9]*\)$/\1/p' "$tmp/tests.log" | tail -1)
if [ -n "$total" ]; then
  echo "tests: $total run, $((total - failed - skipped)) passed, $skipped skipped ($lack for lack of the outside checkers), $failed failed"
fi
sed -n '/The following tests FAILED/,$p' "$tmp/tests.log" | head -30
[ "$example_rc" -eq 0 ] && [ "$tests_rc" -eq 0 ]

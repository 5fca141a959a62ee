#!/usr/bin/env bash
# Set up, build everything, and run the default test suite (tests labelled 'slow' are excluded).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release
cmake --build --preset release
rc=0
ctest --preset release -j2 || rc=$?
# The tests that also run the independent checkers (../shared/tools, or the CMake cache variable
# HEXLOOM_SHARED_TOOLS) are skipped without them, after their in-project checks, all with the same message
# (tests/fixtures/outside_checkers.hpp).
skipped=$(grep -c "^outside checkers absent: " build/release/Testing/Temporary/LastTest.log || true)
tools=$(sed -n 's/^HEXLOOM_SHARED_TOOLS:PATH=//p' build/release/CMakeCache.txt)
echo "tests skipped for lack of the outside checkers ($tools): $skipped"
exit $rc

#!/usr/bin/env bash
# Set up, build everything, and run the default test suite (tests labelled 'slow' are excluded).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release
cmake --build --preset release
ctest --preset release -j2

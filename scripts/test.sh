#!/usr/bin/env bash
# The README's test command: installs the dependencies, builds, runs every test with ctest.
# Arguments go to ctest, e.g. `bash scripts/test.sh -LE browser` (.ci/run runs the browser
# tests as a stage of their own).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)" "$@"

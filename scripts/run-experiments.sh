#!/usr/bin/env bash
# The README's main command: installs the dependencies, builds, runs every experiment of
# the paper (and the extended-law twins) into ./out and renders the figures into
# ./out/figures.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
./build/cli/iac run all --out out
./build/cli/iac plot out
echo "CSV, summaries: out/   figures: out/figures/"

#!/usr/bin/env bash
# Configures and builds IAC (Release) into ./build, as a unity build (CMAKE_UNITY_BUILD:
# batches of source files compiled as one, about half the compile time of a fresh build).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DCMAKE_UNITY_BUILD=ON >/dev/null
cmake --build build -j "$(nproc)"

#!/usr/bin/env bash
# The sanitizer build: g++ with AddressSanitizer (and its LeakSanitizer) and
# UndefinedBehaviorSanitizer, RelWithDebInfo, -fno-omit-frame-pointer, every report fatal
# (-fno-sanitize-recover=all, halt_on_error=1: tests/sanitizers/environment.sh), into
# ./build-asan; then the whole ctest suite under it. Any report fails its test. The
# timing-only benchmark programs are left out (-DIAC_BUILD_BENCHMARKS=OFF); every test
# executable is built and run (bench_experiments too: its --check is a test). Built without
# MPI: OpenMPI's own start-up allocations are never freed and LeakSanitizer would report them
# in every `mpirun` of cli_test.sh; the sweep's MPI executor is covered by the Release tests.
#
#   scripts/sanitize.sh [CTEST ARGS...]     e.g. scripts/sanitize.sh -R plant_tests
#   env: SANITIZE_BUILD=build-asan
set -euo pipefail
cd "$(dirname "$0")/.."
build=${SANITIZE_BUILD:-build-asan}
source tests/sanitizers/environment.sh  # ASAN_OPTIONS, UBSAN_OPTIONS, LSAN_OPTIONS

flags="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
# Exported too: the example_find_package test configures a consumer project against the
# installed (sanitized, static) libraries, and CMake takes its flags from these.
export CXXFLAGS="$flags" LDFLAGS="-fsanitize=address,undefined"

start=$(date +%s)
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS="$CXXFLAGS" \
  -DCMAKE_EXE_LINKER_FLAGS="$LDFLAGS" -DCMAKE_SHARED_LINKER_FLAGS="$LDFLAGS" \
  -DIAC_BUILD_BENCHMARKS=OFF -DCMAKE_DISABLE_FIND_PACKAGE_MPI=ON >/dev/null
cmake --build "$build" -j "$(nproc)"
built=$(date +%s)
echo "sanitize: built $build ($flags) in $((built - start)) s"
echo "sanitize: ASAN_OPTIONS=$ASAN_OPTIONS"
echo "sanitize: UBSAN_OPTIONS=$UBSAN_OPTIONS"
status=0
ctest --test-dir "$build" --output-on-failure -j "$(nproc)" "$@" | tee "$build/ctest.log" ||
  status=$?
echo "sanitize: $(grep -E '^[0-9]+% tests passed' "$build/ctest.log" || echo 'no ctest summary')" \
  "in $(($(date +%s) - built)) s under ASan, LSan and UBSan"
if grep -qE '^(==[0-9]+==ERROR|SUMMARY: (Address|Leak|UndefinedBehavior)Sanitizer)|runtime error:' \
  "$build/ctest.log"; then
  echo "sanitize: sanitizer reports in the output above" >&2
  [ "$status" -ne 0 ] || status=1
fi
exit "$status"

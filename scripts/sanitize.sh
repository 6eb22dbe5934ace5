#!/usr/bin/env bash
# The sanitizer stage: the sanitized build (scripts/sanitized-build.sh: clang++ with
# AddressSanitizer, its LeakSanitizer and UndefinedBehaviorSanitizer, RelWithDebInfo at -O1,
# -fno-omit-frame-pointer, every report fatal: -fno-sanitize-recover=all and halt_on_error=1,
# tests/sanitizers/environment.sh) into ./build-asan, every test program and the fuzz
# programs (scripts/fuzz.sh then runs them without building again); then the whole ctest
# suite under it but the Chromium checks of the animation pages (browser_*: they test the
# pages' scripts in the browser, which is not ours; the C++ that writes those pages runs
# here, in animation_runs and animation_demo_pages). Any report fails its test.
#
#   scripts/sanitize.sh [CTEST ARGS...]     e.g. scripts/sanitize.sh -R plant_tests
#   env: SANITIZE_BUILD=build-asan
set -euo pipefail
cd "$(dirname "$0")/.."
build=${SANITIZE_BUILD:-build-asan}
source tests/sanitizers/environment.sh  # ASAN_OPTIONS, UBSAN_OPTIONS, LSAN_OPTIONS
source scripts/sanitized-build.sh       # configure_sanitized_build, sanitized_flags

# The example_find_package test configures a consumer project against the installed
# (sanitized, static) libraries; CMake takes that project's flags from these.
export CXXFLAGS="$sanitized_flags" LDFLAGS="-fsanitize=address,undefined"

start=$(date +%s)
configure_sanitized_build "$build"
cmake --build "$build" -j "$(nproc)"
built=$(date +%s)
echo "sanitize: built $build ($sanitized_flags; libFuzzer coverage in the files of tests/fuzz/coverage-allowlist.txt) in $((built - start)) s"
echo "sanitize: ASAN_OPTIONS=$ASAN_OPTIONS"
echo "sanitize: UBSAN_OPTIONS=$UBSAN_OPTIONS"
status=0
ctest --test-dir "$build" --output-on-failure -j "$(nproc)" -E '^browser_' "$@" |
  tee "$build/ctest.log" ||
  status=$?
echo "sanitize: $(grep -E '^[0-9]+% tests passed' "$build/ctest.log" || echo 'no ctest summary')" \
  "in $(($(date +%s) - built)) s under ASan, LSan and UBSan"
if grep -qE '^(==[0-9]+==ERROR|SUMMARY: (Address|Leak|UndefinedBehavior)Sanitizer)|runtime error:' \
  "$build/ctest.log"; then
  echo "sanitize: sanitizer reports in the output above" >&2
  [ "$status" -ne 0 ] || status=1
fi
exit "$status"

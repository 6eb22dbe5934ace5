#!/usr/bin/env bash
# The thread-sanitizer stage: the framework's tests (framework_tests: the LogObserverThread
# that every run's summary and CSV go through, its RowBatchQueue, the CSV writer behind it,
# the simulator) built with clang++ and ThreadSanitizer into ./build-tsan and run; any data
# race or lock-order report fails the stage. Only the framework: the other threads (the
# sweep's local executor, `iac run --jobs`) are checked by their results, equal byte for byte
# to a sequential run's, not under TSan (building the plant, blocks and diagrams with it
# would add minutes of CI time for code whose threads share only a work queue and the rows).
# Run without address-space randomization (setarch -R): clang 14's TSan cannot map its
# shadow memory under some kernels' ASLR.
#
#   scripts/tsan.sh [GTEST ARGS...]     e.g. scripts/tsan.sh --gtest_filter='LogObserver*'
#   env: TSAN_BUILD=build-tsan
set -euo pipefail
cd "$(dirname "$0")/.."
build=${TSAN_BUILD:-build-tsan}
command -v clang++ >/dev/null || {
  echo "tsan: needs clang++ (Debian: clang, libclang-rt-14-dev)" >&2
  exit 2
}
start=$(date +%s)
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS="-fsanitize=thread" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread" \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG" \
  -DIAC_BUILD_BENCHMARKS=OFF -DCMAKE_DISABLE_FIND_PACKAGE_MPI=ON -DCMAKE_UNITY_BUILD=ON >/dev/null
cmake --build "$build" -j "$(nproc)" --target framework_tests
echo "tsan: built $build/tests/framework_tests in $(($(date +%s) - start)) s"
export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 ${TSAN_OPTIONS:-}"
status=0
setarch "$(uname -m)" -R "$build/tests/framework_tests" "$@" 2>&1 | tee "$build/tsan.log" ||
  status=$?
if grep -q "WARNING: ThreadSanitizer" "$build/tsan.log"; then
  echo "tsan: ThreadSanitizer reports in the output above" >&2
  [ "$status" -ne 0 ] || status=1
fi
exit "$status"

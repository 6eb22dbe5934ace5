#!/usr/bin/env bash
# The thread-sanitizer stage: built with clang++ and ThreadSanitizer into ./build-tsan and
# run, every thread of the project:
#  - the framework's tests (framework_tests: the LogObserverThread that every run's summary
#    and CSV go through, its RowBatchQueue, the CSV writer behind it, the simulator);
#  - the sweep's tests that start threads (diagrams_tests: LocalSweepExecutor, and
#    SweepSession's sweep of real runs on two threads, each run with its LogObserverThread;
#    RobotCache, a sweep's scenarios read on two threads sharing its robots);
#  - the model/data split (plant_tests: one SimbodyModel and one MujocoModel queried from
#    two threads at once, each with its own data);
#  - `iac run` of four experiments with --jobs 2 --animate (cli/run_command.cc's workers,
#    sharing one animation page), 1 s each.
# Any data race or lock-order report fails the stage. Run without address-space
# randomization (setarch -R): clang 14's TSan cannot map its shadow memory under some
# kernels' ASLR.
#
#   scripts/tsan.sh [GTEST ARGS...]     e.g. scripts/tsan.sh --gtest_filter='LogObserver*'
#                                       (given arguments: framework_tests only, with them)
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
cmake --build "$build" -j "$(nproc)" --target framework_tests plant_tests diagrams_tests iac
echo "tsan: built framework_tests, plant_tests, diagrams_tests and iac in $build in" \
  "$(($(date +%s) - start)) s"
export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 ${TSAN_OPTIONS:-}"
log=$build/tsan.log
: >"$log"
status=0
# One program under TSan, its output kept in $log; the first failure is the stage's status.
under_tsan() {
  echo "tsan: $*"
  local code=0
  setarch "$(uname -m)" -R "$@" >>"$log" 2>&1 || code=$?
  if [ "$code" -ne 0 ]; then
    tail -n 40 "$log"
    echo "tsan: FAILED (exit $code): $*" >&2
    [ "$status" -ne 0 ] || status=$code
  fi
}
if [ $# -gt 0 ]; then
  under_tsan "$build/tests/framework_tests" "$@"
else
  under_tsan "$build/tests/framework_tests"
  under_tsan "$build/tests/plant_tests" --gtest_filter='*TwoThreadsQueryOneModel*'
  under_tsan "$build/tests/diagrams_tests" \
    --gtest_filter='LocalSweepExecutor*:SweepSession*:RobotCache*'
  rm -rf "$build/tsan-run"
  under_tsan "$build/cli/iac" run fig2 fig3 fig4-ext fig8 --jobs 2 --set t_end=1 --animate \
    --out "$build/tsan-run"
fi
grep -E "^\[  (PASSED|FAILED)  \]|ThreadSanitizer|^results in" "$log" || true
if grep -q "WARNING: ThreadSanitizer" "$log"; then
  echo "tsan: ThreadSanitizer reports in $log" >&2
  [ "$status" -ne 0 ] || status=1
fi
exit "$status"

#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz (clang 14, -fsanitize=fuzzer,address,undefined)
# in the sanitized build (scripts/sanitized-build.sh, ./build-asan: after scripts/sanitize.sh
# there is nothing left to build) and runs each for a bounded time, from its seed corpus tests/corpus/NAME/.
# Prints, per target, how long it ran, how many inputs it executed (per second), its seed
# corpus, how many new inputs it found, the corpus it ended with, the edges it covered (none
# fails: the code is not instrumented), and whether it found a
# crash, leak, timeout or out-of-memory; fails if any did. A finding is copied into tests/corpus/NAME/ (commit it once fixed: the ctest
# fuzz_corpus_NAME replays it in every build) and printed in base64 for CI logs.
#
#   scripts/fuzz.sh [NAME...]          default: every tests/fuzz/NAME_fuzz.cc not pending
#   env: FUZZ_SECONDS=60     seconds per target
#        FUZZ_JOBS=$(nproc)  targets fuzzed at the same time
#        FUZZ_BUILD=build-asan, FUZZ_WORK=$FUZZ_BUILD/fuzz-work (new corpus inputs, logs, artifacts)
#        FUZZ_ARGS="..."     more libFuzzer options, e.g. "-max_len=2048"
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${FUZZ_SECONDS:-60}
jobs=${FUZZ_JOBS:-$(nproc)}
build=${FUZZ_BUILD:-build-asan}
work=${FUZZ_WORK:-$build/fuzz-work}
source tests/sanitizers/environment.sh  # ASAN_OPTIONS, UBSAN_OPTIONS, LSAN_OPTIONS
source scripts/sanitized-build.sh       # configure_sanitized_build

if [ $# -gt 0 ]; then
  names=("$@")
else
  names=()
  for source in tests/fuzz/*_fuzz.cc; do
    name=$(basename "$source" _fuzz.cc)
    if grep -q '^IAC_FUZZ_PENDING(' "$source"; then
      echo "fuzz: $name is pending ($(sed -n 's/^IAC_FUZZ_PENDING("\(.*\)").*/\1/p' "$source")), skipped"
      continue
    fi
    names+=("$name")
  done
fi

start=$(date +%s)
configure_sanitized_build "$build"
targets=()
for name in "${names[@]}"; do targets+=("fuzz_$name"); done
cmake --build "$build" -j "$(nproc)" --target "${targets[@]}"
echo "fuzz: built ${#targets[@]} targets in $(($(date +%s) - start)) s"

# One target: FUZZ_SECONDS of libFuzzer from tests/corpus/NAME (read only; new inputs go
# to $work/NAME/corpus), its dictionary tests/fuzz/NAME.dict if any.
run_one() {
  local name=$1 dir=$work/$1
  rm -rf "$dir" && mkdir -p "$dir/corpus" "$dir/artifacts"
  local args=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
              -artifact_prefix="$dir/artifacts/")
  [ -f "tests/fuzz/$name.dict" ] && args+=(-dict="tests/fuzz/$name.dict")
  local seeds=()
  [ -d "tests/corpus/$name" ] && seeds+=("tests/corpus/$name")
  # shellcheck disable=SC2086
  "$build/tests/fuzz/fuzz_$name" "${args[@]}" ${FUZZ_ARGS:-} "$dir/corpus" "${seeds[@]}" \
    > "$dir/log.txt" 2>&1
}

pids=() running=0
for name in "${names[@]}"; do
  if [ "$running" -ge "$jobs" ]; then
    wait -n || true
    running=$((running - 1))
  fi
  echo "fuzz: $name for ${seconds} s ..."
  run_one "$name" &
  pids+=($!)
  running=$((running + 1))
done
status=0
for i in "${!names[@]}"; do wait "${pids[$i]}" || true; done

final_stat() { sed -n "s/^stat::$2: *//p" "$1" | tail -n 1; }
echo
echo "| fuzz target | seconds | executions | exec/s | seeds + regressions | new inputs | corpus at the end | coverage (edges) | peak RSS (MB) | result |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
for name in "${names[@]}"; do
  dir=$work/$name log=$work/$name/log.txt
  runs=$(final_stat "$log" number_of_executed_units) speed=$(final_stat "$log" average_exec_per_sec)
  added=$(final_stat "$log" new_units_added) rss=$(final_stat "$log" peak_rss_mb)
  seeds=$(find "tests/corpus/$name" -type f 2>/dev/null | wc -l)
  corpus=$((seeds + $(find "$dir/corpus" -type f | wc -l)))
  findings=$(find "$dir/artifacts" -type f | wc -l)
  # Edges covered after the seeds and at the end: none means the code under test is not
  # instrumented (tests/fuzz/coverage-allowlist.txt must name its files).
  start=$(grep -m1 -oE 'INITED cov: [0-9]+' "$log" | grep -oE '[0-9]+$' || true)
  end=$(grep -oE ' cov: [0-9]+' "$log" | tail -n 1 | grep -oE '[0-9]+$' || true)
  if [ "$findings" -gt 0 ]; then
    result="FOUND $findings: $(grep -m1 -oE 'ERROR: [A-Za-z]+: [a-z-]+|fuzz target: .{0,60}|ERROR: libFuzzer: [a-z-]+|SUMMARY: [A-Za-z]+: [^ ]+ [^ ]+' "$log" | head -n 1)"
    status=1
  elif ! grep -q '^Done [0-9]* runs' "$log"; then
    result="FAILED (see $log)"
    status=1
  elif [ "${start:-0}" -eq 0 ]; then
    result="FAILED: no coverage (is the code it tests in tests/fuzz/coverage-allowlist.txt?)"
    status=1
  else
    result="nothing found"
  fi
  echo "| $name | $seconds | ${runs:-?} | ${speed:-?} | $seeds | ${added:-?} | $corpus |" \
    "${start:-0} -> ${end:-0} | ${rss:-?} | $result |"
done
for name in "${names[@]}"; do
  for artifact in "$work/$name"/artifacts/*; do
    [ -f "$artifact" ] || continue
    kept=tests/corpus/$name/$(basename "$artifact")
    mkdir -p "tests/corpus/$name" && cp "$artifact" "$kept"
    echo
    echo "fuzz: $name: finding kept as $kept (reproduce: $build/tests/fuzz/fuzz_$name $kept)"
    if [ "$(stat -c %s "$artifact")" -le 4096 ]; then
      echo "fuzz: its bytes, base64:"
      base64 "$artifact"
    fi
    echo "fuzz: the report:"
    grep -A 30 -m 1 -E '^==[0-9]+==ERROR|runtime error|fuzz target:|ERROR: libFuzzer' \
      "$work/$name/log.txt" | head -n 40
  done
done
exit $status

#!/usr/bin/env bash
# Checks that a sweep's memory is flat in its number of runs: runs a random sweep of fig4
# (payload mass uniform on [0, 600] kg, adaptation.k0 log-uniform on [10, 200], each run
# 0.2 s, retention none) with N runs for each N, and prints, per sweep, the peak RSS
# (/usr/bin/time -v), the wall time and the disk use of its folder; fails unless every peak
# RSS is below 128 MiB and the largest sweep's is within 8 MiB of the smallest's.
#
#   scripts/sweep-memory-flat.sh [IAC]      IAC defaults to build/cli/iac
#   env: RUNS="100 1000", JOBS=2 (threads), DURATION=0.2 (s), KEEP=1 keeps the folders.
set -euo pipefail
iac=${1:-build/cli/iac}
runs=${RUNS:-100 1000}
jobs=${JOBS:-2}
duration=${DURATION:-0.2}
work=${WORK:-$(mktemp -d "${TMPDIR:-/tmp}/sweep-memory-flat.XXXXXX")}
limit_kib=$((128 * 1024))
slack_kib=$((8 * 1024))
[ -x "$iac" ] || { echo "sweep-memory-flat: no program $iac (build the iac target)" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "sweep-memory-flat: needs GNU time (Debian: time)" >&2; exit 2; }

echo "| runs | threads | peak RSS (MiB) | wall (s) | folder (kB) | sweep.csv (kB) | journal.csv (kB) | bytes per run |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- |"
status=0 first= last=
for n in $runs; do
  out="$work/n$n"
  cat > "$work/sweep$n.yaml" <<YAML
base: fig4
set: {duration: $duration}
random:
  samples: $n
  seed: 1
  draws:
    payloads[0].mass: {uniform: [0, 600]}
    adaptation.k0: {log_uniform: [10, 200]}
retention: none
YAML
  /usr/bin/time -v -o "$work/time.txt" "$iac" sweep "$work/sweep$n.yaml" --out "$out" \
    --jobs "$jobs" > /dev/null 2> "$work/stderr.txt" ||
    { echo "sweep-memory-flat: iac failed for $n runs: $(tail -n 3 "$work/stderr.txt")" >&2
      exit 1; }
  rss=$(awk -F': ' '/Maximum resident set size/ { print $2 }' "$work/time.txt")
  wall=$(awk -F': ' '/Elapsed \(wall clock\)/ { print $2 }' "$work/time.txt")
  folder=$(du -sb "$out" | cut -f1)
  table=$(stat -c %s "$out/sweep.csv")
  journal=$(stat -c %s "$out/journal.csv")
  awk -v n="$n" -v j="$jobs" -v rss="$rss" -v wall="$wall" -v f="$folder" -v t="$table" \
      -v jl="$journal" 'BEGIN {
    printf "| %d | %d | %.1f | %s | %.0f | %.0f | %.0f | %.0f |\n",
      n, j, rss / 1024, wall, f / 1e3, t / 1e3, jl / 1e3, f / n }'
  if [ "$rss" -ge "$limit_kib" ]; then
    echo "FAIL: $n runs peak at $rss KiB >= 128 MiB" >&2
    status=1
  fi
  first=${first:-$rss}
  last=$rss
  [ "${KEEP:-0}" = 1 ] || rm -rf "$out"
done
if [ $((last - first)) -gt "$slack_kib" ]; then
  echo "FAIL: peak RSS grows with the number of runs: $first KiB -> $last KiB" >&2
  status=1
fi
[ "${KEEP:-0}" = 1 ] && echo "folders kept in $work" || rm -rf "$work"
exit $status

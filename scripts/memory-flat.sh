#!/usr/bin/env bash
# Checks that a run's memory is flat in its length now that the log is streamed: runs
# `iac run fig2 --set t_end=T --set log_period=P --set plant=E` for each T and prints, per
# run, the peak RSS (/usr/bin/time -v), the wall time, the CSV's size and the disk use per
# simulated hour; fails unless every peak RSS is below 64 MiB and the longest run's is within 4 MiB
# of the shortest's.
#
#   scripts/memory-flat.sh [IAC]      IAC defaults to build/cli/iac
#   env: TIMES="60 600 3600" (s), LOG_PERIOD=1e-3 (s), ENGINE=simbody (or mujoco),
#        KEEP=1 keeps the CSVs (in $WORK).
set -euo pipefail
iac=${1:-build/cli/iac}
times=${TIMES:-60 600 3600}
period=${LOG_PERIOD:-1e-3}
engine=${ENGINE:-simbody}
work=${WORK:-$(mktemp -d "${TMPDIR:-/tmp}/memory-flat.XXXXXX")}
limit_kib=$((64 * 1024))
slack_kib=$((4 * 1024))
[ -x "$iac" ] || { echo "memory-flat: no program $iac (build the iac target)" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "memory-flat: needs GNU time (Debian: time)" >&2; exit 2; }

echo "| engine | t_end (s) | log_period (s) | peak RSS (MiB) | wall (s) | CSV (MB) |" \
  "MB per simulated hour |"
echo "| --- | --- | --- | --- | --- | --- | --- |"
status=0 first= last=
for t_end in $times; do
  out="$work/t$t_end"
  /usr/bin/time -v -o "$work/time.txt" "$iac" run fig2 --set "t_end=$t_end" \
    --set "log_period=$period" --set "plant=$engine" --out "$out" \
    > /dev/null 2> "$work/stderr.txt" ||
    { echo "memory-flat: iac failed for t_end=$t_end: $(tail -n 3 "$work/stderr.txt")" >&2
      exit 1; }
  rss=$(awk -F': ' '/Maximum resident set size/ { print $2 }' "$work/time.txt")
  wall=$(awk -F': ' '/Elapsed \(wall clock\)/ { print $2 }' "$work/time.txt")
  bytes=$(stat -c %s "$out/fig2.csv")
  awk -v e="$engine" -v t="$t_end" -v p="$period" -v rss="$rss" -v wall="$wall" -v b="$bytes" '
    BEGIN { printf "| %s | %s | %s | %.1f | %s | %.1f | %.0f |\n",
      e, t, p, rss / 1024, wall, b / 1e6, b / 1e6 * 3600 / t }'
  if [ "$rss" -ge "$limit_kib" ]; then
    echo "FAIL: t_end=$t_end peaks at $rss KiB >= 64 MiB" >&2
    status=1
  fi
  first=${first:-$rss}
  last=$rss
  [ "${KEEP:-0}" = 1 ] || rm -rf "$out"
done
if [ $((last - first)) -gt "$slack_kib" ]; then
  echo "FAIL: peak RSS grows with t_end: $first KiB -> $last KiB" >&2
  status=1
fi
[ "${KEEP:-0}" = 1 ] && echo "CSVs kept in $work" || rm -rf "$work"
exit $status

#!/usr/bin/env bash
# Is rank 0's hand-out the bottleneck of an MPI sweep? Runs a sweep of RUNS short runs
# (fig4-ext with duration 0.05 s, retention none: about 4 ms of CPU each) under
# `mpirun --oversubscribe -np R` for each R of RANKS, with IAC_SWEEP_MPI_STATS=1 (every rank
# prints what it spent; cli/mpi_sweep_executor.h), once with the sweep's folder on disk
# (TMPDIR) and once on a tmpfs (/dev/shm), where fdatasync costs nothing: so the journal's
# sync of each row is seen apart from the MPI messages. Prints one table row per sweep and
# checks that every table is the first one's. docs/cluster.md reads the figures.
#
#   scripts/bench-sweep-handout.sh [IAC]   IAC defaults to build/cli/iac (built with MPI)
#   env: RUNS=10000, RANKS="1 2 8", FOLDERS="disk tmpfs", KEEP=1 keeps the folders.
#
# Columns: wall of mpirun (s); span: rank 0 from its first hand-out to its last row (s; the
# rest of the wall is every rank reading and checking the sweep, and MPI's start and end);
# run sum: the runs' own wall times (wall_times.csv); CPU: user + sys of every rank; busy:
# what rank 0's coordinating thread spent answering the workers, in all (s); per message:
# what it spends on one worker's message (receive, record the row, answer), and of it the
# MPI calls alone; per row: recording one row
# (journal write + fdatasync, progress line); wait: what a worker waits from sending its
# row to having its next index, mean over every message of every worker.
set -euo pipefail
iac=${1:-build/cli/iac}
runs=${RUNS:-10000}
ranks_list=${RANKS:-1 2 8}
folders=${FOLDERS:-disk tmpfs}
work=$(mktemp -d "${TMPDIR:-/tmp}/bench-sweep-handout.XXXXXX")
shm=
[ -x "$iac" ] || { echo "bench-sweep-handout: no program $iac (build the iac target)" >&2; exit 2; }
command -v mpirun > /dev/null || { echo "bench-sweep-handout: no mpirun (Debian: openmpi-bin)" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "bench-sweep-handout: no /usr/bin/time (Debian: time)" >&2; exit 2; }
"$iac" sweep --help | grep -q 'MPI enabled' ||
  { echo "bench-sweep-handout: $iac was built without MPI (Debian: libopenmpi-dev)" >&2; exit 2; }
grep -q IAC_SWEEP_MPI_STATS "$iac" ||
  { echo "bench-sweep-handout: $iac predates IAC_SWEEP_MPI_STATS (rebuild it)" >&2; exit 2; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1  # as root in containers
export IAC_SWEEP_MPI_STATS=1
# shellcheck disable=SC2317  # run by the trap
cleanup() {
  if [ "${KEEP:-0}" = 1 ]; then echo "folders kept in $work ${shm:-}"; else rm -rf "$work" ${shm:+"$shm"}; fi
}
trap cleanup EXIT

printf 'base: fig4-ext\nset:\n  duration: 0.05\nrandom: {samples: %d}\nretention: none\n' \
  "$runs" > "$work/handout.yaml"
echo "$runs runs of fig4-ext for 0.05 s each, $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "| ranks | folder | wall (s) | span (s) | run sum (s) | CPU (s) | busy (s) | per message (us): all / MPI | per row (us) | wait (ms) |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
first=
status=0
for folder in $folders; do
  case $folder in
    disk) base=$work ;;
    tmpfs) [ -d /dev/shm ] || { echo "bench-sweep-handout: no /dev/shm" >&2; exit 2; }
      shm=$(mktemp -d /dev/shm/bench-sweep-handout.XXXXXX); base=$shm ;;
    *) echo "bench-sweep-handout: FOLDERS are disk or tmpfs, not $folder" >&2; exit 2 ;;
  esac
  for ranks in $ranks_list; do
    out=$base/np$ranks
    log=$work/$folder-np$ranks.err
    /usr/bin/time -f '%e %U %S' -o "$work/time" mpirun --oversubscribe -np "$ranks" "$iac" \
      sweep "$work/handout.yaml" --out "$out" < /dev/null > /dev/null 2> "$log" ||
      { echo "bench-sweep-handout: -np $ranks failed: $(tail -n 3 "$log")" >&2; exit 1; }
    read -r wall user sys < "$work/time"
    sum=$(awk -F, 'NR > 1 { s += $2 } END { printf "%.1f", s }' "$out/wall_times.csv")
    field() { sed -n "s/^iac sweep stats: rank 0 $1/\\1/p" "$log"; }
    busy=$(field 'answered [0-9]* messages in \([0-9.]*\) s of .*')
    per=$(field 'answered .*: \([0-9.]*\) us per message.*')
    mpi=$(field 'answered .* MPI \([0-9.]*\) us).*')
    span=$(field 'ran .* rows in \([0-9.]*\) s: .*')
    row=$(field 'ran .* s: \([0-9.]*\) us per row.*')
    message=-
    [ -n "$per" ] && message="$per / $mpi"
    wait=$(sed -n 's/^iac sweep stats: rank [1-9][0-9]* ran \([0-9]*\) runs .* waited \([0-9.]*\) s .*/\1 \2/p' \
      "$log" | awk '{ m += $1 + 1; w += $2 } END { print (m > 0 ? sprintf("%.2f", w / m * 1e3) : "-") }')
    printf '| %d | %s | %.1f | %.1f | %s | %.1f | %s | %s | %s | %s |\n' "$ranks" "$folder" \
      "$wall" "$span" "$sum" "$(echo "$user + $sys" | bc)" "${busy:--}" "$message" "$row" "$wait"
    if [ -z "$first" ]; then
      first=$out/sweep.csv
    elif ! cmp -s "$first" "$out/sweep.csv"; then
      echo "FAIL: $out/sweep.csv is not $first" >&2
      status=1
    fi
  done
done
exit $status

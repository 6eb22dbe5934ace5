#!/usr/bin/env bash
# Sweeps on MPI ranks: the wall time of `mpirun -np 1` and `mpirun -np 2` on 16 runs of
# fig4-ext (10 s each, retention none), their ratio (target >= 1.8 on 2 free cores) and a
# check that both write the table of a local run. Rank 0 runs runs on a thread of its own
# besides handing them out, so 2 ranks run 2 runs at a time. ROUNDS rounds, each timing 1
# rank then 2 (interleaved, so a change of the machine's speed hits both); the speed-up is
# the median of the rounds' ratios (a virtual machine's speed drifts by a third in seconds).
#
#   scripts/bench-sweep-mpi.sh [IAC]      IAC defaults to build/cli/iac (built with MPI)
#   env: SAMPLES=16, ROUNDS=5, KEEP=1 keeps the folders.
set -euo pipefail
iac=${1:-build/cli/iac}
samples=${SAMPLES:-16}
rounds=${ROUNDS:-5}
work=${WORK:-$(mktemp -d "${TMPDIR:-/tmp}/bench-sweep-mpi.XXXXXX")}
[ -x "$iac" ] || { echo "bench-sweep-mpi: no program $iac (build the iac target)" >&2; exit 2; }
command -v mpirun > /dev/null || { echo "bench-sweep-mpi: no mpirun (Debian: openmpi-bin)" >&2; exit 2; }
"$iac" sweep --help | grep -q 'MPI enabled' ||
  { echo "bench-sweep-mpi: $iac was built without MPI (Debian: libopenmpi-dev)" >&2; exit 2; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1  # as root in containers

printf 'base: fig4-ext\nrandom: {samples: %d}\nretention: none\n' "$samples" > "$work/sweep.yaml"
seconds() { date +%s.%N; }
echo "| round | 1 rank (s) | 2 ranks (s) | ratio |"
echo "| --- | --- | --- | --- |"
ratios=()
status=0
for round in $(seq 1 "$rounds"); do
  declare -A wall
  for ranks in 1 2; do
    out=$work/r$round-np$ranks
    start=$(seconds)
    mpirun --oversubscribe -np "$ranks" "$iac" sweep "$work/sweep.yaml" --out "$out" \
      > /dev/null 2> "$out.err" ||
      { echo "bench-sweep-mpi: -np $ranks failed: $(tail -n 3 "$out.err")" >&2; exit 1; }
    wall[$ranks]=$(awk -v a="$start" -v b="$(seconds)" 'BEGIN { print b - a }')
  done
  ratio=$(awk -v one="${wall[1]}" -v two="${wall[2]}" 'BEGIN { printf "%.2f", one / two }')
  ratios+=("$ratio")
  printf '| %d | %.1f | %.1f | %s |\n' "$round" "${wall[1]}" "${wall[2]}" "$ratio"
done
"$iac" sweep "$work/sweep.yaml" --out "$work/local" --jobs 1 > /dev/null 2>&1
for table in "$work"/r*-np*/sweep.csv; do
  cmp -s "$work/local/sweep.csv" "$table" ||
    { echo "FAIL: $table is not the table of a local sweep" >&2; status=1; }
done
median=$(printf '%s\n' "${ratios[@]}" | sort -n | awk '{ v[NR] = $1 }
  END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }')
echo "speed-up of 2 ranks over 1 ($samples runs of fig4-ext): median of $rounds rounds $median" \
  "(target >= 1.8)"
[ "${KEEP:-0}" = 1 ] && echo "folders kept in $work" || rm -rf "$work"
exit $status

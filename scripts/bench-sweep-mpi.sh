#!/usr/bin/env bash
# Sweeps on MPI ranks: the wall time of `mpirun -np 1` and `mpirun -np 2` on 16 runs of
# fig4-ext (10 s each, retention none), their ratio (target >= 1.8 on 2 free cores) and a
# check that both write the table of a local run. Rank 0 runs runs on a thread of its own
# besides handing them out, so 2 ranks run 2 runs at a time.
#
#   scripts/bench-sweep-mpi.sh [IAC]      IAC defaults to build/cli/iac (built with MPI)
#   env: SAMPLES=16, KEEP=1 keeps the folders.
set -euo pipefail
iac=${1:-build/cli/iac}
samples=${SAMPLES:-16}
work=${WORK:-$(mktemp -d "${TMPDIR:-/tmp}/bench-sweep-mpi.XXXXXX")}
[ -x "$iac" ] || { echo "bench-sweep-mpi: no program $iac (build the iac target)" >&2; exit 2; }
command -v mpirun > /dev/null || { echo "bench-sweep-mpi: no mpirun (Debian: openmpi-bin)" >&2; exit 2; }
"$iac" sweep --help | grep -q 'MPI enabled' ||
  { echo "bench-sweep-mpi: $iac was built without MPI (Debian: libopenmpi-dev)" >&2; exit 2; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1  # as root in containers

printf 'base: fig4-ext\nrandom: {samples: %d}\nretention: none\n' "$samples" > "$work/sweep.yaml"
seconds() { date +%s.%N; }
declare -A wall
for ranks in 1 2; do
  start=$(seconds)
  mpirun --oversubscribe -np "$ranks" "$iac" sweep "$work/sweep.yaml" --out "$work/np$ranks" \
    > /dev/null 2> "$work/np$ranks.err" ||
    { echo "bench-sweep-mpi: -np $ranks failed: $(tail -n 3 "$work/np$ranks.err")" >&2; exit 1; }
  wall[$ranks]=$(awk -v a="$start" -v b="$(seconds)" 'BEGIN { print b - a }')
done
"$iac" sweep "$work/sweep.yaml" --out "$work/local" --jobs 1 > /dev/null 2>&1
status=0
for ranks in 1 2; do
  cmp -s "$work/local/sweep.csv" "$work/np$ranks/sweep.csv" ||
    { echo "FAIL: -np $ranks wrote another table than a local sweep" >&2; status=1; }
done
echo "| ranks | runs | wall (s) |"
echo "| --- | --- | --- |"
for ranks in 1 2; do printf '| %d | %d | %.1f |\n' "$ranks" "$samples" "${wall[$ranks]}"; done
awk -v one="${wall[1]}" -v two="${wall[2]}" \
  'BEGIN { printf "speed-up of 2 ranks over 1: %.2f (target >= 1.8 on 2 free cores)\n", one / two }'
[ "${KEEP:-0}" = 1 ] && echo "folders kept in $work" || rm -rf "$work"
exit $status

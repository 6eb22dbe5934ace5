#!/usr/bin/env bash
# An `iac sweep` on a Slurm cluster: every task is an MPI rank; rank 0 keeps the journal and
# the table and hands out runs, every rank runs one run at a time (docs/cluster.md).
#
#   sbatch scripts/slurm/iac-sweep.sbatch SWEEP DIR     from the repository's root, where
#                                                       build/cli/iac is (or IAC=/path/iac)
#
# SWEEP: a sweep file or a shipped sweep's name; DIR: the sweep's folder. They, the base
# scenario and its robot files must be on a filesystem every node sees at the same path.
# The sweep runs with --resume, so the same command starts it, and after a job was killed or
# hit its time limit, runs only what DIR/journal.csv lacks; when DIR/sweep.csv exists the
# sweep is complete and the job stops at once. Jobs of one name run one after another
# (--dependency=singleton below): submit the same command twice or more to chain them, and
# give another sweep another name (sbatch --job-name=iac-NAME ...) to run it beside; never
# two jobs on one DIR at once (nothing locks the journal).
#
# Untested on a real Slurm cluster (there was none to try it on). Checked: bash -n, the
# ShellCheck linter, and runs under a stand-in srun that calls `mpirun -np $SLURM_NTASKS`
# (the line below is then the tested `mpirun -np N iac sweep SWEEP --out DIR --resume`).
#
# Set these for your cluster; the values are examples.
#SBATCH --job-name=iac-sweep
#SBATCH --dependency=singleton
#SBATCH --nodes=2
#SBATCH --ntasks-per-node=32
#   one rank per core: a rank runs one run at a time on one thread (rank 0 too, beside its
#   coordinating thread, which mostly sleeps); --jobs does not apply under MPI
#SBATCH --cpus-per-task=1
#SBATCH --mem-per-cpu=512M
#   a rank peaked at 27 MiB here (docs/performance.md); ask for your site's minimum
#SBATCH --time=04:00:00
#SBATCH --signal=TERM@120
#   SIGTERM to every rank 120 s (Slurm may add up to 60 s) before the time limit: the runs
#   going stop at their next step, every finished run is kept, rank 0 exits 143; without it
#   the SIGTERM comes at the limit and Slurm's KillWait (often 30 s) is the margin
#SBATCH --output=%x-%j.out
#   rank 0's progress line (every 10 s) and messages, and srun's
set -euo pipefail

sweep=${1:?usage: sbatch iac-sweep.sbatch SWEEP DIR}
out=${2:?usage: sbatch iac-sweep.sbatch SWEEP DIR}
iac=${IAC:-build/cli/iac}
mpi=${IAC_SRUN_MPI:-pmix}  # srun --mpi=: pmix for OpenMPI >= 3.1 (srun --mpi=list)

if [ -e "$out/sweep.csv" ]; then
  echo "iac-sweep: $out/sweep.csv exists: the sweep is complete"
  exit 0
fi
"$iac" sweep --help | grep -q 'MPI enabled' ||
  { echo "iac-sweep: $iac was built without MPI (docs/cluster.md, Build)" >&2; exit 2; }
# Every task must be a rank of one MPI job. A task that srun starts without MPI's process
# management (PMIx or PMI) would run the whole sweep by itself into the same folder. These
# are the variables iac looks for to tell it runs as a rank.
# shellcheck disable=SC2016  # expanded by each task's shell
srun --mpi="$mpi" bash -c '[ -n "${PMIX_RANK:-}${PMI_RANK:-}${OMPI_COMM_WORLD_SIZE:-}" ]' ||
  { echo "iac-sweep: srun --mpi=$mpi does not start MPI ranks (try IAC_SRUN_MPI=pmi2)" >&2; exit 2; }

# --kill-on-bad-exit: a rank that dies ends the job step (rank 0 would otherwise wait for
# it until the time limit); the journal keeps what finished.
status=0
srun --mpi="$mpi" --kill-on-bad-exit=1 "$iac" sweep "$sweep" --out "$out" --resume || status=$?

if [ -e "$out/sweep.csv" ]; then
  echo "iac-sweep: complete: $out/sweep.csv (exit $status: 1 if some run failed)"
elif [ -e "$out/journal.csv" ]; then
  rows=$(($(wc -l < "$out/journal.csv") - 2))
  echo "iac-sweep: stopped (exit $status) with $rows finished runs in $out/journal.csv;" \
    "submit the same command again to run the rest"
else
  echo "iac-sweep: failed (exit $status) before the sweep started" >&2
fi
exit "$status"

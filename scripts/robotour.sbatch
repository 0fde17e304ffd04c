#!/usr/bin/env bash
# Example Slurm batch script: one robotour job over several nodes with Open MPI (docs/mpi.md).
#   sbatch scripts/robotour.sbatch JOB.yaml [more robotour run options]
# also runs outside Slurm (ROBOTOUR_RANKS ranks on this machine, default 2):
#   bash scripts/robotour.sbatch JOB.yaml --cache /shared/robotour/transfers.h5
# One rank per node, each with all the node's cores as TBB threads; rank 0 (the first node) reads
# the job, owns the cache and writes the outputs, so only it needs them on its disk.
#SBATCH --job-name=robotour
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=32
#SBATCH --time=04:00:00
# Two minutes before the time limit Slurm signals this script, which stops robotour cleanly
# (exit 4, everything solved is cached; resubmit the same script to resume).
#SBATCH --signal=B:USR1@120
set -euo pipefail
[ $# -ge 1 ] || { echo "usage: sbatch $0 JOB.yaml [robotour run options]" >&2; exit 2; }
job="$1"; shift
ranks="${SLURM_NTASKS:-${ROBOTOUR_RANKS:-2}}"
threads="${SLURM_CPUS_PER_TASK:-1}"
robotour="${ROBOTOUR:-$(dirname "$0")/../build/robotour}"

# Inside an allocation mpirun takes the nodes from Slurm and places one rank per node; outside,
# all ranks share this machine. --bind-to none leaves each rank's TBB pool free to use its cores.
if [ -n "${SLURM_JOB_ID:-}" ]; then placement=(--map-by ppr:1:node); else placement=(--oversubscribe); fi
mpirun -n "$ranks" "${placement[@]}" --bind-to none "$robotour" run "$job" --threads "$threads" --progress never "$@" &
launcher=$!
# On SIGINT/SIGTERM mpirun kills every rank itself and exits 1; on SIGUSR1 it forwards the signal,
# robotour finishes its batches and exits 4. So turn this script's signals into SIGUSR1
# (`scancel --signal=USR1 --batch JOBID` reaches here too).
trap 'kill -USR1 "$launcher" 2>/dev/null || true' INT TERM USR1
rc=0
wait "$launcher" || rc=$?
while kill -0 "$launcher" 2>/dev/null; do  # a trapped signal interrupted `wait`: wait again
  rc=0
  wait "$launcher" || rc=$?
done
exit "$rc"

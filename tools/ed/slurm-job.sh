#!/bin/bash
# tools/ed/slurm-job.sh -- one job of the paper tier under Slurm, as
# tools/ed/submit-tier.sh submits it: an array task runs DIR/run-<task id>.sh
# (the commands make gives for the realization of that seed), the merge job
# DIR/merge.sh.  Support code: explains no physics.
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --mem=500M
#SBATCH --time=04:00:00
set -euo pipefail
case "${1:-}" in
  -h|--help) echo "usage: sbatch [--array=SEEDS] tools/ed/slurm-job.sh DIR run|merge   (tools/ed/submit-tier.sh submits it)"; exit 0 ;;
esac
bad() { echo "slurm-job.sh: $*; see tools/ed/submit-tier.sh --help" >&2; exit 2; }
[ $# = 2 ] || bad "need DIR and run or merge"
case $2 in
  run)   [ -n "${SLURM_ARRAY_TASK_ID:-}" ] || bad "no SLURM_ARRAY_TASK_ID: a run is an array task"
         job=$1/run-$SLURM_ARRAY_TASK_ID.sh ;;
  merge) job=$1/merge.sh ;;
  *)     bad "the kind is run or merge, not '$2'" ;;
esac
[ -r "$job" ] || bad "no job script $job"
[ -f tools/ed/submit-tier.sh ] || bad "not started in the project root (the working folder is $(pwd))"
exec bash -eo pipefail "$job"

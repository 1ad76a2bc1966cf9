#!/bin/bash
# tools/ed/slurm-array.sh -- one realization of ed per Slurm array task
# (chapter 6, Section 6.14).  Submit from the project root:
#
#   OUT=data/paper/ed/a0.85_L2x1 sbatch --array=1-10 tools/ed/slurm-array.sh \
#       --d 2 --alpha 0.85 --density 0.025 --L1 2 --L2 1 \
#       --transient 10000 --collisions-per-particle 100000
#
# Task k uses seed k and writes $OUT/r<k>.tsv.  When all tasks are done:
#   sbatch --dependency=afterok:<jobid> --wrap "build/bin/ed merge $OUT/r*.tsv > $OUT/merged.tsv"
# (or run the merge by hand).  A realization of 1e5 collisions per particle
# at N = 80 takes about a minute on one core of the development machine.
#SBATCH --job-name=ed
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --mem=200M
#SBATCH --time=04:00:00
#SBATCH --output=ed-%A_%a.log
set -euo pipefail
: "${OUT:?set OUT to the output folder}"
: "${SLURM_ARRAY_TASK_ID:?submit with sbatch --array}"
mkdir -p "$OUT"
build/bin/ed "$@" --seed "$SLURM_ARRAY_TASK_ID" --progress 60 --out "$OUT/r$SLURM_ARRAY_TASK_ID.tsv" > /dev/null

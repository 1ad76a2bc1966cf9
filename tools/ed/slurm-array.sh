#!/bin/bash
# tools/ed/slurm-array.sh -- one realization of ed per Slurm array task
# (chapter 6, Section @sec:ed-realizations).  Support code: explains no physics.
# Submit from the project root:
#
#   OUT=data/paper/ed/a0.85_L2x1 sbatch --array=1-10 tools/ed/slurm-array.sh \
#       --d 2 --alpha 0.85 --density 0.025 --L1 2 --L2 1 \
#       --transient 10000 --collisions-per-particle 100000
#
# Task k uses seed k and writes $OUT/r<k>.tsv.  When all tasks are done:
#   sbatch --dependency=afterok:<jobid> --wrap "build/bin/ed merge $OUT/r*.tsv > $OUT/merged.tsv.tmp && mv $OUT/merged.tsv.tmp $OUT/merged.tsv"
# (--wrap runs /bin/sh; use a fresh OUT, the glob takes every r*.tsv there),
# or run the merge by hand (tests/test-slurm.sh does both on a one-node
# cluster; tools/ed/submit-tier.sh submits the whole paper tier this way).
# A realization of 1e5 collisions per particle
# at N = 80 takes about a minute on one core of the development machine.
#SBATCH --job-name=ed
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --mem=200M
#SBATCH --time=04:00:00
#SBATCH --output=ed-%A_%a.log
set -euo pipefail
usage() {
  cat <<'EOF'
usage: OUT=OUTDIR sbatch --array=1-NREAL tools/ed/slurm-array.sh ED-OPTIONS...

One realization of ed per Slurm array task: task k runs ed ED-OPTIONS
--seed k and writes OUTDIR/r<k>.tsv (submit from the project root; ed is
$WB_BIN/ed if WB_BIN is set, else build/bin/ed).  Merge when all are done:
  build/bin/ed merge OUTDIR/r*.tsv > OUTDIR/merged.tsv   (a fresh OUTDIR)
(or sbatch --dependency=afterok:JOBID --wrap "...", see the script's header).
EOF
}
bad() { echo "slurm-array.sh: $*; see tools/ed/slurm-array.sh --help" >&2; exit 2; }
case "${1:-}" in -h|--help) usage; exit 0 ;; esac
[ -n "${OUT:-}" ] || bad "set OUT to the output folder"
[ -n "${SLURM_ARRAY_TASK_ID:-}" ] || bad "no SLURM_ARRAY_TASK_ID: submit with sbatch --array"
# sbatch runs a copy of this script from its spool folder: ed is found from the
# submission folder, not from $0.
[ -f tools/ed/slurm-array.sh ] && [ -f chapters/07-reproduction.mk ] || bad "started in $(pwd), not in the project root: submit from there"
ed=${WB_BIN:-build/bin}/ed
[ -x "$ed" ] || bad "$ed is not built (make all), or not submitted from the project root"
mkdir -p "$OUT"
"$ed" "$@" --seed "$SLURM_ARRAY_TASK_ID" --progress 60 --out "$OUT/r$SLURM_ARRAY_TASK_ID.tsv" > /dev/null

#!/bin/sh
# tools/ed/parallel.sh -- run independent realizations of ed with GNU parallel
# and merge them (chapter 6, Section 6.14).
#
#   tools/ed/parallel.sh OUTDIR NREAL [--sshloginfile FILE] -- ED-OPTIONS...
#
# Runs NREAL realizations with seeds 1..NREAL (each writes OUTDIR/r<seed>.tsv
# with --out), then writes OUTDIR/merged.tsv with `ed merge`.  With
# --sshloginfile the jobs go to the hosts listed in FILE (GNU parallel's
# format: one "[ncpus/]host" per line, ":" for the local machine); each host
# needs the same build/bin/ed at the same path and a shared OUTDIR (or use
# parallel's --return / --transferfile).  Without it, one job per core here.
# Example:
#   tools/ed/parallel.sh data/paper/ed/a0.85_L2x1 10 -- --d 2 --alpha 0.85 \
#       --density 0.025 --L1 2 --L2 1 --transient 10000 --collisions-per-particle 100000
set -eu
out=$1; n=$2; shift 2
login=""
if [ "${1:-}" = "--sshloginfile" ]; then login="--sshloginfile $2"; shift 2; fi
[ "${1:-}" = "--" ] && shift
command -v parallel >/dev/null 2>&1 || { echo "parallel.sh: GNU parallel is not installed (apt-get install parallel); use make -j or tools/ed/slurm-array.sh" >&2; exit 2; }
ed=$(cd "$(dirname "$0")/../.." && pwd)/build/bin/ed
mkdir -p "$out"
seq 1 "$n" | parallel $login --halt now,fail=1 "$ed $* --seed {} --progress 0 --out $out/r{}.tsv > /dev/null"
"$ed" merge "$out"/r*.tsv > "$out/merged.tsv.tmp" && mv "$out/merged.tsv.tmp" "$out/merged.tsv"
echo "parallel.sh: $n realizations merged into $out/merged.tsv"

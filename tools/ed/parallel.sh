#!/bin/sh
# tools/ed/parallel.sh -- run independent realizations of ed with GNU parallel
# and merge them (chapter 6, Section @sec:ed-realizations).  Support code: explains no physics.
# Tested locally by tests/test-ed-parallel.sh, over ssh by tests/test-ssh.sh (make check).
set -eu
usage() {
  cat <<'EOF'
usage: tools/ed/parallel.sh OUTDIR NREAL [--sshloginfile FILE] -- ED-OPTIONS...

Run NREAL realizations of ed with seeds 1..NREAL under GNU parallel (each
writes OUTDIR/r<seed>.tsv with --out), then merge exactly those files with
`ed merge` into OUTDIR/merged.tsv (written atomically; removed first, so a
failed run leaves none).  If a realization or the merge fails, the remaining
jobs are killed and the script exits non-zero.

Without --sshloginfile: one job per core of this machine.  With it, the jobs
go to the hosts listed in FILE, GNU parallel's format: one "[ncpus/]host" per
line, ":" for this machine (so a FILE holding "2/:" runs two jobs here).  Each
host needs ssh without a password, the same ed at the same absolute path, and
OUTDIR on a shared file system; OUTDIR is made absolute before the jobs start.

ed is $WB_BIN/ed if WB_BIN is set, else build/bin/ed of this checkout
(make deps installs GNU parallel, Debian package `parallel`).
Example:
  tools/ed/parallel.sh data/paper/ed/a0.85_L2x1 10 -- --d 2 --alpha 0.85 \
      --density 0.025 --L1 2 --L2 1 --transient 10000 --collisions-per-particle 100000
EOF
}
bad() { echo "parallel.sh: $*; see tools/ed/parallel.sh --help" >&2; exit 2; }
case "${1:-}" in -h|--help) usage; exit 0 ;; esac
[ $# -ge 2 ] || bad "need OUTDIR and NREAL"
out=$1; n=$2; shift 2
case $n in '' | *[!0-9]* | 0*) bad "NREAL must be a positive integer, not '$n'" ;; esac
login=""
if [ "${1:-}" = "--sshloginfile" ]; then
  [ $# -ge 2 ] || bad "--sshloginfile needs a FILE"
  login=$2; shift 2
  [ -r "$login" ] || bad "cannot read the sshloginfile '$login'"
fi
if [ "${1:-}" = "--" ]; then shift; fi
command -v parallel >/dev/null 2>&1 || { echo "parallel.sh: GNU parallel is not installed (make deps, or apt-get install parallel); use make -j or tools/ed/slurm-array.sh" >&2; exit 2; }
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=${WB_BIN:-$root/build/bin}
ed=$(cd "$bin" 2>/dev/null && pwd)/ed || bad "no folder $bin (WB_BIN)"
[ -x "$ed" ] || bad "$ed is not built (make all)"
mkdir -p "$out"
out=$(cd "$out" && pwd)                       # remote jobs start in the login folder
rm -f "$out/merged.tsv" "$out/merged.tsv.tmp"

# -q quotes ed and every option for the (local or remote) shell, so paths with
# spaces survive; {} is the seed.  ed's stdout repeats its --out file: dropped.
# --will-cite: upstream GNU parallel otherwise prints a citation notice.
seq 1 "$n" | parallel --will-cite ${login:+--sshloginfile "$login"} --halt now,fail=1 \
    -q "$ed" "$@" --seed {} --progress 0 --out "$out/r{}.tsv" > /dev/null \
  || { rc=$?; echo "parallel.sh: a realization failed (parallel exit status $rc); nothing merged" >&2; exit 1; }

# Merge exactly this run's files, in seed order (not a glob: old r*.tsv of
# another run in OUTDIR must not join the merge).
k=$n; set --
while [ "$k" -ge 1 ]; do set -- "$out/r$k.tsv" "$@"; k=$((k - 1)); done
if ! "$ed" merge "$@" > "$out/merged.tsv.tmp"; then
  rm -f "$out/merged.tsv.tmp"
  echo "parallel.sh: ed merge failed; nothing merged" >&2
  exit 1
fi
mv "$out/merged.tsv.tmp" "$out/merged.tsv"
echo "parallel.sh: $n realizations merged into $out/merged.tsv"

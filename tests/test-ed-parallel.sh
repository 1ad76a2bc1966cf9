#!/bin/sh
# test-ed-parallel.sh -- TAP lines: tools/ed/parallel.sh (chapter 6, Section
# @sec:ed-realizations) run for real on this machine, with and without an sshloginfile (":"
# is this machine to GNU parallel, so the file is read but no ssh is made).
# Its per-seed summaries must equal those of the same seeds run one after the
# other, and its merged.tsv must equal `ed merge` of those serial files, value
# for value (only the CPU-time lines may differ).  A failing realization must
# make it exit non-zero and leave no merged.tsv.  Binaries: $WB_BIN (make check
# sets it), else build/bin.  About a second.  Support code: explains no physics.
set -u
# shellcheck source=SCRIPTDIR/lib.sh
. "$(dirname "$0")/lib.sh"
export WB_BIN                                 # parallel.sh takes ed from it too
ed=$WB_BIN/ed
par=tools/ed/parallel.sh

if ! command -v parallel >/dev/null 2>&1; then
  nok "GNU parallel is not installed: run make deps (as root) to install the Debian package parallel"
  exit 0
fi
wb_tmpdir

opts="--d 2 --alpha 0.85 --density 0.025 --L1 2 --L2 1 --collisions-per-particle 50 --transient 5"
nreal=3
# same A B: exit 0 when the two summaries have the same non-timing values and
# at least one line (an empty file equals an empty file, which proves nothing).
same() { [ -s "$1" ] && [ -s "$2" ] && values "$1" > "$tmp/a" && values "$2" > "$tmp/b" && [ -s "$tmp/a" ] && cmp -s "$tmp/a" "$tmp/b"; }

# The reference: the same seeds one after the other, merged by ed merge.
mkdir -p "$tmp/serial"
rc=0; files=""
for s in $(seq 1 $nreal); do
  # shellcheck disable=SC2086 # opts is a list of options
  "$ed" $opts --seed "$s" --progress 0 --out "$tmp/serial/r$s.tsv" > /dev/null || rc=1
  files="$files $tmp/serial/r$s.tsv"
done
# shellcheck disable=SC2086 # files holds no spaces (mktemp)
"$ed" merge $files > "$tmp/serial/merged.tsv" || rc=1
check $rc "the serial reference: $nreal realizations and ed merge"

# run LABEL OUTDIR [--sshloginfile FILE]: parallel.sh, then the comparisons.
run() {
  label=$1; out=$2; shift 2
  mkdir -p "$out"
  printf 'alpha\t1\nseed\t9\n' > "$out/r9.tsv"  # an old file of another run: not to be merged
  # shellcheck disable=SC2086
  "$par" "$out" $nreal "$@" -- $opts > "$tmp/log" 2>&1
  check $? "parallel.sh $label exits 0"
  bad=""
  for s in $(seq 1 $nreal); do same "$out/r$s.tsv" "$tmp/serial/r$s.tsv" || bad="$bad $s"; done
  if [ -z "$bad" ]; then ok "parallel.sh $label: seeds 1..$nreal give the serial summaries"
  else nok "parallel.sh $label: seed(s)$bad differ from the serial run"; fi
  same "$out/merged.tsv" "$tmp/serial/merged.tsv"
  check $? "parallel.sh $label: merged.tsv equals ed merge of the serial files"
}
run "on the local cores" "$tmp/local"
echo ":" > "$tmp/login"
run "with --sshloginfile ':'" "$tmp/ssh one" --sshloginfile "$tmp/login"
echo "2/:" > "$tmp/login2"
run "with --sshloginfile '2/:'" "$tmp/ssh two" --sshloginfile "$tmp/login2"

# A failing realization (an unknown option: ed exits 2) fails the whole run
# and an old merged.tsv does not survive it.
mkdir -p "$tmp/fail"
cp "$tmp/serial/merged.tsv" "$tmp/fail/merged.tsv"
# shellcheck disable=SC2086
"$par" "$tmp/fail" $nreal -- $opts --no-such-option > "$tmp/log" 2>&1
rc=$?
if [ $rc != 0 ]; then ok "parallel.sh exits $rc when a realization fails"; else nok "parallel.sh exits 0 when a realization fails"; fi
if [ ! -e "$tmp/fail/merged.tsv" ] && [ ! -e "$tmp/fail/merged.tsv.tmp" ]; then ok "a failed run leaves no merged file"
else nok "a failed run leaves a merged file"; fi

# Usage: --help prints and exits 0; bad usage exits 2 with one line.
for s in "$par" tools/ed/slurm-array.sh; do
  n=$(basename "$s")
  "$s" --help > "$tmp/help" 2>&1
  rc=$?
  if [ $rc = 0 ] && grep -q '^usage:' "$tmp/help"; then ok "$n --help prints its usage and exits 0"
  else nok "$n --help exits $rc"; fi
  env -u OUT -u SLURM_ARRAY_TASK_ID "$s" > "$tmp/out" 2> "$tmp/err"
  rc=$?
  if [ $rc = 2 ] && [ ! -s "$tmp/out" ] && [ "$(wc -l < "$tmp/err")" = 1 ]; then ok "$n without arguments exits 2 with one line"
  else nok "$n without arguments exits $rc with $(wc -l < "$tmp/err") line(s) on stderr"; fi
done

#!/bin/sh
# test-stamp-table.sh -- TAP: the dry run of the paper tier's simulations
# (make -n QUALITY=paper paper-data-runs, the first step of make paper-data)
# completes with every run behind its command stamp (Makefile, "parameters"),
# whatever the size of make's file table.  GNU make 4.3 (Debian 12) walks its
# file table in snap_deps and enters there each file it first meets in an
# .EXTRA_PREREQS; when those new files make the table grow during the walk,
# make reads the freed table and crashes (exit 139).  So the Makefile names
# every stamp as a target, and no file is new by then.  Whether the table
# grows depends on how many files the makefiles name, so the dry run is also
# made with the table padded (a rule with G prerequisites, --eval) so that
# its final fill exceeds the fill at which it grows by 1/2, 1 and 3/2 times
# the number of stamps: had the stamps been new in snap_deps, the table would
# have grown during the walk in at least one of them.
# In a scratch clone (nothing built: a dry run needs no program).
# Support code: explains no physics.
set -u
# shellcheck source=SCRIPTDIR/lib.sh
. "$(dirname "$0")/lib.sh"
# shellcheck disable=SC2119
scratch_clone
cmd="make -n QUALITY=paper paper-data-runs"
dry() {  # dry [ARG...]: the dry run
  rc=0; make -C "$r" --no-print-directory -n SAN=0 QUALITY=paper "$@" paper-data-runs > "$tmp/out" 2> "$tmp/err" || rc=$?
}
# padded G: the dry run, the file table padded by G + 1 files, and make's data base
# (-p; not in the first run, which records the stamps: -p would go into the record)
padded() { dry -p --eval "wb-pad: \$(shell seq -f wb-pad-%g 1 $1)"; }
dry
is "$cmd exits 0 (139: make crashed)" "$rc" 0
if [ "$rc" != 0 ]; then sed 's/^/# /' "$tmp/err" | tail -5; exit 0; fi
grep -q '^echo "paper-data: [0-9][0-9]* summaries' "$tmp/out"; check $? "... and reaches the recipe of paper-data-runs"
padded 0
is "... and with -p (make's data base)" "$rc" 0
# the runs of the dry run, and the prerequisites make gave each (its data base)
runs=$(grep -o -- '--out data/paper/ed/[^ ]*/runs/[^ ]*\.tsv' "$tmp/out" | sed 's/^--out //' | sort -u)
nostamp=$(for f in $runs; do
  grep -q "^$f:.* build/cmd/paper/${f#data/paper/}\.cmd\( \|$\)" "$tmp/out" || echo "$f"; done | head -3 | paste -sd' ')
[ -n "$runs" ] && [ -z "$nostamp" ]
check $? "each of the $(echo "$runs" | wc -w) ed runs depends on its command stamp${nostamp:+ (not: $nostamp)}"
# "# files hash-table stats:" then "# Load=FILL/SIZE=..." (the last, if make restarted)
fill=$(sed -n '/^# files hash-table stats:/{n;s/^# Load=\([0-9]*\)\/.*/\1/p;}' "$tmp/out" | tail -1)
size=$(sed -n '/^# files hash-table stats:/{n;s/^# Load=[0-9]*\/\([0-9]*\)=.*/\1/p;}' "$tmp/out" | tail -1)
stamps=$(grep -c '^WB_STAMPED += ' "$r/build/cmd/paper/stamped.mk")
if [ -z "$fill" ] || [ -z "$size" ] || [ "$stamps" -lt 2 ]; then
  nok "make's data base names the size of its file table (fill '$fill', size '$size') and the stamps are recorded ($stamps)"
  exit 0
fi
# make grows a table of SIZE slots when more than SIZE - SIZE/16 are filled
lo=$((size - size / 16 - fill - 1)); [ "$lo" -ge 0 ] || lo=0
step=$((stamps / 2))
for g in $((lo + step)) $((lo + 2 * step)) $((lo + 3 * step)); do
  padded "$g"
  is "$cmd with the file table padded by $g files (of $fill in $size slots; $stamps stamps) exits 0" "$rc" 0
done

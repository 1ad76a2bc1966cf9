#!/bin/bash
# test-writes.sh -- TAP lines: crowded and full disks (issue 21, README "Data
# safety").  Eight ed runs writing the same --out at once leave exactly one
# run's complete file; make -j2 of the tier cannot mix two jobs' writes
# (every recipe writes through a temporary and a rename, no file is written
# by two recipes) and writes what make -j1 writes (a part of the tier, in a
# scratch clone); a write that fails midway -- a file-size limit (prlimit
# --fsize: EFBIG, SIGXFSZ ignored) or a full tmpfs (ENOSPC, mounted here
# when root, else SKIP) -- gets one line naming the file and the reason,
# exit 1, no summary on stdout, no temporary, and the earlier good file and
# checkpoint stay byte for byte as they were.  Binaries: $WB_BIN (else
# build/bin), the command stamps beside it.  About 20 s.  Support code.
set -u
# shellcheck source=SCRIPTDIR/lib.sh
. "$(dirname "$0")/lib.sh"
ed=$(cd "$(dirname "$WB_BIN/ed")" && pwd)/ed
mnt=""
on_exit() { [ -n "$mnt" ] && umount "$mnt" 2>/dev/null; }
wb_tmpdir
small="--d 2 --alpha 0.85 --density 0.025 --L1 2 --L2 1 --collisions-per-particle 100 --transient 5"

# --- eight writers, one --out ------------------------------------------------
bad=0
for round in 1 2 3; do
  pids=""
  for i in 1 2 3 4 5 6 7 8; do
    # shellcheck disable=SC2086
    $ed $small --seed $((round * 10 + i)) --out "$tmp/shared.tsv" --series "$tmp/shared-series.tsv" > "$tmp/out$i" 2>/dev/null &
    pids="$pids $!"
  done
  # shellcheck disable=SC2086
  wait $pids
  match=0
  for i in 1 2 3 4 5 6 7 8; do [ "$(values "$tmp/shared.tsv")" = "$(values "$tmp/out$i")" ] && match=$((match + 1)); done
  hseed=$(sed -n 's/^# seed: //p' "$tmp/shared.tsv")
  bseed=$(awk -F '\t' '$1 == "seed" { print $2 }' "$tmp/shared.tsv")
  sseed=$(sed -n 's/^# seed: //p' "$tmp/shared-series.tsv")
  # the series must be the whole series of the run its header names: that run again, alone
  # shellcheck disable=SC2086
  [ -n "$sseed" ] && $ed $small --seed "$sseed" --series "$tmp/alone-series.tsv" > /dev/null 2>&1
  if [ $match != 1 ] || [ "$hseed" != "$bseed" ] || [ -z "$sseed" ] || ls "$tmp"/*.tmp* >/dev/null 2>&1 ||
     [ "$(grep -v '^#' "$tmp/shared-series.tsv")" != "$(grep -v '^#' "$tmp/alone-series.tsv")" ]; then
    bad=$((bad + 1)); echo "# round $round: $match matching summaries, header seed $hseed, body seed $bseed, series of seed $sseed"
  fi
done
check $bad "eight runs writing one --out and one --series at once, three times: each time exactly one run's complete file (the series that run writes alone), no temporary left"

# --- make -j2 of the tier (1) ---------------------------------------------------------
# (1) Every recipe of the tier -- its exact commands, as make runs them, are the
# command stamps $B/cmd/QUALITY/*.cmd (Makefile, "parameters") -- writes its
# files by a program's --out, --gp, --series or --modes (wb_data: a unique
# temporary, renamed) or by "> X.tmp && mv X.tmp X", never into a file in
# place, and no file is written by two recipes: so no two jobs of make -j2
# write one file, and no job reads another's half-written file.
cmds=$(dirname "$WB_BIN")/cmd
if ! ls "$cmds"/*/*.cmd > /dev/null 2>&1; then
  nok "no command stamps in $cmds (make figures writes them)"
else
  # shellcheck disable=SC2016
  find "$cmds" -name '*.cmd' | sort | xargs awk '
    FNR == 1 { n++ }
    { line = $0; sub(/\\$/, "", line); cmd[FILENAME] = cmd[FILENAME] " " line }
    END {
      for (f in cmd) {
        k = split(cmd[f], w, /[ \t]+/)
        for (i = 1; i < k; i++) {
          if (w[i] ~ /\/bin\/[a-z]+$/) prog = w[i]
          if (w[i] ~ /^--(out|gp|series)$/ || (w[i] == "--modes" && prog ~ /\/ed$/)) writes(w[i + 1], f)   # repro --modes reads
          else if (w[i] == ">" && w[i + 1] != "/dev/null") {
            if (w[i + 1] !~ /\.tmp$/ || w[i + 2] != "&&" || w[i + 3] != "mv" || w[i + 4] != w[i + 1]) { print "# in place: " w[i + 1] " (" f ")"; bad++ }
            else writes(w[i + 5], f)
          }
        }
      }
      for (p in by) { files++; if (nw[p] > 1) { print "# written by " nw[p] " recipes: " p; bad++ } }
      printf "%d %d %d\n", bad, n, files
    }
    function writes(p, f) { if (!((p, f) in seen)) { seen[p, f] = 1; nw[p]++ }; by[p] = 1 }' > "$tmp/recipes"
  read -r bad nrec nfiles <<EOF
$(tail -n 1 "$tmp/recipes")
EOF
  grep '^#' "$tmp/recipes"
  check "$bad" "the tier's $nrec recipes write their $nfiles files each by one recipe, through a temporary and a rename"
fi

# --- a file-size limit: EFBIG ---------------------------------------------------
# shellcheck disable=SC2086
$ed $small --seed 1 --out "$tmp/good.tsv" --checkpoint "$tmp/ck" --every 0 > /dev/null 2>&1
cp "$tmp/good.tsv" "$tmp/good.before"; cp "$tmp/ck" "$tmp/ck.before"
if ! command -v prlimit > /dev/null; then
  skip "prlimit (util-linux) is not installed"
else
  # shellcheck disable=SC2086
  prlimit --fsize=1000 "$ed" $small --seed 2 --out "$tmp/good.tsv" > "$tmp/out" 2> "$tmp/err"; rc=$?
  check $([ $rc = 1 ] && [ "$(wc -l < "$tmp/err")" = 1 ] && grep -q "good.tsv: cannot write: File too large" "$tmp/err" && [ ! -s "$tmp/out" ] && echo 0 || echo 1) \
    "--out past a 1000-byte file-size limit: exit 1, one line naming the file and the reason ($rc: $(head -c 200 "$tmp/err"))"
  check $(cmp -s "$tmp/good.tsv" "$tmp/good.before" && ! ls "$tmp"/*.tmp* >/dev/null 2>&1 && echo 0 || echo 1) "... the earlier file is untouched, no temporary left"
  # shellcheck disable=SC2086
  prlimit --fsize=10000 "$ed" $small --seed 1 --checkpoint "$tmp/ck" --every 0 > "$tmp/out" 2> "$tmp/err"; rc=$?
  check $(cmp -s "$tmp/ck" "$tmp/ck.before" && grep -q "could not write the checkpoint .*ck: File too large" "$tmp/err" && ! ls "$tmp"/*.tmp* >/dev/null 2>&1 && echo 0 || echo 1) \
    "a checkpoint past a 10000-byte limit: a warning names the file and the reason, the earlier checkpoint is untouched, no temporary (exit $rc)"
  "$ed" --resume "$tmp/ck" > /dev/null 2>&1
  check $? "... and still resumes"
fi

# --- a full disk: ENOSPC on a small tmpfs -------------------------------------
if [ "$(id -u)" != 0 ]; then
  skip "not root: no tmpfs can be mounted for the full-disk test"
elif ! mkdir "$tmp/mnt" || ! mount -t tmpfs -o size=128k tmpfs "$tmp/mnt" 2>/dev/null; then
  skip "mounting a tmpfs failed here"
else
  mnt=$tmp/mnt
  cp "$tmp/good.before" "$mnt/good.tsv"; cp "$tmp/ck.before" "$mnt/ck"
  dd if=/dev/zero of="$mnt/filler" bs=1k count=1000 status=none 2>/dev/null  # fills it
  # shellcheck disable=SC2086
  "$ed" $small --seed 2 --out "$mnt/good.tsv" --checkpoint "$mnt/ck" --every 0 > "$tmp/out" 2> "$tmp/err"; rc=$?
  check $([ $rc = 1 ] && grep -q "good.tsv: cannot write: No space left on device" "$tmp/err" && [ ! -s "$tmp/out" ] && echo 0 || echo 1) \
    "a full disk: exit 1, a line naming the file and the reason ($rc: $(tail -n 1 "$tmp/err" | head -c 200))"
  check $(grep -q "could not write the checkpoint .*ck: No space left on device" "$tmp/err" && echo 0 || echo 1) "... the checkpoint writes were refused with their reason"
  check $(cmp -s "$mnt/good.tsv" "$tmp/good.before" && cmp -s "$mnt/ck" "$tmp/ck.before" && ! ls "$mnt"/*.tmp* >/dev/null 2>&1 && echo 0 || echo 1) \
    "... the earlier file and checkpoint are untouched, no temporary left"
fi

# --- make -j2 of the tier (2) ---------------------------------------------------------
# make -j2 and make -j1 of a part of the tier -- ten ed runs (four of them
# with --modes) and their merges, in a scratch clone, with this ed (-o: not
# rebuilt) -- write the same files, value for value, and leave no temporary.
# Last: outside a git checkout scratch_clone ends the script with a SKIP line.
d1=data/quick/ed/fig1 d2=data/quick/ed/fig2
part="$d1/a0.85_0.5x1.tsv $d1/a0.85_1x1.tsv $d2/a1_1x1.tsv $d2/a1_2x1.tsv $d2/a1_2x2.tsv $d2/a0.85_1x1.tsv $d2/a0.85_2x1.tsv $d2/a0.85_2x2.tsv"
scratch_clone --shared
mkdir -p "$r/build/bin" && cp "$ed" "$r/build/bin/ed"
make_part() {  # N: make -jN of the part, its data moved to $tmp/jN
  # shellcheck disable=SC2086
  make -C "$r" -j"$1" --no-print-directory SAN=0 QUALITY=quick -o build/bin/ed $part > "$tmp/make$1.log" 2>&1 &&
    mv "$r/data/quick" "$tmp/j$1"
}
if make_part 1 && make_part 2; then
  tests/compare-data.sh "$tmp/j1" "$tmp/j2" > "$tmp/cmp"; rc=$?
  n=$(find "$tmp/j2" -type f | wc -l)
  check $([ $rc = 0 ] && [ "$n" = 24 ] && ! find "$tmp/j1" "$tmp/j2" -name '*.tmp*' | grep -q . && echo 0 || echo 1) \
    "make -j2 and make -j1 of ten ed runs and their merges write the same $n files, no temporary: $(tail -n 1 "$tmp/cmp")"
else
  nok "make of a part of the tier in a scratch clone failed: $(tail -n 3 "$tmp"/make*.log | tr '\n' ' ' | head -c 300)"
fi

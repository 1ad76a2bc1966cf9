#!/bin/bash
# test-merge.sh -- TAP lines: `ed merge` and `repro` check every number they
# read (issue 29, items 5, 6 and 14; README "Data safety").  From two real
# realizations, damaged copies are made -- NaN, inf, 1e999, a negative
# count, a negative error, an extra or a trailing column, a name twice, a
# file cut in the middle of a line (head -c 400), an empty file, another
# tier, another representation, a missing file -- and each must be refused
# with exit 2 and one line naming the file (and the line), nothing merged on
# stdout.  The same for the structure-factor files of ed --modes.  repro
# refuses a folder with a half-written, a NaN, a negative-error or an empty
# summary among good ones (naming that file), and two summaries of one box,
# and leaves its earlier --out as it was.  Binaries: $WB_BIN (else
# build/bin).  A few seconds.  Support code.
set -u
# shellcheck source=SCRIPTDIR/lib.sh
. "$(dirname "$0")/lib.sh"
WB_BIN=$(cd "$WB_BIN" && pwd)   # absolute: the script works in $tmp (make check passes build/bin)
ed=$WB_BIN/ed
repro=$WB_BIN/repro
wb_tmpdir
cd "$tmp" || exit 1
run="--d 2 --alpha 0.85 --density 0.025 --L1 2 --L2 1 --collisions-per-particle 200 --transient 10 --quiet"
for s in 1 2; do
  # shellcheck disable=SC2086
  "$ed" $run --seed $s --out s$s.tsv --modes m$s.tsv > /dev/null 2>&1 || nok "the realization of seed $s failed"
done
"$ed" merge s1.tsv s2.tsv > merged.txt 2> err && [ -s merged.txt ] && ok "two good summaries merge" || nok "two good summaries do not merge: $(cat err)"
"$ed" merge m1.tsv m2.tsv > merged-m.txt 2> err && [ -s merged-m.txt ] && ok "two good structure-factor files merge" || nok "the structure-factor files do not merge: $(cat err)"

# damage NAME SED-SCRIPT: s2.tsv edited into NAME
damage() { sed "$2" s2.tsv > "$1"; }
line_of() { grep -n "^$1	" s2.tsv | cut -d: -f1; }
damage nan.tsv 's/^f1	.*/f1	nan/'
refuses "f1 nan" "nan.tsv:$(line_of f1): f1 = nan is not a finite number" "$ed" merge s1.tsv nan.tsv
damage inf.tsv 's/^f2	.*/f2	inf/'
refuses "f2 inf" "inf.tsv:$(line_of f2): f2 = inf is not a finite number" "$ed" merge s1.tsv inf.tsv
damage huge.tsv 's/^a2	.*/a2	1e999/'
refuses "a2 1e999" "huge.tsv:$(line_of a2): a2 = 1e999 is out of the range" "$ed" merge s1.tsv huge.tsv
damage negcount.tsv 's/^collisions	.*/collisions	-5/'
refuses "collisions -5" "negcount.tsv:$(line_of collisions): collisions = -5 is not a positive integer" "$ed" merge s1.tsv negcount.tsv
damage fraccount.tsv 's/^samples	.*/samples	12.5/'
refuses "samples 12.5" "samples = 12.5 is not a positive integer" "$ed" merge s1.tsv fraccount.tsv
damage negerr.tsv 's/^f1_err	.*/f1_err	-1/'
refuses "f1_err -1" "negerr.tsv:$(line_of f1_err): f1_err = -1 is negative" "$ed" merge s1.tsv negerr.tsv
damage extra.tsv 's/^f1	\(.*\)/f1	\1	7/'
refuses "an extra column" "extra.tsv:$(line_of f1): f1: more than one value" "$ed" merge s1.tsv extra.tsv
damage trailing.tsv 's/^f1	\(.*\)/f1	\1	/'
refuses "a trailing tab" "trailing.tsv:$(line_of f1): f1: more than one value" "$ed" merge s1.tsv trailing.tsv
damage twice.tsv "$(line_of f1)p"
refuses "a name twice" "twice.tsv:$(( $(line_of f1) + 1 )): f1 appears twice" "$ed" merge s1.tsv twice.tsv
damage plateau.tsv 's/^plateau	.*/plateau	0.5/'
refuses "plateau 0.5" "plateau = 0.5 is not 0 or 1" "$ed" merge s1.tsv plateau.tsv
head -c $(( $(stat -c %s s2.tsv) - 7 )) s2.tsv > half.tsv   # in the middle of the last line
refuses "a summary cut in the middle of a line" "half.tsv:[0-9]*: the last line has no end" "$ed" merge s1.tsv half.tsv
: > empty.tsv
refuses "an empty file" "empty.tsv: is empty" "$ed" merge s1.tsv empty.tsv
damage paper.tsv 's/^# quality: quick/# quality: paper/'
refuses "quick with paper" "s1.tsv is of the quick tier, paper.tsv of the paper tier" "$ed" merge s1.tsv paper.tsv
damage alpha.tsv 's/^# param: --transient = 10$/# param: --transient = 20/'
refuses "another --transient in the header" "differ in --transient (10 and 20)" "$ed" merge s1.tsv alpha.tsv
# shellcheck disable=SC2086
"$ed" $run --seed 3 --representation cooling > cooling.tsv 2> /dev/null
refuses "a steady run with a cooling run (not: 't_total' is not in ...)" "differ in representation (steady and cooling)" "$ed" merge s1.tsv cooling.tsv
refuses "a missing file: the reason and the program" "^ed merge: missing.tsv: cannot read: No such file or directory" "$ed" merge s1.tsv missing.tsv

# --- the structure-factor files -----------------------------------------------------
mdamage() {  # NAME AWK-PROGRAM: m2.tsv's first row edited into NAME
  awk -F '\t' -v OFS='\t' "!/^#/ && !done { $2; done = 1 } { print }" m2.tsv > "$1"
}
mdamage mnan.tsv '$4 = "nan"'
refuses "a structure factor nan" "mnan.tsv:[0-9]*: column 4 is not a finite number" "$ed" merge m1.tsv mnan.tsv
mdamage mneg.tsv '$5 = -0.5'
refuses "a negative structure-factor error" "mneg.tsv: row 1: an error is negative" "$ed" merge m1.tsv mneg.tsv
mdamage msam.tsv '$(NF - 1) = 0'
refuses "a star with 0 samples" "msam.tsv: row 1: the samples are not a positive integer" "$ed" merge m1.tsv msam.tsv
mdamage mjunk.tsv '$NF = $NF "x"'
refuses "a row with junk after its numbers" "mjunk.tsv:[0-9]*: 'x" "$ed" merge m1.tsv mjunk.tsv
head -c 3000 m2.tsv > mhalf.tsv
refuses "a structure-factor file cut short" "mhalf.tsv:[0-9]*: a line cut short" "$ed" merge m1.tsv mhalf.tsv

# --- repro: a folder of summaries ---------------------------------------------------------
mkdir -p d
cp merged.txt d/a.tsv
# shellcheck disable=SC2086
"$ed" --d 2 --alpha 0.85 --density 0.025 --L1 1 --L2 1 --collisions-per-particle 200 --transient 10 --quiet --seed 5 > d/b.tsv 2> /dev/null
"$repro" fig2 --dir d --out r.tsv > /dev/null 2> err && [ -s r.tsv ] && ok "repro reads a folder of good summaries" || nok "repro refuses good summaries: $(cat err)"
cp r.tsv r.before
for bad in half nan negerr empty; do
  cp "$bad.tsv" d/"$bad".tsv
  refuses "repro with a $bad summary among good ones: that file is named" "^repro fig2: --dir: d/$bad.tsv" "$repro" fig2 --dir d --out r.tsv
  rm d/"$bad".tsv
done
cmp -s r.tsv r.before && ok "... and repro's earlier --out is as it was" || nok "repro's earlier --out was overwritten"
# a whole summary that describes no box: no d (every reader takes d as an integer), d = 4, alpha 0, no L2
for cut in "nod:^d	" "d4:s/^d	.*/d	4/" "alpha0:s/^alpha	.*/alpha	0/" "noL2:^L2	"; do
  name=${cut%%:*} how=${cut#*:}
  case $how in s/*) sed "$how" d/b.tsv > "d/$name.tsv" ;; *) grep -v "$how" d/b.tsv > "d/$name.tsv" ;; esac
  refuses "repro with a summary of no box ($name): named, with the reason" "^repro fig2: --dir: d/$name.tsv is not a summary of an ed box" "$repro" fig2 --dir d --out r.tsv
  rm "d/$name.tsv"
done
cp d/a.tsv d/a-copy.tsv
refuses "repro with two summaries of one box" "d/a-copy.tsv and d/a.tsv are summaries of one box\|d/a.tsv and d/a-copy.tsv are summaries of one box" "$repro" fig2 --dir d --out r.tsv
rm d/a-copy.tsv
# a modes table beside a summary (DIR/k/NAME.tsv) with a NaN
mkdir -p d/k
"$ed" merge m1.tsv m2.tsv > d/k/a.tsv
awk -F '\t' -v OFS='\t' '!/^#/ && !done { $4 = "nan"; done = 1 } { print }' d/k/a.tsv > d/k/a.x && mv d/k/a.x d/k/a.tsv
refuses "repro with a modes table holding NaN" "d/k/a.tsv" "$repro" modes --dir d --out r.tsv
"$ed" merge m1.tsv m2.tsv > d/k/a.tsv
awk -F '\t' -v OFS='\t' '!/^#/ && !done { $1 = "4.4e12"; done = 1 } { print }' d/k/a.tsv > d/k/a.x && mv d/k/a.x d/k/a.tsv
refuses "repro with a modes table whose wave vector is not integers (n_1 = 4.4e12): the file and the row" "d/k/a.tsv', row 1: a wave vector n" "$repro" modes --dir d --out r.tsv

#!/bin/sh
# test-repro-measured.sh -- repro measured (chapter 7, Section @sec:rep-measured)
# on the quick tier's Fig. 1 runs: the columns it promises, and the refusals
# it promises (a cutoff beyond a box's isotropic range, a folder mixing
# gases, a box without its structure factors), each one line and exit 2,
# leaving no output.  Binaries: $WB_BIN; data: the quick tier beside them
# (build/san/data/quick under SAN=1), else data/quick.  TAP, seconds.
set -u
. tests/lib.sh
R=$WB_BIN/repro
D=$(dirname "$WB_BIN")/data/quick/ed/fig1
[ -d "$D" ] || D=data/quick/ed/fig1
wb_tmpdir
$R measured --dir "$D" --kc 6.283185307179586 --out "$tmp/m.tsv" 2> "$tmp/err"
check $? "repro measured --kc 2 pi on $D"
cols=" $(sed -n 's/^# columns: //p' "$tmp/m.tsv" | sed 's/ \[[^]]*\]//g' | tr '\t' ' ') "
bad=""
for c in L1 L2 ed ed_err kinetic kinetic_err pressure pressure_err convective convective_err; do
  case "$cols" in *" $c "*) ;; *) bad="$bad $c" ;; esac
done
test -z "$bad" && test "$(grep -vc '^#' "$tmp/m.tsv")" -gt 0
check $? "one row per rectangle, with the promised columns (missing:${bad:- none})"
refused() { # refused WHAT PATTERN COMMAND...: exit 2, one line on stderr naming PATTERN, no --out
  what=$1 pat=$2; shift 2
  "$@" > /dev/null 2> "$tmp/err"; rc=$?
  test $rc -eq 2 && test "$(wc -l < "$tmp/err")" -eq 1 && grep -q -- "$pat" "$tmp/err" && test ! -e "$tmp/x.tsv"
  check $? "$what refused (exit $rc: $(head -c 300 "$tmp/err"))"
}
refused "a cutoff above the 6 x 1 box's isotropic range" "a0.85_6x1" "$R" measured --dir "$D" --kc 9 --out "$tmp/x.tsv"
mkdir -p "$tmp/mixed/k" "$tmp/bare"
cp "$D/a0.85_2x1.tsv" "$D/a0.85_3x1.tsv" "$tmp/mixed/" && cp "$D/k/a0.85_2x1.tsv" "$D/k/a0.85_3x1.tsv" "$tmp/mixed/k/"
sed -i 's/^alpha	.*/alpha	0.7/' "$tmp/mixed/a0.85_3x1.tsv"
refused "a folder with two gases" "a0.85_3x1.tsv" "$R" measured --dir "$tmp/mixed" --kc 2 --out "$tmp/x.tsv"
cp "$D/a0.85_2x1.tsv" "$tmp/bare/"
refused "a box without structure factors" "a0.85_2x1.tsv" "$R" measured --dir "$tmp/bare" --kc 2 --out "$tmp/x.tsv"

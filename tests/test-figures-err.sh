#!/bin/sh
# test-figures-err.sh -- TAP lines: make figures ERR=E (chapter 7, Section
# @sec:rep-cost), the figures of Figs. 1 and 2, the second alpha and the 3D
# boxes run to a target error, on a small tier of its own (a few boxes, short
# runs: DATA, FIG and STAMPS in a temporary folder, as tests/test-slurm.sh
# does).  Asserted:
#   - the plan's price is printed before the first run to the target;
#   - each merged summary says its target in its header; where a box has one
#     realization (Fig. 2, the 3D boxes) its error is at most E exactly as
#     ed --target-error promises, or the summary says the budget ran out;
#   - the figure data state the error of their points, the target and the
#     largest error achieved, equal to an awk recomputation from the
#     summaries (Fig. 2: f1_err; Fig. 1: (f1 - f2)/2 of the rectangles);
#   - without ERR afterwards nothing runs again and no command stamp of the
#     tier changes;
#   - ed merge of realizations run to a target keeps the target (two do not
#     merge) and the worst target_stop, and says both in a comment line;
#   - ERR=0, ERR=-1, ERR=abc: one line naming ERR, its value and the valid
#     range, exit 2;
#   - the quick tier's own figure data (when made) state the error of their
#     points, equal to the same recomputation from its summaries: Figs. 1 and
#     2, the 3D boxes, the split ((f1 - f2)/2 of the d = 2 rectangles L1 x 1
#     with the kinetic part), the validity map (its rectangles), the cost figure (f1_err
#     of every realization of Fig. 1); and the titles of the split, validity,
#     cost, density, structure-factor and measured-model figures state it.
# About half a minute.  Support code: explains no physics.
set -u
# shellcheck source=SCRIPTDIR/lib.sh
. "$(dirname "$0")/lib.sh"
unset MAKEFLAGS MFLAGS MAKELEVEL MAKEOVERRIDES
san=0; case $WB_BIN in build/san/*) san=1 ;; esac
wb_tmpdir
E=0.01
# a small tier: Fig. 1 and the second alpha at L2 = 1 with one rectangle, Fig. 2 at L = 1, the cube
tv="QUALITY=quick SAN=$san DATA=$tmp/data FIG=$tmp/fig STAMPS=$tmp/stamps REP_FIG1_L2=1 REP_FIG1_L1_quick=2 REP_FIG1_BEYOND=
  REP_ALPHA2_L1=2 REP_FIG2_L_quick=1 REP_3D_L3_quick=1 REP_C_quick=600 REP_T_quick=50"
d=$tmp/data/err$E
goals="$d/repro_fig1.tsv $d/repro_fig2.tsv $d/repro_box3d.tsv $d/repro_alpha2.tsv"
e1=$tmp/data/ed
plain="$e1/fig1/a0.85_1x1.tsv $e1/fig1/a0.85_2x1.tsv $e1/alpha2/a0.7_1x1.tsv $e1/alpha2/a0.7_2x1.tsv $e1/box3d/a0.85_1x1x1.tsv
  $e1/fig2/a1_1x1.tsv $e1/fig2/a1_2x1.tsv $e1/fig2/a0.85_1x1.tsv $e1/fig2/a0.85_2x1.tsv"

# shellcheck disable=SC2086 # tv is a list of make variables
make --no-print-directory $tv $plain > "$tmp/plain.log" 2>&1
check $? "the small tier, made without ERR: $(tail -n 1 "$tmp/plain.log")"
cp -a "$tmp/stamps" "$tmp/stamps.before"
# shellcheck disable=SC2086
make --no-print-directory $tv ERR=$E $goals > "$tmp/err.log" 2>&1
check $? "make ERR=$E of its figures' data: $(tail -n 1 "$tmp/err.log" | head -c 300)"
price=$(grep -n "^make figures ERR=$E: [0-9]* boxes to an error $E, about .* CPU minutes" "$tmp/err.log" | cut -d: -f1)
first=$(grep -n -- "bin/ed .*--target-error" "$tmp/err.log" | head -n 1 | cut -d: -f1)
check $([ -n "$price" ] && [ -n "$first" ] && [ "$price" -lt "$first" ] && echo 0 || echo 1) \
  "the price comes first (line ${price:-none}, the first run at line ${first:-none}): $(sed -n "${price:-1}p" "$tmp/err.log")"
is "no run of the tier itself ran again" "$(grep -c "^build.*/bin/ed --d.*--out $tmp/data/ed/" "$tmp/err.log")" 0

# the merged summaries: the target in the header, the error achieved
val() { awk -F '\t' -v n="$1" '$1 == n { print $2 }' "$2"; }
for s in "$d"/ed/fig2/*.tsv "$d"/ed/box3d/*.tsv; do
  name=f1; case $s in */box3d/*) name=f3_minus_f12 ;; esac
  e=$(val ${name}_err "$s") stop=$(val target_stop "$s")
  grep -q "^# target error: $E (" "$s" && grep -q "^# target error: .* per realization (ed --target-error); achieved: ${name}_err " "$s"
  check $? "$(basename "$s"): the header says the target $E and the achieved error"
  # f3^(c) = (2/3) f3_minus_f12, whose target on one realization is 1.5 E
  awk -v e="$e" -v stop="$stop" -v E="$E" -v n="$name" 'BEGIN { if (n != "f1") e = e * 2 / 3; exit !(stop > 0 || (stop == 0 && e > 0 && e <= E)) }'
  check $? "$(basename "$s"): its error $e is at most $E (of ${name} x $( [ $name = f1 ] && echo 1 || echo 2/3)) or a budget ran out (target_stop $stop)"
done
for s in "$d"/ed/fig1/*.tsv; do
  grep -q "^# target error: $E (f1^(c) = (f1 - f2)/2, merged over 2 realizations" "$s"
  check $? "$(basename "$s") (two realizations): the header says the target $E on f1^(c)"
done

# the figure data state the error of their points: recomputed from the summaries
range() { # FILE... with a line name and scale: the least and largest scale x name
  n=$1 k=$2; shift 2
  awk -F '\t' -v n="$n" -v k="$k" '$1 == n { v = k * $2; if (c++ == 0 || v < lo) lo = v; if (c == 1 || v > hi) hi = v }
    END { if (c) printf "%.17g %.17g %d\n", lo, hi, c }' "$@"
}
stated() { # FILE QUANTITY-PATTERN [UNIT]: the LO HI N of its "# error of Q per UNIT" line (UNIT: box)
  sed -n "s/^# error of $2 per ${3:-box}: \([^ ]*\) to \([^ ]*\) (\([0-9]*\) [a-z]*;.*/\1 \2 \3/p" "$1"
}
same3() { # "LO HI N" twice: equal to three digits
  echo "$1 $2" | awk '{ exit !(NF == 6 && $3 == $6 && ($1 - $4) ^ 2 <= (5e-3 * $4) ^ 2 && ($2 - $5) ^ 2 <= (5e-3 * $5) ^ 2) }'
}
rectangles() { for f in "$1"/*.tsv; do [ "$(val L1 "$f")" = "$(val L2 "$f")" ] || echo "$f"; done; }
statement() { # LABEL FIGURE-DATA QUANTITY-PATTERN "LO HI N" from the summaries [UNIT]
  got=$(stated "$2" "$3" "${5:-box}")
  same3 "$got" "$4"; check $? "$1 states the error of its points, $got, as its summaries say: $4"
}
split_boxes() { # SUMMARY...: the points of the split figure, d = 2 rectangles L1 x 1 with the kinetic part
  for f; do [ "$(val d "$f")" = 2 ] && [ -n "$(val f1_minus_f2_kin "$f")" ] && [ "$(val L2 "$f")" = 1 ] && [ "$(val L1 "$f")" != 1 ] && echo "$f"; done
}
statement "Fig. 2 (to a target)" "$d/repro_fig2.tsv" f1 "$(range f1_err 1 "$d"/ed/fig2/*.tsv)"
# shellcheck disable=SC2046
statement "Fig. 1 (to a target)" "$d/repro_fig1.tsv" 'f1^(c) = (f1 - f2)\/2' "$(range f1_minus_f2_err 0.5 $(rectangles "$d/ed/fig1"))"
hi=$(range f1_err 1 "$d"/ed/fig2/*.tsv | cut -d' ' -f2)
sed -n 's/^# target error: \([^ ]*\) (f1); achieved: \([^,]*\), the largest over \([0-9]*\) boxes.*/\1 \2 \3/p' "$d/repro_fig2.tsv" |
  awk -v E="$E" -v hi="$hi" '{ exit !($1 == E && ($2 - hi) ^ 2 <= (5e-3 * hi) ^ 2 && $3 == 4) }'
check $? "Fig. 2's data say the target $E and the largest error achieved, $hi: $(grep '^# target error' "$d/repro_fig2.tsv")"
grep -q "target error $E on f_1 (make figures ERR=$E): achieved" "$tmp/data/gp/err$E/repro_fig2.gp"
check $? "Fig. 2's title says it was made to the target $E"

# without ERR again: nothing runs, no stamp of the tier changes
# shellcheck disable=SC2086
make --no-print-directory $tv $plain > "$tmp/again.log" 2>&1
check $? "the small tier without ERR again"
is "nothing runs again" "$(grep -c 'bin/ed \|bin/repro ' "$tmp/again.log")" 0
diff -r -x "err$E" -x overrides -x stamped.mk "$tmp/stamps.before" "$tmp/stamps" > "$tmp/diff"
check $? "no command stamp of the tier changed: $(head -c 300 "$tmp/diff")"

# bad ERR: one line naming ERR, its value and the range, exit 2
for bad in 0 -1 abc; do
  # shellcheck disable=SC2086
  make --no-print-directory $tv ERR=$bad figures > "$tmp/out" 2> "$tmp/errs"; rc=$?
  if [ $rc = 2 ] && [ "$(wc -l < "$tmp/errs")" = 1 ] && grep -q "ERR=$bad is outside the valid range 0 < ERR <= 1000" "$tmp/errs"; then ok "ERR=$bad is refused: $(cat "$tmp/errs")"
  else nok "ERR=$bad: exit $rc, $(head -c 300 "$tmp/errs")"; fi
done

# ed merge of realizations run to a target: the target is a parameter (two
# targets do not merge), target_stop the worst of theirs (a mean would be 1)
ed=$WB_BIN/ed
run="--alpha 0.85 --L1 1 --L2 1 --transient 50 --quiet --target-error f1=0.005"
# shellcheck disable=SC2086
$ed $run --seed 1 --collisions-per-particle 400 --out "$tmp/t1.tsv" > /dev/null 2>&1
# shellcheck disable=SC2086
$ed $run --seed 2 --collisions-per-particle 100000 --out "$tmp/t2.tsv" > /dev/null 2>&1
# shellcheck disable=SC2086
$ed ${run%=0.005}=0.006 --seed 3 --collisions-per-particle 100000 --out "$tmp/t3.tsv" > /dev/null 2>&1
is "a realization stopped by its ceiling, one that met the target" "$(val target_stop "$tmp/t1.tsv") $(val target_stop "$tmp/t2.tsv")" "2 0"
$ed merge "$tmp/t1.tsv" "$tmp/t2.tsv" > "$tmp/t12.tsv"
is "their merge keeps the worst target_stop" "$(val target_stop "$tmp/t12.tsv")" 2
is "... and their target_error" "$(val target_error "$tmp/t12.tsv")" 0.0050000000000000001
grep -q '^# target error: 0.005 per realization (ed --target-error); achieved: f1_err .* merged, the target met by 1 of 2 realizations$' "$tmp/t12.tsv"
check $? "... and says it above the summary: $(grep '^#' "$tmp/t12.tsv")"
$ed merge "$tmp/t1.tsv" "$tmp/t3.tsv" > "$tmp/out" 2> "$tmp/errs"; rc=$?
check $([ $rc = 2 ] && [ ! -s "$tmp/out" ] && grep -q 'differ in target_error' "$tmp/errs" && echo 0 || echo 1) "realizations of two targets do not merge: $(cat "$tmp/errs")"

# the quick tier's own figures, when made: the same statement, from its summaries
q=data/quick
if [ -f $q/repro_fig2.tsv ] && [ -f $q/repro_fig1.tsv ] && [ -f $q/repro_box3d.tsv ]; then
  statement "the quick Fig. 2" $q/repro_fig2.tsv f1 "$(range f1_err 1 $q/ed/fig2/*.tsv)"
  # shellcheck disable=SC2046
  statement "the quick Fig. 1" $q/repro_fig1.tsv 'f1^(c) = (f1 - f2)\/2' "$(range f1_minus_f2_err 0.5 $(rectangles $q/ed/fig1))"
  statement "the quick 3D boxes" $q/repro_box3d.tsv 'f3^(c) = (2\/3)(f3 - (f1 + f2)\/2)' "$(range f3_minus_f12_err 0.6666666666666666 $q/ed/box3d/*.tsv)"
  grep -q "error of f_1 per box .* to .*; make plan ERR=E prices a smaller one" $q/gp/repro_fig2.gp
  check $? "the quick Fig. 2's title states the error of its points"
else
  skip "the quick tier's figures are not made here (make figures)"
fi
# the other figures of simulated points: the split, the validity map, the cost (every realization's sigma(f1))
if [ -f $q/repro_split.tsv ] && [ -f $q/repro_validity.tsv ] && [ -f $q/repro_cost.tsv ]; then
  # shellcheck disable=SC2046
  statement "the quick split" $q/repro_split.tsv 'f1^(c) = (f1 - f2)\/2' "$(range f1_minus_f2_err 0.5 $(split_boxes $q/ed/fig1/*.tsv $q/ed/alpha2/*.tsv $q/ed/modes/*.tsv))"
  # shellcheck disable=SC2046
  statement "the quick validity map" $q/repro_validity.tsv 'f1^(c) = (f1 - f2)\/2' "$(range f1_minus_f2_err 0.5 $(for a in $q/ed/valid/a*; do rectangles "$a"; done))"
  statement "the quick cost figure" $q/repro_cost.tsv f1 "$(range f1_err 1 $q/ed/fig1/runs/*.tsv)" run
  for g in split validity cost density modes measured; do
    grep -q "error of .* per [a-z]* [0-9.e-]* to [0-9.e-]*" $q/gp/repro_$g.gp
    check $? "the quick figure repro_$g states the error of its points in its title: $(grep -o 'error of [^"]*' $q/gp/repro_$g.gp | head -n 1)"
  done
else
  skip "the quick tier's figures are not made here (make figures)"
fi
echo "1..$t"

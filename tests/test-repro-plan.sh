#!/bin/sh
# test-repro-plan.sh -- TAP lines: repro plan --tier T --target-error E
# (chapter 7, Section @sec:rep-cost) against hand-computed prices.  Two
# realizations of one 2 x 1 box, N = 80, C = 1000 measured and T = 100
# transient collisions per particle, f1_minus_f2_err 0.02 (f1^(c) error
# 0.01), 11 CPU s each: A^2 = 0.01^2 x 1000 = 0.1, tau = 11 / 1100 = 0.01 s
# per collision per particle; the error now sqrt(0.1 / 2000) = 0.007071;
# for E = 1e-3, C_E = 0.1 / (2 x 1e-6) = 50000 and t_E = 2 x 50100 x 0.01
# = 1002 s = 16.7 CPU minutes; for E = 0.5, C_E is the first check of ed
# --target-error (128 x the Enskog collision frequency), not 0.2.  The
# committed paper tier: the CPU minutes now add up to rep.cost.cpu_minutes.total.
# Bad input: one line, exit 2.  Support code: explains no physics.
. "$(dirname "$0")/lib.sh"
repro=$WB_BIN/repro
wb_tmpdir
mkdir -p "$tmp/ed/fig1/runs"
for s in 1 2; do
  printf 'd\t2\nalpha\t0.85\nN\t80\ndensity\t0.025\nL1\t2\nL2\t1\ncollisions\t44000\ncollisions_measured\t40000\ncollisions_per_particle\t1000\nf1_minus_f2\t-0.01\nf1_minus_f2_err\t0.02\ncpu_seconds\t11\n' \
    > "$tmp/ed/fig1/runs/a0.85_2x1_s$s.tsv"
done
col() { awk -F '\t' -v b="$1" -v c="$2" '$2 == b { print $c }'; }
near() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a - b <= 1e-3 * b && b - a <= 1e-3 * b) }'; }
$repro plan --tier quick --ed "$tmp/ed" --target-error 1e-3 > "$tmp/plan" 2> "$tmp/err"
check $? "repro plan prices a folder of two realizations: $(cat "$tmp/err")"
is "the box has 2 realizations" "$(col a0.85_2x1 4 < "$tmp/plan")" 2
near "$(col a0.85_2x1 6 < "$tmp/plan")" 0.007071; check $? "the error now is sqrt(A^2 / (R C)) = 0.007071 ($(col a0.85_2x1 6 < "$tmp/plan"))"
near "$(col a0.85_2x1 7 < "$tmp/plan")" 0.36667; check $? "the CPU now is 22 s = 0.3667 min ($(col a0.85_2x1 7 < "$tmp/plan"))"
is "C_E = A^2 / (R E^2) = 50000" "$(col a0.85_2x1 8 < "$tmp/plan")" 50000
near "$(col a0.85_2x1 9 < "$tmp/plan")" 16.7; check $? "t_E = R (C_E + T) tau = 16.7 CPU minutes ($(col a0.85_2x1 9 < "$tmp/plan"))"
$repro plan --tier quick --ed "$tmp/ed" --target-error 0.5 > "$tmp/plan2"
first=$(col a0.85_2x1 8 < "$tmp/plan2")
awk -v c="$first" 'BEGIN { exit !(c > 200 && c < 1000) }'
check $? "a loose target is priced at the first check of ed --target-error ($first collisions per particle), not at 0.2"

# the committed paper tier: every figure's boxes, and the CPU they cost
if [ -d data/paper/ed/fig1/runs ]; then
  $repro plan --tier paper --target-error 5e-4 > "$tmp/paper"
  for g in fig1 fig2 alpha2 modes box3d; do
    grep -q "^$g	" "$tmp/paper"; check $? "the paper plan prices the $g boxes"
  done
  now=$(awk -F '\t' '$1 == "total" { print $7 }' "$tmp/paper")
  ref=$(awk -F '\t' '$1 == "rep.cost.cpu_minutes.total" { print $4 }' data/paper/checks/repro.tsv)
  near "$now" "$ref"; check $? "its CPU minutes now ($now) are the paper tier's rep.cost.cpu_minutes.total ($ref)"
else
  skip "no committed paper tier here"
fi

# bad input: one line naming the option, exit 2, nothing on stdout
refused() {
  label=$1 pat=$2; shift 2
  $repro plan "$@" > "$tmp/out" 2> "$tmp/err"; rc=$?
  if [ $rc = 2 ] && [ ! -s "$tmp/out" ] && [ "$(wc -l < "$tmp/err")" = 1 ] && grep -q -- "$pat" "$tmp/err"; then ok "$label is refused: $(cat "$tmp/err")"
  else nok "$label: exit $rc, stderr $(head -c 300 "$tmp/err")"; fi
}
refused "E = 0" "--target-error: 0 is outside" --tier quick --ed "$tmp/ed" --target-error 0
refused "E < 0" "--target-error: -1 is outside" --tier quick --ed "$tmp/ed" --target-error -1
refused "no E" "--target-error: is required" --tier quick --ed "$tmp/ed"
refused "an unknown tier" "--tier:" --tier huge --target-error 1e-3
refused "a folder without runs" "--ed: no realizations under" --tier quick --ed "$tmp/nothing" --target-error 1e-3
echo "1..$t"

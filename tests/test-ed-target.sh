#!/bin/bash
# test-ed-target.sh -- TAP lines: ed --target-error NAME=E [--max-cpu S]
# (Section @sec:ed-blocks, running to a target error).  A target met exits 0
# with target_stop 0 and an error at most E; a budget spent first (the CPU
# or the --collisions-per-particle ceiling) exits 3 with target_stop 1 or 2,
# the summary still written; the one line on stderr says which.  Bad input
# (a NAME the run does not estimate, E <= 0, a budget too small for the first
# check) is one line naming the option, exit 2, nothing on stdout.  A target
# run interrupted (SIGINT) resumes into the uninterrupted run's summary, and
# a resume with another target is refused.  A run without a target prints
# no target lines.  Binaries: $WB_BIN (else build/bin).  About ten CPU
# seconds.  Support code: explains no physics.
set -u
# shellcheck source=SCRIPTDIR/lib.sh
. "$(dirname "$0")/lib.sh"
ed=$WB_BIN/ed
wb_tmpdir
box="--alpha 0.85 --L1 2 --L2 1 --seed 3 --quiet"
val() { awk -F '\t' -v n="$1" '$1 == n { print $2 }' "$2"; }

# the target met
# shellcheck disable=SC2086
$ed $box --target-error f1_minus_f2=5e-3 > "$tmp/met" 2> "$tmp/met.err"; rc=$?
is "a target met exits 0" "$rc" 0
is "its summary says target_stop 0" "$(val target_stop "$tmp/met")" 0
awk -v e="$(val f1_minus_f2_err "$tmp/met")" -v p="$(val plateau "$tmp/met")" 'BEGIN { exit !(e > 0 && e <= 5e-3) }'
check $? "its f1_minus_f2_err $(val f1_minus_f2_err "$tmp/met") is at most 5e-3"
[ "$(wc -l < "$tmp/met.err")" = 1 ] && grep -q "met: f1_minus_f2_err" "$tmp/met.err"
check $? "one line on stderr says the target was met: $(cat "$tmp/met.err")"

# the ceiling and the CPU budget
# shellcheck disable=SC2086
$ed $box --target-error f1_minus_f2=1e-4 --collisions-per-particle 1000 > "$tmp/ceil" 2> "$tmp/ceil.err"; rc=$?
is "the ceiling reached first exits 3" "$rc" 3
is "its summary says target_stop 2" "$(val target_stop "$tmp/ceil")" 2
is "it measured the ceiling's collisions per particle" "$(val collisions_per_particle "$tmp/ceil")" 1000
grep -q -- "--collisions-per-particle 1000 ran out" "$tmp/ceil.err"
check $? "stderr names the ceiling: $(cat "$tmp/ceil.err")"
# shellcheck disable=SC2086
$ed $box --target-error f1_minus_f2=1e-5 --max-cpu 0.3 > "$tmp/cpu" 2> "$tmp/cpu.err"; rc=$?
is "the CPU budget spent first exits 3" "$rc" 3
is "its summary says target_stop 1" "$(val target_stop "$tmp/cpu")" 1
awk -v c="$(val cpu_seconds "$tmp/cpu")" 'BEGIN { exit !(c >= 0.3 && c < 30) }'
check $? "it stopped at the first check after 0.3 CPU s ($(val cpu_seconds "$tmp/cpu") s)"
grep -q -- "--max-cpu 0.3 ran out" "$tmp/cpu.err"
check $? "stderr names the CPU budget: $(cat "$tmp/cpu.err")"

# a run without a target is the run it was
# shellcheck disable=SC2086
$ed $box --collisions-per-particle 500 > "$tmp/plain"
grep -q '^target_' "$tmp/plain"
check $((!$?)) "a run without --target-error prints no target lines"

# bad input: one line naming the option, exit 2, no stdout
refused() {
  local label=$1 pat=$2 rc
  shift 2
  # shellcheck disable=SC2086
  $ed $box "$@" > "$tmp/out" 2> "$tmp/err"; rc=$?
  if [ $rc = 2 ] && [ ! -s "$tmp/out" ] && [ "$(wc -l < "$tmp/err")" = 1 ] && grep -q -- "$pat" "$tmp/err"; then
    ok "$label is refused: $(cat "$tmp/err")"
  else
    nok "$label: exit $rc, stdout $(wc -c < "$tmp/out") bytes, stderr: $(head -c 300 "$tmp/err")"
  fi
}
refused "an unknown NAME" "--target-error: 'bogus' is not an estimate of this run (one of: f1, " --target-error bogus=1e-3
refused "f3 in two dimensions" "'f3' is not an estimate" --target-error f3=1e-3
refused "a structure factor without --modes" "with --modes also modes_rho_rho" --target-error modes_rho_rho=1e-3
refused "E = 0" "--target-error: f1: E = '0' is outside (0, inf)" --target-error f1=0
refused "E < 0" "is outside (0, inf)" --target-error f1=-1e-3
refused "E not a number" "is outside (0, inf)" --target-error f1=abc
refused "no E" "is not NAME=E" --target-error f1
refused "a ceiling below the first check" "--collisions-per-particle: 100 is below 331, the first check of --target-error" --target-error f1=1e-3 --collisions-per-particle 100
refused "a CPU budget that cannot reach the first check" "--max-cpu: 1e-06 s cannot reach the first check" --target-error f1=1e-3 --max-cpu 1e-6
refused "--max-cpu without a target" "--max-cpu: 2 has no effect without --target-error" --max-cpu 2
refused "a cooling run without a ceiling" "a cooling run needs --collisions-per-particle" --target-error f1=1e-3 --representation cooling

# interrupted and resumed: the summary of the uninterrupted run
run="$box --target-error f1_minus_f2=1.5e-3"
# shellcheck disable=SC2086
$ed $run > "$tmp/full" 2> /dev/null
# shellcheck disable=SC2086
$ed $run --checkpoint "$tmp/ck" --every 0.05 > /dev/null 2> "$tmp/int.err" &
pid=$!
sleep 0.5
kill -INT $pid 2> /dev/null
wait $pid; rc=$?
if [ $rc = 130 ]; then
  ok "SIGINT stops the target run with a checkpoint (exit 130)"
  $ed --resume "$tmp/ck" > "$tmp/res" 2> "$tmp/res.err"; rc=$?
  is "the resumed target run exits 0" "$rc" 0
  [ "$(values "$tmp/full")" = "$(values "$tmp/res")" ]
  check $? "the resumed target run prints the uninterrupted run's summary (but the machine's lines)"
  $ed --resume "$tmp/ck" --target-error f1=1e-3 > "$tmp/out" 2> "$tmp/err"; rc=$?
  [ $rc = 2 ] && [ ! -s "$tmp/out" ] && grep -q -- "--target-error: f1=1e-3 differs from the target of the run saved" "$tmp/err"
  check $? "a resume with another target is refused: $(cat "$tmp/err")"
  $ed --resume "$tmp/ck" --target-error f1_minus_f2=1.5e-3 > "$tmp/res2" 2> /dev/null
  [ "$(values "$tmp/full")" = "$(values "$tmp/res2")" ]
  check $? "a resume that repeats the target is accepted"
else
  skip "the run ended (exit $rc) before the signal: no interrupted run to resume on this machine"
fi
echo "1..$t"

#!/bin/bash
# test-signals.sh -- TAP lines: SIGINT and SIGTERM sent to a running ed
# (issue 21, README "Data safety").  With --checkpoint: the run writes a
# final checkpoint at its next synchronisation, prints one line with the
# command that resumes it, exits 130 (143), writes no --out; that command
# finishes the run with the summary the uninterrupted run prints.  Without
# --checkpoint: exit at once with 130 (143), no --out file, no temporary.
# Binaries: $WB_BIN (else build/bin).  About 15 s.  Support code.
set -u
# shellcheck source=SCRIPTDIR/lib.sh
. "$(dirname "$0")/lib.sh"
ed=$WB_BIN/ed
wb_tmpdir
ms() { echo $(( $(date +%s%N) / 1000000 )); }

# A run of a few seconds (N = 20 disks... no: L1 = 4, L2 = 2 at n = 0.025).
run="--d 2 --alpha 0.85 --density 0.025 --L1 4 --L2 2 --collisions-per-particle 12000 --transient 10 --seed 7 --quiet"
t0=$(ms)
# shellcheck disable=SC2086
$ed $run > "$tmp/full.txt" 2>/dev/null
t_full=$(( $(ms) - t0 ))
echo "# the uninterrupted run took $t_full ms"
half=$(awk -v t="$t_full" 'BEGIN { s = t / 3000.0; if (s < 0.3) s = 0.3; printf "%.2f", s }')

# start_and_signal SIG OPTIONS...: start ed in the background, send SIG after
# a third of the uninterrupted run's time; sets rc, elapsed (ms from signal to exit)
start_and_signal() {
  local sig=$1
  shift
  # shellcheck disable=SC2086
  $ed $run "$@" > "$tmp/out" 2> "$tmp/err" &
  local pid=$!
  sleep "$half"
  local t1
  t1=$(ms)
  kill -s "$sig" "$pid"
  wait "$pid"
  rc=$?
  elapsed=$(( $(ms) - t1 ))
}
no_temporaries() { ! ls "$tmp"/*.tmp* >/dev/null 2>&1; }

mkdir -p "$tmp/a dir"
ck="$tmp/a dir/state"
start_and_signal INT --checkpoint "$ck" --out "$tmp/summary.tsv"
check $([ $rc = 130 ] && echo 0 || echo 1) "SIGINT with --checkpoint: exit status 130 (got $rc)"
check $([ "$(wc -l < "$tmp/err")" = 1 ] && grep -q "interrupted by SIGINT; the run is saved in .*resume it with: " "$tmp/err" && echo 0 || echo 1) \
  "one line says where the run is saved and how to resume it: $(head -c 400 "$tmp/err")"
check $([ ! -e "$tmp/summary.tsv" ] && [ ! -s "$tmp/out" ] && no_temporaries && ! ls "$tmp/a dir"/*.tmp* >/dev/null 2>&1 && echo 0 || echo 1) \
  "the interrupted run wrote no --out, no summary on stdout, no temporary"
cmd=$(sed -n 's/.*resume it with: //p' "$tmp/err")
eval "$cmd" > "$tmp/resumed.txt" 2> "$tmp/err2"
rc=$?
check $([ $rc = 0 ] && [ "$(values "$tmp/full.txt")" = "$(values "$tmp/resumed.txt")" ] && echo 0 || echo 1) \
  "the printed command finishes the run with the uninterrupted run's summary (rc $rc) $(head -c 200 "$tmp/err2")"
check $([ -s "$tmp/summary.tsv" ] && [ "$(values "$tmp/full.txt")" = "$(values "$tmp/summary.tsv")" ] && echo 0 || echo 1) \
  "... and writes the --out the interrupted run was asked for"

rm -f "$ck"
start_and_signal TERM --checkpoint "$ck"
check $([ $rc = 143 ] && grep -q "interrupted by SIGTERM; the run is saved in" "$tmp/err" && echo 0 || echo 1) "SIGTERM with --checkpoint: exit 143 and the resume line (got $rc: $(head -c 200 "$tmp/err"))"
$ed --resume "$ck" --seed 8 > /dev/null 2> "$tmp/err3"
check $([ $? = 2 ] && grep -q -- "--seed: 8 differs from 7" "$tmp/err3" && echo 0 || echo 1) "... its checkpoint verifies (the saved options are read: another --seed is refused)"

start_and_signal INT --out "$tmp/plain.tsv"
check $([ $rc = 130 ] && [ $elapsed -lt 1500 ] && echo 0 || echo 1) "SIGINT without --checkpoint: exit 130 at once (got $rc after $elapsed ms)"
check $([ ! -e "$tmp/plain.tsv" ] && [ ! -s "$tmp/out" ] && no_temporaries && echo 0 || echo 1) "... no --out file, no summary, no temporary"
start_and_signal TERM --out "$tmp/plain.tsv"
check $([ $rc = 143 ] && [ $elapsed -lt 1500 ] && [ ! -e "$tmp/plain.tsv" ] && no_temporaries && echo 0 || echo 1) "SIGTERM without --checkpoint: exit 143 at once, nothing written (got $rc after $elapsed ms)"

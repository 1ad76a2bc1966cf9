#!/bin/bash
# test-resume-modes.sh -- TAP lines: a run with --modes (the structure
# factors of Section @sec:ed-modes) interrupted by SIGINT resumes into the
# uninterrupted run (issue 29, item 1; README "Data safety").  The
# checkpoint of such a run holds the structure-factor blocks after the
# samples; the load once forgot them in its size check and refused every
# such checkpoint as "truncated or damaged", and the printed resume command
# dropped --modes.  For two --modes-nmax and interrupts in the transient and
# in the measurement (and an interrupted resume, interrupted again): the
# printed command is run as printed, and its summary and --modes file must
# be the uninterrupted run's, bit for bit (every summary line but the four
# that time the machine; every row of the modes file and its box and seed
# notes).  Binaries: $WB_BIN (else build/bin).  About 20 s.  Support code.
set -u
# shellcheck source=SCRIPTDIR/lib.sh
. "$(dirname "$0")/lib.sh"
ed=$WB_BIN/ed
wb_tmpdir
ms() { echo $(( $(date +%s%N) / 1000000 )); }
# the physics of a --modes file: its rows and its box and seed notes
physics() { grep -v '^#' "$1"; grep -E '^# (box|seed):' "$1"; }

run="--d 2 --alpha 0.85 --density 0.025 --L1 4 --L2 2 --collisions-per-particle 8000 --transient 400 --seed 11 --quiet"
for nmax in 2 4; do
  t0=$(ms)
  # shellcheck disable=SC2086
  $ed $run --modes-nmax $nmax --modes "$tmp/full-modes.tsv" --out "$tmp/full-out.tsv" > "$tmp/full.txt" 2> /dev/null \
    || { nok "the uninterrupted run with --modes-nmax $nmax failed"; continue; }
  t_full=$(( $(ms) - t0 ))
  echo "# --modes-nmax $nmax: the uninterrupted run took $t_full ms"
  # at 5 % of the run (in the transient of 400 collisions per particle) and at 40 % (measuring)
  for frac in 0.05 0.4; do
    wait_s=$(awk -v t="$t_full" -v f="$frac" 'BEGIN { printf "%.3f", t * f / 1000.0 }')
    rm -f "$tmp/ck" "$tmp/modes.tsv" "$tmp/out.tsv"
    # shellcheck disable=SC2086
    $ed $run --modes-nmax $nmax --modes "$tmp/modes.tsv" --out "$tmp/out.tsv" --checkpoint "$tmp/ck" > /dev/null 2> "$tmp/err" &
    pid=$!
    sleep "$wait_s"
    kill -INT $pid
    wait $pid
    rc=$?
    cmd=$(sed -n 's/.*resume it with: //p' "$tmp/err")
    check $([ $rc = 130 ] && [ -n "$cmd" ] && echo 0 || echo 1) "nmax $nmax, SIGINT at $frac of the run: exit 130 and a resume command (got $rc: $(head -c 300 "$tmp/err"))"
    case " $cmd " in *" --modes $tmp/modes.tsv "*) ok "... the resume command keeps --modes" ;; *) nok "... the resume command drops --modes: $cmd" ;; esac
    eval "$cmd" > "$tmp/resumed.txt" 2> "$tmp/err2"
    rc=$?
    check $([ $rc = 0 ] && [ "$(values "$tmp/full.txt")" = "$(values "$tmp/resumed.txt")" ] && echo 0 || echo 1) \
      "... the printed command resumes into the uninterrupted summary (rc $rc; $(head -c 300 "$tmp/err2"))"
    check $([ -s "$tmp/modes.tsv" ] && [ "$(physics "$tmp/full-modes.tsv")" = "$(physics "$tmp/modes.tsv")" ] && echo 0 || echo 1) \
      "... and writes the uninterrupted run's --modes file, rows and box bit for bit"
    check $([ -s "$tmp/out.tsv" ] && [ "$(values "$tmp/full-out.tsv")" = "$(values "$tmp/out.tsv")" ] && echo 0 || echo 1) \
      "... and its --out"
  done
done

# A resumed run interrupted again resumes again (the second checkpoint holds the blocks too).
rm -f "$tmp/ck" "$tmp/modes.tsv" "$tmp/out.tsv"
# shellcheck disable=SC2086
$ed $run --modes "$tmp/full-modes.tsv" > "$tmp/full.txt" 2> /dev/null
t0=$(ms); $ed $run --modes "$tmp/x.tsv" > /dev/null 2>&1; t_full=$(( $(ms) - t0 ))
wait_s=$(awk -v t="$t_full" 'BEGIN { printf "%.3f", t * 0.3 / 1000.0 }')
# shellcheck disable=SC2086
$ed $run --modes "$tmp/modes.tsv" --checkpoint "$tmp/ck" > /dev/null 2> "$tmp/err" &
pid=$!; sleep "$wait_s"; kill -INT $pid; wait $pid
cmd=$(sed -n 's/.*resume it with: //p' "$tmp/err")
eval "$cmd > /dev/null 2> \"\$tmp/err\" &"   # (eval ... &: $! is ed, not a subshell)
pid=$!; sleep "$(awk -v t="$t_full" 'BEGIN { printf "%.3f", t * 0.08 / 1000.0 }')"; kill -INT $pid; wait $pid; rc=$?
cmd2=$(sed -n 's/.*resume it with: //p' "$tmp/err")
check $([ $rc = 130 ] && [ "$cmd2" = "$cmd" ] && echo 0 || echo 1) "the resumed run interrupted again prints the same resume command (rc $rc: $(head -c 300 "$tmp/err"))"
eval "$cmd2" > "$tmp/resumed.txt" 2> "$tmp/err2"
rc=$?
check $([ $rc = 0 ] && [ "$(values "$tmp/full.txt")" = "$(values "$tmp/resumed.txt")" ] && [ "$(physics "$tmp/full-modes.tsv")" = "$(physics "$tmp/modes.tsv")" ] && echo 0 || echo 1) \
  "... and the twice-interrupted run ends in the uninterrupted summary and --modes file (rc $rc; $(head -c 300 "$tmp/err2"))"

# A correct envelope (crc32 right) around the state of a --modes run with its
# last count of the store cut off, or 8 bytes added, is refused by the state's
# size check (the checkpoint the last interruption left; the crc32 of gzip's
# trailer is zlib's, as in test-checkpoint.sh).
crc() { gzip -c | tail -c 8 | head -c 4 | od -An -tx4 | tr -d ' \n'; }
head1=$(head -n 1 "$tmp/ck")
tail -n +2 "$tmp/ck" | head -c -15 > "$tmp/payload"
for cut in short long; do
  if [ $cut = short ]; then head -c -8 "$tmp/payload" > "$tmp/p2"; else { cat "$tmp/payload"; head -c 8 /dev/zero; } > "$tmp/p2"; fi
  h=$(echo "$head1" | sed "s/bytes=[0-9]*/bytes=$(stat -c %s "$tmp/p2")/")
  c=$({ printf '%s\n' "$h"; cat "$tmp/p2"; } | crc)
  { printf '%s\n' "$h"; cat "$tmp/p2"; printf 'crc32=%s\n' "$c"; } > "$tmp/forged"
  $ed --resume "$tmp/forged" > /dev/null 2> "$tmp/err"
  check $([ $? = 2 ] && grep -q "truncated or damaged" "$tmp/err" && echo 0 || echo 1) "a --modes state 8 bytes too $cut in a correct envelope is refused: $(cat "$tmp/err")"
done

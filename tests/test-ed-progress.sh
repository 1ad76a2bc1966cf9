#!/bin/sh
# test-ed-progress.sh -- TAP lines: ed's progress lines (chapter 6, Section
# @sec:ed-program) appear on stderr when it is a terminal -- with the phase, the
# percentage, the rate and the time left -- and never with --quiet or when
# stderr is a file.  The terminal is a pseudo-terminal made by script(1).
# Binaries: $WB_BIN (make check sets it), else build/bin.  About a second.
# Support code: explains no physics.
set -u
# shellcheck source=SCRIPTDIR/lib.sh
. "$(dirname "$0")/lib.sh"
ed=$WB_BIN/ed
wb_tmpdir
run="$ed --d 2 --alpha 0.85 --density 0.025 --L1 3 --L2 3 --collisions-per-particle 1500 --transient 1500 --progress 0.05"

if ! script -qec true /dev/null > /dev/null 2>&1; then    # a chroot without /dev/pts, say
  for k in 1 2 3 4; do skip "no pseudo-terminal can be made here (script: failed)"; done
else

script -qec "$run > $tmp/out.tsv" /dev/null > "$tmp/tty.txt" 2>&1
grep -q 'ed: measurement .*% (.* of .* collisions), .* collisions/s, .* s left' "$tmp/tty.txt"
check $? "progress lines on a terminal: phase, percentage, rate, time left"
grep -q 'ed: transient' "$tmp/tty.txt"
check $? "the transient phase is reported too"
grep -q '^f1	' "$tmp/out.tsv" && ! grep -q 'ed:' "$tmp/out.tsv"
check $? "the summary on stdout is untouched by progress lines"

script -qec "$run --quiet > $tmp/out2.tsv" /dev/null > "$tmp/tty2.txt" 2>&1
! grep -q 'ed:' "$tmp/tty2.txt"
check $? "--quiet: no progress lines on a terminal"
fi

$run > /dev/null 2> "$tmp/err.txt"
[ ! -s "$tmp/err.txt" ]
check $? "stderr not a terminal: no progress lines"

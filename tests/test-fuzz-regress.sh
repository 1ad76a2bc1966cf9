#!/bin/bash
# test-fuzz-regress.sh -- TAP lines: every committed fuzz seed
# (tests/fuzz/corpus/TARGET/) and every input a fuzzer once crashed on
# (tests/fuzz/regress/TARGET/) replayed through its harness, built by gcc
# with the build's flags (make check SAN=1: under ASan and UBSan) against
# tests/fuzz/replay.c.  Programs: $WB_FUZZ (mk/fuzz.mk exports it), else
# the fuzz folder beside $WB_BIN.  Seconds.  Support code.
set -u
# shellcheck source=SCRIPTDIR/lib.sh
. "$(dirname "$0")/lib.sh"
dir=${WB_FUZZ:-$(dirname "$WB_BIN")/fuzz}
wb_tmpdir
for target in opts summary ckpt table repro; do
  prog=$dir/replay-$target
  if [ ! -x "$prog" ]; then nok "$target: $prog is not built (make check builds it)"; continue; fi
  dirs=""
  for d in tests/fuzz/corpus/$target tests/fuzz/regress/$target; do [ -d "$d" ] && dirs="$dirs $d"; done
  n=$(find $dirs -type f 2>/dev/null | wc -l)
  # shellcheck disable=SC2086
  if [ -n "$dirs" ] && "$prog" $dirs > /dev/null 2> "$tmp/err"; then
    ok "fuzz harness $target replays its $n seed and regression inputs without a crash or a sanitizer report"
  else
    nok "fuzz harness $target crashed on an input: $(grep -m1 -E 'ERROR|runtime error|Assertion|abort' "$tmp/err")"
  fi
done

#!/bin/sh
# test-template.sh -- TAP lines: the template chapter of CHAPTERS.md builds.
# In a scratch clone, templates/NN-template.md and .mk become chapter 99
# (chapters/99-template.*); make builds its program, its cmocka driver, its
# figure and its check table (those goals only: cheap), and the chapter lint
# and the check-table test pass on it.  Support code: explains no physics.
set -u
# shellcheck source=SCRIPTDIR/lib.sh
. "$(dirname "$0")/lib.sh"
scratch_clone --shared
cp templates/NN-template.md "$r/chapters/99-template.md"
cp templates/NN-template.mk "$r/chapters/99-template.mk"
rc=0
make -C "$r" -j2 --no-print-directory SAN=0 figures/quick/tpl_ratio.png data/quick/checks/template.tsv build/tests/test_tpl \
  > "$tmp/log" 2>&1 || rc=$?
check $rc "the template, as chapter 99, builds its program, test driver, figure and check table"
[ $rc = 0 ] || { sed 's/^/# /' "$tmp/log" | tail -20; exit 0; }
for f in figures/quick/tpl_ratio.png figures/quick/tpl_ratio.svg; do
  test -s "$r/$f"; check $? "the template draws $f"
done
(cd "$r" && tests/lint-chapters.sh chapters/99-template.md) > "$tmp/lint"
! grep -q '^not ok' "$tmp/lint"; check $? "the chapter lint accepts the template ($(grep -c '^ok' "$tmp/lint") lines)"
(cd "$r" && tests/check-tables.sh data/quick/checks/template.tsv) > "$tmp/checks"
! grep -q '^not ok' "$tmp/checks" && grep -q '^ok' "$tmp/checks"; check $? "its check rows pass and cite the paper's labels"
rc=0; CMOCKA_MESSAGE_OUTPUT=TAP "$r/build/tests/test_tpl" > "$tmp/tap" 2>&1 || rc=$?
check $rc "its cmocka driver passes"
"$r/build/bin/template" --help > /dev/null; check $? "template --help"
err=$("$r/build/bin/template" ratio --n 1 --out "$tmp/x.tsv" 2>&1); rc=$?
[ $rc = 2 ] && [ "$(printf '%s\n' "$err" | wc -l)" = 1 ]; check $? "template ratio --n 1: exit 2, one line ($err)"

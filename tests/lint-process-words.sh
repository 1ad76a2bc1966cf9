#!/bin/sh
# lint-process-words.sh [FILE...] -- TAP lines: the product speaks of the
# physics and the code, not of how the work on them was organised.  A line
# fails when it names an issue or ticket number ("issue 18", "#18"), a
# "companion issue", "this round" (of work), "the brief", a session of work
# ("this session", "an earlier session"), or says a source "was not read for
# this chapter".  Such a sentence is rewritten from what is measured now.
#
# Without FILE: the prose of chapters/*.md (fenced code left out: the code is
# checked by the compiler, the prose by this), instructor/*, README.md and
# CHAPTERS.md, and the reproduction report that src/report.sh writes from the
# check tables of this build (WB_CHECK_TABLES, set by mk/book.mk; the text of
# its rows comes from the chapters' code).  First, fixtures: a line of each
# kind must be caught, and ordinary prose that shares a word with them
# ("round-off", "a first session at the terminal", "#include", a colour
# "#2c7fb8", the numbered rounds of chapter 6's measured speed-ups) must not.
# Support code: explains no physics.
set -u
# shellcheck source=SCRIPTDIR/lib.sh
. "$(dirname "$0")/lib.sh"
wb_tmpdir

# The words, as one extended regular expression (matched without case).
PATTERN='\<issues? #?[0-9]+|(^|[[:space:]([])#[0-9]+\>|companion (issue|session|task|branch)|\<(this|the last|the next|the previous|a previous|an earlier) round([^-[:alnum:]]|$)|\<the brief\>|\<was not read for this\>|\<(this|that|the previous|a previous|an earlier|a later|the next|another|a helper|the lead.s|a coding) sessions?\>|\<sessions? of (the|this) project\>|\<filed by (a|the) session\>'

# prose FILE: the lines to lint, as "LINE<TAB>text", fenced code left out
# (Markdown files only: any other file is read whole).
prose() {
  case $1 in
    *.md) awk '/^[ \t]*```/ { fence = !fence; next } !fence { print NR "\t" $0 }' "$1" ;;
    *) awk '{ print NR "\t" $0 }' "$1" ;;
  esac
}

# hits FILE [NAME]: one "NAME:LINE: text" per offending line.
hits() {
  prose "$1" | grep -iE "$PATTERN" | awk -F '\t' -v f="${2:-$1}" '{ t = $2; for (i = 3; i <= NF; i++) t = t " " $i; gsub(/\\/, "\\\\", t); printf "%s:%s: %s\n", f, $1, substr(t, 1, 160) }'
}

# lint FILE [NAME]: one TAP line for the file; a failure lists its hits.
lint() {
  h=$(hits "$@")
  if [ -z "$h" ]; then ok "process words: ${2:-$1} has none"
  else nok "process words in ${2:-$1}: $(printf '%s\n' "$h" | head -n 5 | paste -sd '|' | sed 's/|/ | /g')"; fi
}

# ---------------------------------------------------------------- fixtures
fence='```'
while IFS= read -r bad; do
  printf 'Some physics.\n%s\n' "$bad" > "$tmp/bad.md"
  if [ -n "$(hits "$tmp/bad.md")" ]; then ok "process words: caught \"$bad\""; else nok "process words: missed \"$bad\""; fi
done <<'EOF'
(quoted as issue 18 summarises it; the paper itself was not read for this chapter)
The simulated structure factors of the companion issue will say which one.
As #18 showed, the sum converges.
the largest error over the boxes (the target of this round: 1e-4)
Issue #7 asked for a book.
This follows the brief: three figures.
Written in an earlier session; this session adds the tests.
EOF
cat > "$tmp/good.md" <<EOF
The sum agrees to round-off, and the rounding of N is exact; this round-off is small.
In a first round the calendar replaced a heap; that round ended at 6.5e5 collisions/s.
## 5.1 The box {#sec:cas-box}
A first session at the terminal: run make, then read chapter 1.
The paper (Europhys. Lett. **84**, 24002 (2008)) and its issue of the journal.
$fence c
#include <stdio.h>
/* issue 18: a code comment is not prose */
$fence
The colour "#2c7fb8" and the row cas.box.#2 of the table.
EOF
h=$(hits "$tmp/good.md")
[ -z "$h" ]; check $? "process words: ordinary prose passes (${h:-no hits})"

# ---------------------------------------------------------------- the product
if [ $# -gt 0 ]; then
  for f in "$@"; do lint "$f"; done
  exit 0
fi
for f in chapters/*.md instructor/* README.md CHAPTERS.md; do
  [ -f "$f" ] && lint "$f"
done
if [ -n "${WB_CHECK_TABLES:-}" ]; then
  # shellcheck disable=SC2086 # a list of table paths without spaces
  if src/report.sh "${WB_QUALITY:-quick}" "" $WB_CHECK_TABLES > "$tmp/report.md" 2> "$tmp/report.err"; then
    lint "$tmp/report.md" "the report (src/report.sh, ${WB_QUALITY:-quick} tier)"
  else
    nok "process words: src/report.sh failed: $(head -n 1 "$tmp/report.err")"
  fi
else
  skip "WB_CHECK_TABLES is not set (make check sets it): the report is not linted"
fi

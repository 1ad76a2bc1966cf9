#!/bin/sh
# index.sh MANIFEST QUALITY TABLE.tsv... -- the Markdown of the book's index
# page on stdout: what the workbench is (intro.md), the chapters with one
# line each (from the manifest written by manifest.sh), the link to the
# reproduction report, and the reproduction status: the PASS, FAIL, ERRATUM
# and INFO rows of each check table, with the chapter that declares it.
# Support code for the woven book: explains no physics.
set -eu
[ $# -ge 2 ] || { echo "usage: $0 MANIFEST QUALITY [TABLE.tsv...]" >&2; exit 2; }
manifest=$1 quality=$2; shift 2
here=$(dirname "$0")
mdcell() { sed 's/|/\\|/g'; }

echo "# hcs-workbench: the woven book"
echo
cat "$here/intro.md"
echo
echo "## Chapters"
echo
awk -F '\t' '{ printf "- [%s](%s.html)  \n  %s\n", $2, $1, $3 }' "$manifest"
echo
echo "Then the [reproduction report](paper.html) (\`paper.md\`): every check row of every chapter, and the errata."
# BOOK_GUIDE: the page of the instructor's guide, when the book has one.
if [ -n "${BOOK_GUIDE:-}" ]; then
  echo
  echo "To teach from it: the [instructor's guide]($BOOK_GUIDE) (\`instructor/README.md\`), a six-week course with two shorter paths."
fi
echo
echo "## Reproduction status"
echo
echo "Rows of the equation-check tables of the paper tier, \`data/paper/checks/\` (the revision is the one of the program that wrote the table), as \`make check\` reads them: the tier the chapters' prose and the [reproduction report](paper.html) quote, with the same counts."
echo "**PASS** agrees with the reference within the tolerance; **FAIL** does not; **ERRATUM** the paper's printed form disagrees with the reference; **INFO** a measured number."
echo
# counts LINK TABLES...: one row per table (LINK yes: its name links to the
# report's table of it), then the total
counts() {
  link=$1; shift
  echo "| check table | chapter | revision | PASS | FAIL | ERRATUM | INFO | rows |"
  echo "|----------|------------------------------|-------|-----:|-----:|-----:|-----:|-----:|"
  for t in "$@"; do
    name=$(basename "$t" .tsv)
    chapter=$(awk -F '\t' -v n="$name" '{ k = split($4, c, " "); for (i = 1; i <= k; i++) if (c[i] == n) { printf "[%s](%s.html)", $2, $1; exit } }' "$manifest" | mdcell)
    if [ -s "$t" ]; then
      awk -F '\t' -v name="$name" -v ch="$chapter" -v link="$link" '/^# revision:/ { rev = $0; sub(/^# revision: */, "", rev) }
        /^#/ || $0 == "" { next } { n[$7]++; total++ }
        END { printf "| %s | %s | `%s` | %d | %d | %d | %d | %d |\n", link == "yes" ? sprintf("[`%s`](paper.html#%s)", name, name) : sprintf("`%s`", name), ch, rev, n["PASS"], n["FAIL"], n["ERRATUM"], n["INFO"], total }' "$t"
    else
      printf '| `%s` | %s | | missing | | | | |\n' "$name" "$chapter"
    fi
  done
  if [ $# -gt 1 ]; then
    cat "$@" 2> /dev/null | awk -F '\t' '/^#/ || $0 == "" { next } { n[$7]++; total++ }
      END { printf "| **all** | | | %d | %d | %d | %d | %d |\n", n["PASS"], n["FAIL"], n["ERRATUM"], n["INFO"], total }'
  fi
}
paper=""
for t in "$@"; do paper="$paper data/paper/checks/$(basename "$t")"; done
# shellcheck disable=SC2086
counts yes $paper
if [ "$quality" != paper ] && [ $# -gt 0 ]; then
  echo
  echo "### The $quality tier, a preview"
  echo
  # shellcheck disable=SC2086
  differ=$( { cat $paper; echo "@@tier"; cat "$@"; } 2> /dev/null | awk -F '\t' '$0 == "@@tier" { q = 1; next }
    /^#/ || $0 == "" { next } !q { s[$1] = $7; next } ($1 in s) && s[$1] != $7 { d++ } END { print d + 0 }')
  echo "This book was built at the \`$quality\` tier: its figures and the check tables woven into the chapters are that tier's, shorter runs that preview the paper tier.  Their rows, from \`data/$quality/checks/\`; a chapter's table shows each row's paper-tier status beside its $quality one, and $differ rows differ in status between the two tiers."
  echo
  counts no "$@"
fi

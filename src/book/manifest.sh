#!/bin/sh
# manifest.sh CHAPTER.md... -- the book's table of contents, one line per
# chapter, tab-separated:
#   slug  title  line  check-tables
# slug is the file name without .md (01-hcs); title is the chapter's first
# "# " heading; line is its first italic paragraph (a paragraph that opens
# with a single "*" and closes with "*"), joined onto one line, or the title
# when there is none; check-tables lists, space-separated, the names of the
# check tables its .mk file adds (every "checks/NAME.tsv" in
# chapters/NN-slug.mk).  A chapter in parts (chapters/06a-ed-model.md,
# chapters/06b-ed-engine.md ...) has one .mk, chapters/NN-*.mk, and its
# check tables are listed on its last part, the page that shows them.
# Support code for the woven book: explains no physics.
set -eu
num() { b=${1##*/}; echo "${b%%[!0-9]*}"; }
for c in "$@"; do
  slug=$(basename "$c" .md)
  n=$(num "$c")
  shift
  mk=$(ls "$(dirname "$c")/$n"[!0-9]*.mk 2>/dev/null | head -n 1)
  [ $# -gt 0 ] && [ -n "$n" ] && [ "$(num "$1")" = "$n" ] && mk=""  # not the last part
  title=$(sed -n 's/^# *//p' "$c" | head -n 1)
  [ -n "$title" ] || title=$slug
  line=$(awk '
    # paragraphs start after a blank line or a heading; stop at the first "## "
    /^##/ { exit }
    /^```/ { infence = !infence; start = 0; next }
    infence { next }
    /^[[:space:]]*$/ { if (inpar) exit; start = 1; next }
    /^#/ { start = 1; next }
    !inpar && start && /^\*[^*]/ { inpar = 1; buf = $0; if ($0 ~ /[^*]\*[[:space:]]*$/) { done = 1; exit }; next }
    !inpar { start = 0; next }
    inpar { buf = buf " " $0 }
    inpar && /[^*]\*[[:space:]]*$/ { done = 1; exit }
    END { if (done) { sub(/^\*/, "", buf); sub(/\*[[:space:]]*$/, "", buf); gsub(/[[:space:]]+/, " ", buf); print buf } }' "$c")
  [ -n "$line" ] || line=$title
  checks=""
  if [ -n "$mk" ] && [ -f "$mk" ]; then
    checks=$(grep -o 'checks/[A-Za-z0-9_.-]*\.tsv' "$mk" | sed 's|^checks/||; s|\.tsv$||' | awk '!seen[$0]++' | tr '\n' ' ' | sed 's/ *$//')
  fi
  printf '%s\t%s\t%s\t%s\n' "$slug" "$title" "$line" "$checks"
done

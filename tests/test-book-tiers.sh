#!/bin/sh
# test-book-tiers.sh -- TAP: the book and the report count the same tier.
# The index's status table, the report page and paper.md count the paper
# tier's rows alike, and as a recount of data/paper/checks/ gives them; a
# book built at another tier says on its index and on every chapter page
# that it previews the paper tier, and its counts (of that tier, of the
# paper tier, and of the rows whose status differs) are the recount's.
# Reads the book make check builds first (WB_BOOK, default build/book).
# shellcheck source=SCRIPTDIR/lib.sh
. "$(dirname "$0")/lib.sh"
book=${WB_BOOK:-build/book}
quality=${WB_QUALITY:-quick}
if [ ! -s "$book/src/index.md" ] || [ ! -s "$book/manifest.tsv" ]; then
  skip "no book in $book (make book)"; exit 0
fi
# recount TABLE...: "N checks: P PASS, E ERRATUM, I INFO, F FAIL"
recount() {
  cat "$@" | awk -F '\t' '/^#/ || $0 == "" { next } { n[$7]++; k++ }
    END { printf "%d checks: %d PASS, %d ERRATUM, %d INFO, %d FAIL\n", k, n["PASS"], n["ERRATUM"], n["INFO"], n["FAIL"] }'
}
# the "all" row of the index table that follows heading HEADING
index_all() {
  awk -v h="$1" '$0 == h { on = 1; next } on && /^#/ { exit } on && /^\| \*\*all\*\*/ { print; exit }' "$book/src/index.md" |
    awk -F '|' '{ gsub(/ /, ""); printf "%d checks: %d PASS, %d ERRATUM, %d INFO, %d FAIL\n", $9, $5, $7, $8, $6 }'
}
# shellcheck disable=SC2046
want=$(recount $(ls data/paper/checks/*.tsv))
is "paper.md counts the paper tier's rows" "$(grep -o '^[0-9]* checks: [0-9]* PASS, [0-9]* ERRATUM, [0-9]* INFO, [0-9]* FAIL' paper.md)" "$want"
is "the report page counts them alike" \
  "$(grep -o '[0-9]* checks: [0-9]* PASS, [0-9]* ERRATUM, [0-9]* INFO, [0-9]* FAIL' "$book/paper.html" | head -1)" "$want"
is "the index's status table counts the paper tier alike" "$(index_all '## Reproduction status')" "$want"

if [ "$quality" = paper ]; then
  skip "the book is built at the paper tier: no preview to check"; exit 0
fi
grep -q "^### The $quality tier, a preview" "$book/src/index.md"; check $? "the index says the book previews the paper tier at $quality"
# shellcheck disable=SC2046
is "the index's preview table counts the $quality tier" "$(index_all "### The $quality tier, a preview")" \
  "$(recount $(for t in $(cut -f4 "$book/manifest.tsv"); do echo "data/$quality/checks/$t.tsv"; done))"
# differ QUALITY-TABLE...: rows whose status differs from the paper tier's
differ() {
  for q in "$@"; do
    awk -F '\t' 'FNR == NR { if (!/^#/ && $0 != "") s[$1] = $7; next } /^#/ || $0 == "" { next } s[$1] != $7 { d++ } END { print d + 0 }' \
      "data/paper/checks/$(basename "$q")" "$q"
  done | awk '{ d += $1 } END { print d + 0 }'
}
all=""
while IFS="$(printf '\t')" read -r slug _ _ tables; do
  [ -n "$tables" ] || continue
  q="" p=""
  for n in $tables; do q="$q data/$quality/checks/$n.tsv"; p="$p data/paper/checks/$n.tsv"; all="$all data/$quality/checks/$n.tsv"; done
  text=$(sed 's/<[^>]*>//g' "$book/$slug.html" | tr '\n' ' ')
  # shellcheck disable=SC2086
  d=$(differ $q); nq=$(recount $q); np=$(recount $p)
  case $text in
    *"at the $quality tier ($nq), as make check reads them: a preview of the paper tier, which the prose quotes ($np)"*) r=0 ;;
    *) r=1 ;;
  esac
  check $r "$slug: the page says it previews the paper tier, with both tiers' counts ($nq; paper $np)"
  rows=$(grep -o 'class="paper-status differs"' "$book/$slug.html" | wc -l)
  case $text in *"; $d row differs (marked)"*|*"; $d rows differ (marked)"*) r=0 ;; *) r=1 ;; esac
  [ "$r" = 0 ] && [ "$rows" = "$d" ]; check $? "$slug: it says and marks the $d rows whose paper-tier status differs (marked: $rows)"
done < "$book/manifest.tsv"
# shellcheck disable=SC2086
d=$(differ $all)
grep -q "and $d rows differ in status between the two tiers" "$book/src/index.md"; check $? "the index counts the $d rows that differ"

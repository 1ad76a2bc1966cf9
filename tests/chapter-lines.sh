#!/bin/sh
# chapter-lines.sh [--table|--tsv] [CHAPTER.md...] -- how much prose and how
# much code each chapter holds on its physics path (Part I) and in its Part II
# (the program and its tests, for maintainers).
#
#   (default)  TAP lines: the counts of every chapter, each checked against a
#              second count by noweb's own parser (/usr/lib/noweb/markup: the
#              code lines of the chunks) and against the file's length (every
#              line is prose, code, blank or markup, once); then the same on a
#              fixture chapter whose counts are known by hand.  The table
#              (--table) is written to $WB_LINES (make check: build/chapter-lines.md)
#              and the TAP lines are checked against it.
#              Then the table of CHAPTERS.md (WB_CHAPTERS_MD) headed "physics
#              path, before and after the plumbing moved to Part II": its
#              "after" columns are the Part I counts now, its "before" columns
#              those of the chapters at commit 94feada (read with git show;
#              outside a git checkout, a SKIP line), and its total row the sum.
#   --table    the counts as a Markdown table, one row per chapter and a total
#   --tsv      the same, tab-separated: chapter part prose_lines prose_words code_lines
#
# Without CHAPTER.md, chapters/*.md.  The parts of chapter NN
# (chapters/NNa-x.md, NNb-y.md ...) are counted as one chapter.
#
# What counts:
#   code   a line inside a noweb chunk: between `<<name>>=` and `@` (the lint
#          makes every fence exactly one chunk; the fence, the chunk's name
#          line and its `@` are markup, not code)
#   prose  a non-blank line outside the fences that is not a heading (words:
#          the whitespace-separated words of those lines)
#   Part II  from a level-2 heading `## Part II` to the end of the chapter,
#          and the whole of a part (of a chapter in parts) whose summary, its
#          first line after the title, starts with "*For maintainers"; the
#          rest is Part I, the physics path.
# Support code: explains no physics.
set -u

# count FILE: "part prose_lines prose_words code_lines blank markup" for
# Part I and Part II of one file (one line each, part I first).
count() {
  awk '
    NR == 1 { title = 1 }
    { line = $0 }
    FNR == 3 && line ~ /^\*For maintainers/ { part = 2 }
    !fence && line ~ /^## Part II/ { part = 2 }
    /^```/ { fence = !fence; markup[part + 0]++; inchunk = 0; next }
    fence && line ~ /^<<.*>>=[ \t]*$/ { markup[part + 0]++; inchunk = 1; next }
    fence && (line == "@" || line ~ /^@[ \t]/) { markup[part + 0]++; inchunk = 0; next }
    fence { if (inchunk) code[part + 0]++; else other[part + 0]++; next }
    line ~ /^[ \t]*$/ { blank[part + 0]++; next }
    line ~ /^#+ / { markup[part + 0]++; next }
    { prose[part + 0]++; words[part + 0] += NF }
    END {
      for (p = 0; p <= 2; p += 2)
        printf "%s %d %d %d %d %d %d\n", (p ? "II" : "I"), prose[p], words[p], code[p], blank[p], markup[p], other[p]
    }' "$1"
}

# noweb's count of the code lines of FILE's chunks (its own parser).
noweb_code() {
  /usr/lib/noweb/markup "$1" | awk '
    /^@begin code/ { c = 1; first = 1; next }
    /^@end code/ { c = 0; next }
    c && /^@nl/ { if (first) first = 0; else n++ }
    END { print n + 0 }'
}

# The chapters: NN -> its files, in order.
chapters_of() {
  for f in "$@"; do b=$(basename "$f"); echo "${b%%[!0-9]*}"; done | uniq
}

tsv() { # tsv FILE...: chapter part prose words code, per chapter
  for n in $(chapters_of "$@"); do
    files=""
    for f in "$@"; do case $(basename "$f") in "$n"[!0-9]*) files="$files $f" ;; esac; done
    # shellcheck disable=SC2086
    for f in $files; do count "$f"; done | awk -v n="$n" '
      { p[$1] += $2; w[$1] += $3; c[$1] += $4 }
      END { printf "%s\tI\t%d\t%d\t%d\n%s\tII\t%d\t%d\t%d\n", n, p["I"], w["I"], c["I"], n, p["II"], w["II"], c["II"] }'
  done
}

table() { # table FILE...: the Markdown table
  tsv "$@" | awk -F '\t' '
    BEGIN {
      print "| chapter | Part I prose lines | Part I prose words | Part I code lines | Part I code per prose line | Part II prose lines | Part II code lines |"
      print "|---|---:|---:|---:|---:|---:|---:|"
    }
    $2 == "I" { ch = $1; p1 = $3; w1 = $4; c1 = $5; next }
    $2 == "II" {
      printf "| %d | %d | %d | %d | %.2f | %d | %d |\n", ch, p1, w1, c1, (p1 ? c1 / p1 : 0), $3, $5
      tp1 += p1; tw1 += w1; tc1 += c1; tp2 += $3; tc2 += $5
    }
    END { printf "| all | %d | %d | %d | %.2f | %d | %d |\n", tp1, tw1, tc1, (tp1 ? tc1 / tp1 : 0), tp2, tc2 }'
}

# moved TABLE BEFORE.tsv AFTER.tsv: the rows of the before-and-after table
# (chapter | before prose | before code | after prose | after code) that
# disagree with the Part I counts of BEFORE.tsv and AFTER.tsv (--tsv output),
# one per line; a chapter of either without a row, a row without a chapter,
# and a total row that is not the sum count too.  Nothing when all agree.
moved() {
  awk -F '\t' -v tab="$1" '
    FILENAME != tab && $2 == "I" { k = (FNR == NR) ? "b" : "a"; p[k, $1 + 0] = $3; c[k, $1 + 0] = $5; ch[$1 + 0] = 1; next }
    FILENAME != tab { next }
    /^\| *[0-9]+ *\|/ || /^\| *all *\|/ {
      split($0, f, "|"); for (i = 2; i <= 6; i++) gsub(/ /, "", f[i])
      if (f[2] == "all") { all = f[3] "/" f[4] "/" f[5] "/" f[6]; next }
      n = f[2] + 0; row[n] = f[3] "/" f[4] "/" f[5] "/" f[6]
    }
    END {
      for (n in ch) {
        want = p["b", n] + 0 "/" c["b", n] + 0 "/" p["a", n] + 0 "/" c["a", n] + 0
        split(want, w, "/"); for (i = 1; i <= 4; i++) sum[i] += w[i]
        if (!(n in row)) print "chapter " n ": no row (want " want ")"
        else if (row[n] != want) print "chapter " n ": the table says " row[n] ", the chapters " want
      }
      for (n in row) if (!(n in ch)) print "chapter " n ": a row, but no such chapter"
      tot = sum[1] + 0 "/" sum[2] + 0 "/" sum[3] + 0 "/" sum[4] + 0
      if (all != tot) print "the total row says " all ", the sum is " tot
    }' "$2" "$3" "$1"
}

# the before-and-after table of CHAPTERS.md (FILE): its lines, header to last row
moved_table() {
  awk '/physics path, before and after the plumbing moved to Part II/ { on = 1; next }
       on && /^\|/ { print; seen = 1; next }
       on && seen { exit }' "$1"
}

mode=tap
case ${1:-} in --table) mode=table; shift ;; --tsv) mode=tsv; shift ;; esac
[ $# -gt 0 ] || set -- chapters/*.md
case $mode in
  table) table "$@"; exit 0 ;;
  tsv) tsv "$@"; exit 0 ;;
esac

# ---------------------------------------------------------------- TAP
# shellcheck source=SCRIPTDIR/lib.sh
. "$(dirname "$0")/lib.sh"
wb_tmpdir

# A fixture whose counts are known by hand: Part I has 2 prose lines (7
# words) and 2 code lines, Part II 1 prose line (2 words) and 3 code lines.
fence='```'
cat > "$tmp/09-fixture.md" <<EOF
# Chapter 9 — A fixture

*The summary, five words here.*

## 9.1 Physics {#sec:fx}

Two words
${fence}c
<<fx.c>>=
int a;
<<more>>
@
${fence}

## Part II — the program

Maintainers only.
${fence}c
<<more>>=
int b;
int c;

@
${fence}
EOF
is "fixture: the counts by hand" "$(tsv "$tmp/09-fixture.md" | paste -sd ' ')" \
  "09	I	2	7	2 09	II	1	2	3"
cat > "$tmp/08a-one.md" <<EOF
# Chapter 8, part 1

*Physics: one line.*
EOF
cat > "$tmp/08b-two.md" <<EOF
# Chapter 8, part 2

*For maintainers: the whole part.*

Text.
EOF
is "fixture: a part for maintainers is Part II, the parts are one chapter" \
  "$(tsv "$tmp/08a-one.md" "$tmp/08b-two.md" | paste -sd ' ')" "08	I	1	3	0 08	II	2	6	0"
is "fixture: noweb counts the same code lines" "$(noweb_code "$tmp/09-fixture.md")" 5

# The chapters.
lines=${WB_LINES:-}
table "$@" > "$tmp/table.md"
if [ -n "$lines" ]; then mkdir -p "$(dirname "$lines")" && cp "$tmp/table.md" "$lines.tmp" && mv "$lines.tmp" "$lines"; fi
tsv "$@" > "$tmp/counts.tsv"
for n in $(chapters_of "$@"); do
  files=""
  for f in "$@"; do case $(basename "$f") in "$n"[!0-9]*) files="$files $f" ;; esac; done
  mine=$(awk -F '\t' -v n="$n" '$1 == n { c += $5 } END { print c + 0 }' "$tmp/counts.tsv")
  # shellcheck disable=SC2086
  theirs=$(for f in $files; do noweb_code "$f"; done | awk '{ s += $1 } END { print s + 0 }')
  is "chapter $n: the code lines counted here are noweb's ($theirs)" "$mine" "$theirs"
  # shellcheck disable=SC2086
  whole=$(cat $files | wc -l | tr -d ' ')
  # shellcheck disable=SC2086
  parts=$(for f in $files; do count "$f"; done | awk '{ s += $2 + $4 + $5 + $6 + $7 } END { print s + 0 }')
  is "chapter $n: prose, code, blank and markup lines add up to its $whole lines" "$parts" "$whole"
  row=$(awk -F '|' -v n="$n" '$2 + 0 == n + 0 && $2 ~ /[0-9]/ { gsub(/ /, ""); print $3 "/" $4 "/" $5 "/" $7 "/" $8 }' "$tmp/table.md")
  want=$(awk -F '\t' -v n="$n" '$1 == n && $2 == "I" { a = $3 "/" $4 "/" $5 } $1 == n && $2 == "II" { b = $3 "/" $5 } END { print a "/" b }' "$tmp/counts.tsv")
  is "chapter $n: Part I prose/words/code, Part II prose/code = $want, as the table says" "$row" "$want"
done
tot=$(awk -F '|' '$2 ~ /all/ { gsub(/ /, ""); print $3 "/" $5 "/" $7 "/" $8 }' "$tmp/table.md")
sum=$(awk -F '\t' '$2 == "I" { p += $3; c += $5 } $2 == "II" { q += $3; d += $5 } END { print p "/" c "/" q "/" d }' "$tmp/counts.tsv")
is "the table's total row is the sum of its chapters ($sum)" "$tot" "$sum"

# The before-and-after table of CHAPTERS.md: first on a fixture, where one
# number is wrong and must be found.
printf '09\tI\t5\t50\t9\n09\tII\t1\t2\t3\n' > "$tmp/before.tsv"
printf '09\tI\t4\t40\t2\n09\tII\t2\t12\t10\n' > "$tmp/after.tsv"
printf '| chapter | a | b | c | d |\n|---|---:|---:|---:|---:|\n| 9 | 5 | 9 | 4 | 2 |\n| all | 5 | 9 | 4 | 2 |\n' > "$tmp/good.md"
sed 's/| 9 | 5 | 9 | 4 | 2 |/| 9 | 5 | 9 | 4 | 3 |/' "$tmp/good.md" > "$tmp/bad.md"
is "fixture: a before-and-after table that agrees" "$(moved "$tmp/good.md" "$tmp/before.tsv" "$tmp/after.tsv")" ""
is "fixture: a wrong after-count is found" "$(moved "$tmp/bad.md" "$tmp/before.tsv" "$tmp/after.tsv" | head -1)" \
  "chapter 9: the table says 5/9/4/3, the chapters 5/9/4/2"
md=${WB_CHAPTERS_MD:-CHAPTERS.md}
moved_table "$md" > "$tmp/moved.md"
if [ ! -s "$tmp/moved.md" ]; then
  nok "$md has the table \"physics path, before and after the plumbing moved to Part II\""
elif git cat-file -e 94feada 2> /dev/null; then
  mkdir "$tmp/94feada"
  for f in $(git ls-tree --name-only 94feada chapters/ | grep '\.md$'); do
    git show "94feada:$f" > "$tmp/94feada/$(basename "$f")"
  done
  tsv "$tmp"/94feada/*.md > "$tmp/before.tsv"
  tsv chapters/*.md > "$tmp/after.tsv"
  bad=$(moved "$tmp/moved.md" "$tmp/before.tsv" "$tmp/after.tsv" | paste -sd ';' -)
  is "$md: the physics path before (94feada) and after the plumbing moved, as the chapters count it${bad:+: $bad}" "$bad" ""
else
  skip "not a git checkout with commit 94feada: the before-and-after table of $md is not checked"
fi
echo "# prose and code lines per chapter (tests/chapter-lines.sh --table${lines:+, written to $lines}):"
sed 's/^/# /' "$tmp/table.md"

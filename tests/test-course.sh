#!/bin/sh
# test-course.sh [GUIDE] -- TAP lines: the instructor's guide (instructor/README.md)
# cites only what the chapters hold, and its six weeks cover the physics path.
#   - every section label it cites (sec:...) is the label of a heading
#     "## N.M Title {#sec:label}" of some chapter;
#   - every exercise it cites, "Ex. N.M", is item M of the Exercises section
#     ({#sec:*-exercises}) of chapter N (in a chapter in parts, the part that
#     has one);
#   - the six-week plan ("## The six-week plan" up to the next level-2
#     heading) has six weeks, and cites every section of every chapter's
#     Part I: the sections before "## Part II", in the parts whose summary
#     does not start "*For maintainers";
#   - every chapter opens with its learning goals, in every part on the
#     physics path.
# A guide that cites a missing label or exercise, or skips a section, fails
# (the last lines run the checks on such a guide).  Support code: explains no
# physics.
# shellcheck source=SCRIPTDIR/lib.sh
. "$(dirname "$0")/lib.sh"
wb_tmpdir
guide=${1:-instructor/README.md}

# The labels of every chapter's headings, and those of Part I.
for c in chapters/[0-9]*.md; do awk '/^```/ { f = !f } !f' "$c"; done |
  sed -n 's/^## [0-9.]* .*{#\(sec:[A-Za-z0-9_-]*\)}[[:space:]]*$/\1/p' | sort -u > "$tmp/labels"
for c in chapters/[0-9]*.md; do
  awk 'FNR == 3 && /^\*For maintainers/ { exit } /^```/ { f = !f } f { next } /^## Part II/ { exit }
    { if (match($0, /\{#sec:[A-Za-z0-9_-]*\}[[:space:]]*$/) && /^## [0-9]/) print substr($0, RSTART + 2, RLENGTH - 3) }' "$c"
done | sed 's/}.*//' | sort -u > "$tmp/part1"
# Exercises: "N M" for each item M of chapter N's Exercises section.
for c in chapters/[0-9]*.md; do
  n=$(basename "$c" | sed 's/^0*\([0-9]*\).*/\1/')
  awk -v n="$n" '/^## / { on = /\{#sec:[A-Za-z0-9_-]*-exercises\}/; next } on && /^[0-9]+\. / { sub(/\..*/, ""); print n, $0 }' "$c"
done | sort -u > "$tmp/exercises"

# check_guide FILE: the TAP lines on one guide; returns the number of "not ok".
check_guide() {
  g=$1
  grep -o 'sec:[A-Za-z0-9_-]*[A-Za-z0-9]' "$g" | sort -u > "$tmp/cited"
  bad=$(comm -23 "$tmp/cited" "$tmp/labels" | paste -sd' ' -)
  [ -s "$tmp/cited" ] && [ -z "$bad" ]; check $? "every section label the guide cites is a chapter's heading ($(wc -l < "$tmp/cited" | tr -d ' ') cited): ${bad:-all found}"
  grep -o 'Ex\. [0-9][0-9]*\.[0-9][0-9]*' "$g" | sed 's/^Ex\. //; s/\./ /' | sort -u > "$tmp/excited"
  bad=$(comm -23 "$tmp/excited" "$tmp/exercises" | tr ' ' . | paste -sd' ' -)
  [ -s "$tmp/excited" ] && [ -z "$bad" ]; check $? "every exercise the guide cites is one of its chapter's ($(wc -l < "$tmp/excited" | tr -d ' ') cited): ${bad:-all found}"
  sed -n '/^## The six-week plan/,/^## /p' "$g" | sed '1d;$d' > "$tmp/plan"
  is "the plan has six weeks, Week 1 to Week 6" "$(grep -o '^### Week [0-9]*' "$tmp/plan" | paste -sd, -)" "### Week 1,### Week 2,### Week 3,### Week 4,### Week 5,### Week 6"
  grep -o 'sec:[A-Za-z0-9_-]*[A-Za-z0-9]' "$tmp/plan" | sort -u > "$tmp/plancited"
  bad=$(comm -23 "$tmp/part1" "$tmp/plancited" | paste -sd' ' -)
  [ -z "$bad" ]; check $? "the six weeks cite every section of every chapter's Part I ($(wc -l < "$tmp/part1" | tr -d ' ') sections): ${bad:-none missing}"
  bad=$(grep -o 'Ex\. [0-9][0-9]*' "$tmp/plan" | sed 's/Ex\. //' | sort -u | paste -sd' ' -)
  is "the six weeks assign exercises of every chapter" "$bad" "1 2 3 4 5 6 7"
}
check_guide "$guide"
[ -s "$tmp/part1" ] && [ "$(wc -l < "$tmp/exercises")" -ge 7 ]; check $? "the chapters have a Part I ($(wc -l < "$tmp/part1" | tr -d ' ') sections) and exercises ($(wc -l < "$tmp/exercises" | tr -d ' '))"

# Every chapter, and every part on the physics path, opens with its learning
# goals: the first paragraph after its summary.
bad=""
for c in chapters/[0-9]*.md; do
  awk 'FNR == 3 && /^\*For maintainers/ { found = 1; exit } /^## / { exit }
    /^\*\*Learning goals\.\*\*  After this (chapter|part) you can$/ { getline; getline; if (/^- /) found = 1; exit }
    END { exit !found }' "$c" || bad="$bad $c"
done
[ -z "$bad" ]; check $? "every chapter opens with its learning goals:${bad:- all}"

# The checks fail on a guide that cites a missing label, a missing exercise,
# or leaves a section of Part I out of the six weeks.
sed 's/sec:hcs-cooling/sec:hcs-no-such-section/; s/Ex\. 1\.1 /Ex. 1.99 /' "$guide" > "$tmp/bad.md"
t0=$t; check_guide "$tmp/bad.md" > "$tmp/badtap"; t=$((t0))
n=$(grep -c '^not ok' "$tmp/badtap")
[ "$n" = 3 ]; check $? "a guide citing sec:hcs-no-such-section and Ex. 1.99, and skipping Section 1.2, fails three checks ($n failed)"

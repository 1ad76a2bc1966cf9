#!/bin/sh
# test-revision.sh -- TAP lines: the revision written into every data header
# says "-dirty" exactly when the sources differ from the commit (not when only
# the paper tier's committed outputs were regenerated), and the report names
# the revisions of the tables it was made from, not its own.
# Support code: explains no physics.
set -u
# shellcheck source=SCRIPTDIR/lib.sh
. "$(dirname "$0")/lib.sh"
scratch_clone --shared
rev() { make -s --no-print-directory -C "$tmp/r" --eval='print-rev: ; @echo $(REV)' print-rev; }
head=$(git -C "$tmp/r" rev-parse --short HEAD)
is "a clean checkout is its commit" "$(rev)" "$head"
echo x >> "$tmp/r/paper.md"
for f in "$tmp"/r/data/paper/checks/*.tsv "$tmp"/r/figures/paper/*.png; do [ -f "$f" ] && echo x >> "$f" && break; done
echo x > "$tmp/r/untracked-file"
is "regenerated paper outputs and untracked files are not dirty" "$(rev)" "$head"
echo "<!-- x -->" >> "$tmp/r/chapters/06a-ed-model.md"
r1=$(rev)
check $(echo "$r1" | grep -qx "$head+[0-9a-f]\{8\}-dirty" && echo 0 || echo 1) "a changed chapter is dirty, with the hash of its change: $r1"
# Two builds with other uncommitted changes are two builds (issue 29: a
# checkpoint of one was resumed by the other); the same change, the same build.
echo "<!-- y -->" >> "$tmp/r/chapters/06a-ed-model.md"
r2=$(rev)
check $([ "$r2" != "$r1" ] && echo "$r2" | grep -q -- "-dirty$" && echo 0 || echo 1) "another uncommitted change is another build: $r2, not $r1"
sed -i '$d' "$tmp/r/chapters/06a-ed-model.md"
is "the first change again is the first build" "$(rev)" "$r1"
printf '/* x */\n' > "$tmp/r/src/wb_untracked.c"
r3=$(rev)
check $([ "$r3" != "$r1" ] && echo 0 || echo 1) "a new untracked source file under src/ changes the build: $r3"

printf '# revision: abc1234\n# quality: paper\nx.a\tl\td\t1\t1\t0\tPASS\n' > "$tmp/a.tsv"
printf '# revision: def5678-dirty\n# quality: paper\nx.b\tl\td\t1\t1\t0\tPASS\n' > "$tmp/b.tsv"
got=$(src/report.sh paper "" "$tmp/a.tsv" "$tmp/b.tsv" | sed -n 's/.*revision `\([^`]*\)`.*/\1/p' | head -1)
is "the report names the tables' revisions" "$got" "abc1234, def5678-dirty"

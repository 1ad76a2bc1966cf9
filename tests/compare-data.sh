#!/bin/sh
# compare-data.sh TREE_A TREE_B -- TAP lines: do two data (or figure) trees,
# e.g. data/quick of two builds, hold the same files with the same content, up
# to provenance and measured time?  What is left out of the comparison:
#   - provenance: the header lines "# revision:" and "# wall_time_s:", and the
#     "(revision ...)" of the gnuplot scripts' first line;
#   - measured time: the summary rows cpu_seconds, collisions_per_second,
#     ns_per_collision and peak_rss_kb, the check rows *.cpu, rep.cost.* and
#     ed.modes.cost.* (CPU seconds scaled to an accuracy),
#     "CPU 1.2 s" in a comment, and the files of the figures that time the code
#     (WB_TIMING, the names without extension: their .tsv, .gp, .png and .svg
#     need only exist in both trees).
# One "not ok" line per file missing from a tree or differing (with the first
# differing line of each), then one line for the rest; exit status 1 when a
# file differs.  Support code: explains no physics.
set -u
[ $# = 2 ] && [ -d "$1" ] && [ -d "$2" ] || { echo "usage: compare-data.sh TREE_A TREE_B (two folders)" >&2; exit 2; }
timing=${WB_TIMING:-wk_cost ed_scaling ed_tradeoff repro_cost}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
(cd "$1" && find . -type f | sort) > "$tmp/a"
(cd "$2" && find . -type f | sort) > "$tmp/b"
strip() {
  awk '/^# (revision|wall_time_s):/ { next }
       /^(cpu_seconds|collisions_per_second|ns_per_collision|peak_rss_kb)\t/ { print $1 "\t(time)"; next }
       /^[a-z0-9_]+\.[^\t]*\.cpu\t|^rep\.cost\.|^ed\.modes\.cost\./ { print $1 "\t(time)"; next }
       /^#/ { gsub(/\(revision [^)]*\)/, "(revision)"); gsub(/CPU [0-9.e+-]+ s/, "CPU (time) s") }
       { print }' "$1"
}
bad=0 same=0 timed=0
for f in $(comm -3 "$tmp/a" "$tmp/b" | tr -d '\t'); do
  bad=$((bad + 1)); echo "not ok - $f is in one tree only"
done
for f in $(comm -12 "$tmp/a" "$tmp/b"); do
  name=$(basename "$f"); name=${name%.*}
  case " $timing " in *" $name "*) timed=$((timed + 1)); continue ;; esac
  case $f in
    *.png|*.svg|*.pdf) cmp -s "$1/$f" "$2/$f" && { same=$((same + 1)); continue; }
                       bad=$((bad + 1)); echo "not ok - $f differs"; continue ;;
  esac
  strip "$1/$f" > "$tmp/x"; strip "$2/$f" > "$tmp/y"
  if cmp -s "$tmp/x" "$tmp/y"; then same=$((same + 1)); continue; fi
  bad=$((bad + 1))
  echo "not ok - $f differs: $(diff "$tmp/x" "$tmp/y" | grep '^[<>]' | head -2 | cut -c1-120 | tr '\n\t' '  ')"
done
[ $bad = 0 ] && v=ok || v="not ok"
echo "$v - $same files identical up to provenance and time, $timed timing files present in both, $bad differ or are missing ($1 against $2)"
[ $bad = 0 ]

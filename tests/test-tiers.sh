#!/bin/sh
# test-tiers.sh -- TAP: no section of a chapter mixes tiers without saying so.
# A section (## heading) that quotes numbers of one tier (check="paper:..." or
# check="quick:...", tests/check-prose.sh) may show figures of the other tier
# (../figures/TIER/...) only if the figure's caption names its tier.  The
# woven book adds the tier and revision to every caption (src/book/book.lua);
# this keeps the Markdown a reader sees on GitHub honest too.
# shellcheck source=SCRIPTDIR/lib.sh
. "$(dirname "$0")/lib.sh"
for c in chapters/*.md; do
  bad=$(awk '
    function flush() { for (i = 1; i <= nf; i++) if ((ft[i] == "paper" && q["quick"]) || (ft[i] == "quick" && q["paper"]))
                         if (fc[i] !~ ft[i] " tier") printf "%s (section %s, quotes %s numbers); ", fn[i], sec, ft[i] == "paper" ? "quick" : "paper"
                       nf = 0; delete q }
    /^## / { flush(); sec = $2 }
    { s = $0; while (match(s, /check="(paper|quick):/)) { t = substr(s, RSTART + 7, 5); q[t] = 1; s = substr(s, RSTART + RLENGTH) } }
    /^!\[.*\]\(\.\.\/figures\/(paper|quick)\// { nf++; ft[nf] = ($0 ~ /figures\/paper\//) ? "paper" : "quick"; fc[nf] = $0; sub(/\)$/, "", fc[nf]); fn[nf] = fc[nf]; sub(/.*\//, "", fn[nf]); sub(/\].*/, "", fc[nf]) }
    END { flush() }' "$c")
  if [ -z "$bad" ]; then ok "$c: no section mixes tiers unannounced"; else nok "$c: $bad"; fi
done

#!/bin/sh
# check-book.sh [BOOKDIR [PAGE.html...]] -- TAP lines: the woven book, checked in
# a real browser.  Opens every page in headless Chromium twice: once to dump
# the rendered DOM (after the load event, when book-check.js has written its
# findings into <pre id="book-check">), once for a 1200x1600 screenshot,
# saved as BOOKDIR/screens/PAGE.png.  Per page it is "not ok" on
#   - an <img> that did not load (missing file, or naturalWidth 0);
#   - a same-page anchor with no element of that id, a relative link to a
#     file that does not exist in BOOKDIR, or to a #fragment that is not an
#     id in the target page's rendered DOM;
#   - an unresolved chunk reference, or one pointing at a chunk of another
#     name, or fewer references/chunks than book.lua wove;
#   - math that did not render: fewer <math> elements than the Math elements
#     of the source, one that is not a laid-out MathMLElement, a math span
#     pandoc could not convert, or a "$" left in the prose;
#   - a display equation, table or code block wider than its box (behind a
#     scroll bar) or running off the page, both runs at a 1200x1600 window;
#   - a resource (image, script, style sheet) loaded from off the site;
#   - raw TeX (a control word such as \frac) left in the prose, an accent
#     set as a combining character, or math not set in the book's math font
#     (fonts/book-math.otf, an OpenType MATH font) because it did not load;
#   - a page longer than the window without a table of contents, or a
#     section (h2 with an id) the table of contents does not link;
#   - a page the self-check did not run on, a missing screenshot, a page not
#     reachable from index.html by links.
# BOOKDIR defaults to $WB_BOOK (set by mk/book.mk), else build/book; the
# pages to index.html, the chapters of BOOKDIR/manifest.tsv, paper.html and
# guide.html (the instructor's guide) when the book has it.
# The DOM dumps and browser logs go to BOOKDIR/../book-check/.  CHROMIUM
# names the browser (default chromium); BOOK_JOBS the pages run at once (4);
# BOOK_TIMEOUT the seconds one browser run may take (180: a loaded machine).
# Support code for the woven book: explains no physics.
set -eu

chromium_flags() {
  echo "--headless --no-sandbox --disable-gpu --disable-quic --no-first-run" \
    "--disable-background-networking --disable-component-update --disable-sync" \
    "--disable-dev-shm-usage"
}

# --page PAGE DOMDIR SCREENDIR: the browser runs for one page (used below).
if [ "${1:-}" = --page ]; then
  page=$2 domdir=$3 screens=$4
  name=$(basename "$page" .html)
  url="file://$(cd "$(dirname "$page")" && pwd)/$(basename "$page")"
  browser=${CHROMIUM:-chromium}
  profile=$(mktemp -d)
  rc=0
  # shellcheck disable=SC2046
  timeout "${BOOK_TIMEOUT:-180}" "$browser" $(chromium_flags) --user-data-dir="$profile" --window-size=1200,1600 --dump-dom "$url" \
    > "$domdir/$name.html" 2> "$domdir/$name.log" || rc=$?
  rm -rf "$profile"; profile=$(mktemp -d)
  # shellcheck disable=SC2046
  timeout "${BOOK_TIMEOUT:-180}" "$browser" $(chromium_flags) --user-data-dir="$profile" --hide-scrollbars \
    --window-size=1200,1600 --screenshot="$screens/$name.png" "$url" \
    >> "$domdir/$name.log" 2>&1 || rc=$?
  rm -rf "$profile"
  echo "$rc" > "$domdir/$name.rc"
  exit 0
fi

book=${1:-${WB_BOOK:-build/book}}
[ $# -eq 0 ] || shift
if [ $# -eq 0 ]; then
  if [ ! -s "$book/manifest.tsv" ]; then
    echo "not ok - book: no $book/manifest.tsv (run make book)"
    exit 0
  fi
  # shellcheck disable=SC2046 # slugs are file names without spaces
  set -- "$book/index.html" $(cut -f1 "$book/manifest.tsv" | sed "s|^|$book/|; s|\$|.html|") "$book/paper.html"
  [ ! -f "$book/guide.html" ] || set -- "$@" "$book/guide.html"
fi
domdir=$(dirname "$book")/book-check
screens=$book/screens
browser=${CHROMIUM:-chromium}
if ! command -v "$browser" > /dev/null 2>&1; then
  echo "not ok - book: $browser is not installed (make deps installs the Debian package chromium)"
  exit 0
fi
rm -rf "$domdir" "$screens"
mkdir -p "$domdir" "$screens"
start=$(date +%s)
for p in "$@"; do printf '%s\n' "$p"; done | xargs -P "${BOOK_JOBS:-4}" -I{} "$0" --page {} "$domdir" "$screens"
secs=$(( $(date +%s) - start ))

# The findings of book-check.js, entities decoded, one per line.
findings() {
  awk '/<pre id="book-check"/ { on = 1; sub(/.*<pre id="book-check"[^>]*>/, "") }
       on { if (sub(/<\/pre>.*/, "")) { print; exit } print }' "$1" |
    sed 's/&lt;/</g; s/&gt;/>/g; s/&quot;/"/g; s/&#39;/'"'"'/g; s/&amp;/\&/g'
}

tot_pages=0 tot_img=0 tot_links=0 tot_refs=0 tot_math=0 tot_chunks=0
links_all=$domdir/links.tsv
: > "$links_all"
for p in "$@"; do
  name=$(basename "$p" .html)
  dom=$domdir/$name.html
  f=$domdir/$name.findings
  tot_pages=$((tot_pages + 1))
  if [ ! -s "$dom" ]; then
    echo "not ok - book $name.html: Chromium dumped no DOM (exit $(cat "$domdir/$name.rc" 2>/dev/null || echo ?); see $domdir/$name.log)"
    continue
  fi
  findings "$dom" > "$f"
  if ! grep -qx 'done' "$f"; then
    echo "not ok - book $name.html: the self-check (book-check.js) did not run"
    continue
  fi
  count() { awk -v k="$1" -v i="$2" '$1 == "count" && $2 == k { print $i; exit }' "$f"; }
  fails() { awk -v k="$1" '$1 == "fail" && $2 == k { $1 = ""; $2 = ""; sub(/^  /, ""); print }' "$f"; }
  report() { # report KIND "ok description"
    bad=$(fails "$1")
    if [ -z "$bad" ]; then echo "ok - book $name.html: $2"
    else printf '%s\n' "$bad" | while IFS= read -r b; do printf 'not ok - book %s: %s: %s\n' "$name.html" "$1" "$b"; done; fi
  }

  n=$(count images 3); tot_img=$((tot_img + n))
  report image "$n images load"

  # links to other files: the file exists, the fragment is an id there
  nl=$(count links 3); na=$(count anchors 3)
  tot_links=$((tot_links + nl))
  broken=""
  for href in $(awk '$1 == "link" { print $2 }' "$f"); do
    file=${href%%#*}; file=${file%%\?*}
    frag=""; case $href in *#*) frag=${href#*#} ;; esac
    printf '%s\t%s\n' "$name.html" "$file" >> "$links_all"
    target=$(dirname "$p")/$file
    if [ ! -f "$target" ]; then broken="$broken $href(no-file)"; continue; fi
    if [ -n "$frag" ]; then
      tdom=$domdir/$(basename "$file" .html).html
      [ -s "$tdom" ] || tdom=$target
      grep -qF "id=\"$frag\"" "$tdom" || broken="$broken $href(no-id)"
    fi
  done
  bad=$(fails anchor)
  if [ -z "$bad$broken" ]; then
    echo "ok - book $name.html: $nl links resolve ($na same-page anchors, $((nl - na)) to other files or off-site)"
  else
    [ -z "$bad" ] || printf '%s\n' "$bad" | while IFS= read -r b; do echo "not ok - book $name.html: broken anchor $b"; done
    for b in $broken; do echo "not ok - book $name.html: broken link $b"; done
  fi
  ne=$(awk '$1 == "external"' "$f" | wc -l | tr -d ' ')
  report resource "$(count resources 3) resources (images, scripts, styles) load from the book itself; $ne links off-site, not followed"

  r=$(count chunkrefs 3); re=$(count chunkrefs 4)
  c=$(count chunks 3); ce=$(count chunks 4)
  tot_refs=$((tot_refs + r)); tot_chunks=$((tot_chunks + c))
  report chunkref "$r chunk references resolve to a chunk of their name ($c chunks)"
  if [ "$r" != "$re" ] || [ "$c" != "$ce" ]; then
    echo "not ok - book $name.html: the browser shows $r chunk references and $c chunks, book.lua wove $re and $ce"
  fi

  m=$(count math 3); me=$(count math 4)
  tot_math=$((tot_math + m))
  report math "$m MathML elements render (the source has $me)"
  if [ "$m" != "$me" ]; then
    echo "not ok - book $name.html: $m <math> elements in the browser, $me math elements in the source"
  fi

  nt=$(count toc 3); ns=$(count toc 4)
  report toc "table of contents: $nt of $ns sections linked (page $(count toc 5), $(count toc 6))"
  report overflow "$(count wide 3) display equations, tables and code blocks fit the 1200-px window"

  s=$screens/$name.png
  if [ -s "$s" ] && [ "$(od -An -tx1 -N4 "$s" | tr -d ' ')" = "89504e47" ]; then
    echo "ok - book $name.html: screenshot $s"
  else
    echo "not ok - book $name.html: no screenshot (see $domdir/$name.log)"
  fi
done

# Every page reachable from the index by following links.
first=$(basename "$1")
unreached=$(awk -F '\t' -v first="$first" -v pages="$*" '
  { to[$1] = to[$1] " " $2 }
  END {
    seen[first] = 1; queue[1] = first; n = 1
    for (i = 1; i <= n; i++) { k = split(to[queue[i]], t, " ")
      for (j = 1; j <= k; j++) if (!(t[j] in seen)) { seen[t[j]] = 1; queue[++n] = t[j] } }
    k = split(pages, p, " ")
    for (j = 1; j <= k; j++) { b = p[j]; sub(/.*\//, "", b); if (!(b in seen)) printf "%s ", b }
  }' "$links_all")
if [ -z "$unreached" ]; then echo "ok - book: every page is reachable from $first"
else echo "not ok - book: pages not reachable from $first: $unreached"; fi

version=$("$browser" --version 2>/dev/null | head -n 1 || echo "$browser")
echo "ok - book: $tot_pages pages, $tot_img images, $tot_links links, $tot_chunks chunks, $tot_refs chunk references, $tot_math math elements checked in $version (${secs}s)"

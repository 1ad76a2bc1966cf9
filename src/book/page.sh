#!/bin/sh
# page.sh KIND SOURCE.md OUT.html MANIFEST FIGDIR CHECKDIR QUALITY -- weave one
# page of the book with pandoc (MathML, template page.html, filter book.lua).
#   KIND      chapter, index, report or guide (the instructor's guide, a
#             page after the index, outside the chapters' reading order)
#   MANIFEST  the table of contents written by manifest.sh: gives the page
#             order (index, the chapters, the report) for prev/next links
#             and, for a chapter, the names of its check tables
#   FIGDIR    the figures of this quality (figures/quick); images are copied
#             from there into the book folder (the folder of OUT.html)
#   CHECKDIR  the check tables of this quality (data/quick/checks)
# Writes OUT.html atomically.  Support code for the woven book.
set -eu
[ $# -eq 7 ] || { echo "usage: $0 KIND SOURCE.md OUT.html MANIFEST FIGDIR CHECKDIR QUALITY" >&2; exit 2; }
kind=$1 src=$2 out=$3 manifest=$4 fig=$5 checkdir=$6 quality=$7
here=$(dirname "$0")
slug=$(basename "$out" .html)
book=$(dirname "$out")

# The reading order: index, chapters in file order, the report.
order=$( { printf 'index\tContents\n'; cut -f1,2 "$manifest"; printf 'paper\tReproduction report\n'; } )
[ "$kind" != guide ] || order=$(printf "index\tContents\n%s\tInstructor's guide\n" "$slug")
nav=$(printf '%s\n' "$order" | awk -F '\t' -v s="$slug" '
  { slug[NR] = $1; title[NR] = $2; if ($1 == s) at = NR }
  END { if (!at) exit 1
        if (at > 1) printf "%s\t%s\n", slug[at - 1], title[at - 1]; else printf "\t\n"
        if (at < NR) printf "%s\t%s\n", slug[at + 1], title[at + 1]; else printf "\t\n" }') \
  || { echo "$0: page $slug is not in $manifest" >&2; exit 1; }
prev=$(printf '%s\n' "$nav" | sed -n 1p | cut -f1)
prev_title=$(printf '%s\n' "$nav" | sed -n 1p | cut -f2)
next=$(printf '%s\n' "$nav" | sed -n 2p | cut -f1)
next_title=$(printf '%s\n' "$nav" | sed -n 2p | cut -f2)

# A chapter's check tables: every page of the chapter (its parts, when it
# has several) reads them; the page the manifest lists them on shows them.
checks="" show=no cpage=""
if [ "$kind" = chapter ]; then
  n=${slug%%[!0-9]*}
  for t in $(awk -F '\t' -v n="$n" 'index($1, n) == 1 && substr($1, length(n) + 1, 1) !~ /[0-9]/ { print $4 }' "$manifest"); do
    checks="$checks $checkdir/$t.tsv"
  done
  [ -n "$(awk -F '\t' -v s="$slug" '$1 == s { print $4 }' "$manifest")" ] && show=yes
  cpage=$(awk -F '\t' -v n="$n" 'index($1, n) == 1 && substr($1, length(n) + 1, 1) !~ /[0-9]/ && $4 != "" { print $1; exit }' "$manifest")
fi

# Every page opens with a table of contents of its sections (level 2).
set -- --from markdown --to html5 --mathml --standalone --toc --toc-depth=2 \
  --template "$here/page.html" --lua-filter "$here/book.lua" \
  -M book-kind="$kind" -M book-source="$src" -M book-out="$book" -M book-fig="$fig" \
  -M book-checks="$checks" -M book-checks-here="$show" -M book-checks-page="$cpage" -M book-quality="$quality"
[ -z "$prev" ] || set -- "$@" -M book-prev="$prev.html" -M book-prev-title="$prev_title"
[ -z "$next" ] || set -- "$@" -M book-next="$next.html" -M book-next-title="$next_title"
mkdir -p "$book"
pandoc "$@" "$src" -o "$out.tmp"
# Accents: texmath writes \tilde, \hat, \dot, \ddot and \vec as combining
# characters (U+0303, U+0302, U+0307, U+0308, U+20D7), which Chromium sets
# beside the base instead of over it.  MathML Core's spacing forms (U+02DC,
# U+02C6, U+02D9, U+00A8, U+2192), not stretched (TeX's \tilde has one size),
# sit centred over the base at the font's accent attachment.
LC_ALL=C sed -i -e 's|<mo accent="true">\xcc\x83</mo>|<mo accent="true" stretchy="false">\xcb\x9c</mo>|g' \
  -e 's|<mo accent="true">\xcc\x82</mo>|<mo accent="true" stretchy="false">\xcb\x86</mo>|g' \
  -e 's|<mo accent="true">\xcc\x87</mo>|<mo accent="true" stretchy="false">\xcb\x99</mo>|g' \
  -e 's|<mo accent="true">\xcc\x88</mo>|<mo accent="true" stretchy="false">\xc2\xa8</mo>|g' \
  -e 's|<mo accent="true">\xe2\x83\x97</mo>|<mo accent="true" stretchy="false">\xe2\x86\x92</mo>|g' "$out.tmp"
mv "$out.tmp" "$out"

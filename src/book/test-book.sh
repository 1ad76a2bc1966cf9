#!/bin/sh
# test-book.sh [FIGDIR] -- TAP lines: tests of the book machinery itself on
# two fixture chapters woven into a scratch book (under $WB_BOOK/../book-test,
# default build/book-test): a good one, which must pass every check of
# check-book.sh in headless Chromium, and a bad one with one defect of each
# kind the browser check must catch (a missing image, a dangling anchor, a
# link to a missing page, an unresolved chunk reference, math pandoc cannot
# convert, a display equation wider than the page, raw TeX in the prose, a
# section missing from the table of contents), and a one-page book whose page
# is longer than the window without a table of contents and without its math
# font.  Also checks the math font's MATH table, the accents, the
# manifest (the one-line summary from the first italic paragraph, the check
# tables from the chapter's .mk), the chunk
# cross-references of a repeated chunk name, and the figure copy with its
# SVG link.  FIGDIR (default figures/quick, from WB_FIG) must hold
# hcs_cooling.png and .svg.  Support code for the woven book.
set -eu
# The math font: an OpenType font (version 1.0 or OTTO) whose table
# directory (numTables at byte 4, 16-byte records from byte 12, the tag
# first) lists MATH, the table MathML layout reads.
math_table() {
  magic=$(od -An -tx1 -N4 "$1" | tr -d ' ')
  case $magic in 00010000|4f54544f) ;; *) return 1 ;; esac
  ntab=$(od -An -tu1 -j4 -N2 "$1" | awk '{ print $1 * 256 + $2 }')
  i=0
  while [ "$i" -lt "$ntab" ]; do
    [ "$(dd if="$1" bs=1 skip=$((12 + 16 * i)) count=4 2> /dev/null)" = MATH ] && return 0
    i=$((i + 1))
  done
  return 1
}
# test-book.sh --math-table FONT: exit 0 when FONT has a MATH table.
if [ "${1:-}" = --math-table ]; then math_table "$2"; exit; fi
here=$(cd "$(dirname "$0")" && pwd)
fig=${1:-${WB_FIG:-figures/quick}}
book=${WB_BOOK:-build/book}
t=$(dirname "$book")/book-test
n=0
ok() { n=$((n + 1)); echo "ok $n - book-test: $1"; }
bad() { n=$((n + 1)); echo "not ok $n - book-test: $1"; }
expect() { # expect DESCRIPTION COMMAND...: ok when the command succeeds
  d=$1; shift
  if "$@" > /dev/null 2>&1; then ok "$d"; else bad "$d"; fi
}

rm -rf "$t" && mkdir -p "$t/chapters" "$t/checks" "$t/book"
cat > "$t/chapters/01-good.md" <<'EOF'
# Fixture 1 — a good chapter with $x^2$ in its title

Not this paragraph.

*The one-line summary, cites `eq:km` and $\zeta_0$,
over two lines.*

The rate $\zeta_0$ of Eq. `eq:km` and $$a_2 = \frac{1}{2}.$$

## 1.1 An accent {#sec:fx-accent}

The tilde of $\tilde S_\perp$ and the hat of $\hat k$ sit over their letters.

## 1.2 Scripts {#sec:fx-scripts}

The force $f_1^{(c)}$.

![A figure of the fixture: f1 against L1](../figures/quick/hcs_cooling.png)

![A paper-tier figure](../figures/paper/repro_fig2.png)

```c
<<fixture.c>>=
/* the file: eq:lam4 */
<<compute the rate>>
<<compute the rate>>
@
```

```c
<<compute the rate>>=
double r = 1.0; /* first part */
@
```

```c
<<compute the rate>>=
r *= 2.0; /* "second" part, @<<not a reference>> */
@
```
EOF
printf 'CHECKS += $(DATA)/checks/fixture.tsv\n' > "$t/chapters/01-good.mk"
printf '# fixture\nfix.one\teq:km\tone row: f1^(c) of the 4x1 box at alpha = 0.85, chi^2/dof; rep.fig1.chi2 stays\t1\t1\t1e-12\tPASS\nfix.two\teq:km\ttwo rows\t2\t1\t1e-12\tERRATUM\n' \
  > "$t/checks/fixture.tsv"
cat > "$t/chapters/02-bad.md" <<'EOF'
# Fixture 2 — a bad chapter

*One of each defect.*

![missing](../figures/quick/no_such_figure.png)

A [dangling anchor](#nowhere), a [missing page](no-such-page.html), a
[missing fragment](01-good.html#no-such-id) and math $a \over b$.

## A section

Raw TeX in the prose: \\frac{1}{2}.

<h2 id="raw-section">A section pandoc does not see</h2>

$$x_1+x_2+x_3+x_4+x_5+x_6+x_7+x_8+x_9+x_{10}+x_{11}+x_{12}+x_{13}+x_{14}+x_{15}+x_{16}+x_{17}+x_{18}+x_{19}+x_{20}+x_{21}+x_{22}+x_{23}+x_{24}+x_{25}+x_{26}+x_{27}+x_{28}+x_{29}+x_{30}+x_{31}+x_{32}+x_{33}+x_{34}+x_{35}+x_{36}+x_{37}+x_{38}+x_{39}+x_{40}$$

```c
<<bad.c>>=
<<a chunk nobody defines>>
@
```
EOF

# A chapter in two parts: a chunk of part b used in part a, a section of part
# b cited from part a, one .mk whose check table the last part shows.
cat > "$t/chapters/03a-one.md" <<'EOF'
# Fixture 3, part 1 — a chapter in parts

*Part one of two.*

## 3.1 One {#sec:fx-one}

As Section @sec:fx-two shows, and [its second part](#sec:fx-two) too; `eq:km`.

```c
<<parts.c>>=
<<defined in part two>>
@
```
EOF
cat > "$t/chapters/03b-two.md" <<'EOF'
# Fixture 3, part 2 — a chapter in parts

*Part two of two.*

## 3.2 Two {#sec:fx-two}

Back to Section @sec:fx-one.

```c
<<defined in part two>>=
int parts;
@
```
EOF
printf 'CHECKS += $(DATA)/checks/fixture.tsv\n' > "$t/chapters/03-parts.mk"

"$here/manifest.sh" "$t/chapters/01-good.md" "$t/chapters/02-bad.md" "$t/chapters/03a-one.md" "$t/chapters/03b-two.md" > "$t/book/manifest.tsv"
line=$(awk -F '\t' '$1 == "01-good" { print $3 }' "$t/book/manifest.tsv")
checks=$(awk -F '\t' '$1 == "01-good" { print $4 }' "$t/book/manifest.tsv")
expect "manifest: the line is the first italic paragraph" \
  test "$line" = 'The one-line summary, cites `eq:km` and $\zeta_0$, over two lines.'
expect "manifest: the check tables come from the chapter's .mk" test "$checks" = fixture
expect "manifest: a chapter without italic paragraph or .mk gets its title" \
  test "$(awk -F '\t' '$1 == "02-bad" { print $3 "|" $4 }' "$t/book/manifest.tsv")" = "One of each defect.|"

expect "manifest: a chapter in parts lists its check table on its last part only" \
  test "$(awk -F '\t' '$1 ~ /^03/ { printf "%s=%s;", $1, $4 }' "$t/book/manifest.tsv")" = "03a-one=;03b-two=fixture;"

for c in 01-good 02-bad 03a-one 03b-two; do
  "$here/page.sh" chapter "$t/chapters/$c.md" "$t/book/$c.html" "$t/book/manifest.tsv" "$fig" "$t/checks" quick \
    2> "$t/$c.pandoc.log" || bad "page.sh $c failed (see $t/$c.pandoc.log)"
done
"$here/index.sh" "$t/book/manifest.tsv" quick "$t/checks/fixture.tsv" > "$t/index.md"
"$here/page.sh" index "$t/index.md" "$t/book/index.html" "$t/book/manifest.tsv" "$fig" "$t/checks" quick 2> /dev/null
# the report decides the claims of a fixture claims.tsv (src/claims.sh stops on claims whose rows are missing)
printf 'fix.claim\tformula\teq:km\tA fixture claim\t^fix\\.\tfix.two\t\n' > "$t/claims.tsv"
printf 'fixtwo\tmisprint\teq:km\tA fixture misprint\t^fix\\.two$\tfix.two\tfix.claim\n' > "$t/errata.tsv"
CLAIMS="$t/claims.tsv" ERRATA="$t/errata.tsv" CLAIM_TAGS=/dev/null "$here/../report.sh" quick "" "$t/checks/fixture.tsv" > "$t/paper.md"
"$here/page.sh" report "$t/paper.md" "$t/book/paper.html" "$t/book/manifest.tsv" "$fig" "$t/checks" quick 2> /dev/null
cp "$here/book.css" "$here/book-check.js" "$t/book/"
mkdir -p "$t/book/fonts"
cp "${WB_MATH_FONT:-/usr/share/fonts/opentype/stix-word/STIXMath-Regular.otf}" "$t/book/fonts/book-math.otf"

g=$t/book/01-good.html
expect "the figure is copied into the book, under its tier" test -s "$t/book/figures/quick/hcs_cooling.png"
expect "the SVG is copied and linked under the figure" grep -q 'href="figures/quick/hcs_cooling.svg"' "$g"
expect "a paper-tier figure in a quick book is the committed paper figure" test -s "$t/book/figures/paper/repro_fig2.png"
expect "each figure says its tier" grep -q "\[paper tier" "$g"
expect "a repeated chunk name: the first definition lists the continuation" grep -q 'Continued in <a class="chunk-link" href="#chunk-3">3</a>' "$g"
expect "a repeated chunk name: the continuation is marked +≡ and links to the first" \
  grep -q 'href="#chunk-2">&#x27E8;compute the rate&#x27E9;</a> +&#x2261;' "$g"
expect "a chunk used twice by one chunk lists that user once" grep -q 'Used in <a class="chunk-link" href="#chunk-1">&#x27E8;fixture.c 1&#x27E9;</a>\.' "$g"
expect "@<< is a literal <<, not a reference" grep -q '&lt;&lt;not a reference&gt;&gt;' "$g"
expect "the equation box lists eq:km with its 2 check rows" grep -q 'eq:km</code></a> <a class="eq-checks" href="#check-fix.one">2 checks' "$g"
expect "the equation box lists a label cited only in code" grep -q '<code>eq:lam4</code>' "$g"
expect "the check rows appear as a table" grep -q '<tr class="status-ERRATUM" id="check-fix.two">' "$g"

expect "the book's math font is an OpenType font with a MATH table" math_table "$t/book/fonts/book-math.otf"
expect "a font without one (DejaVu Sans Mono) fails the same test" \
  sh -c '! "$0" --math-table /usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf' "$0"
expect "an accent is the spacing tilde U+02DC over its base, not the combining U+0303" \
  sh -c 'grep -q "<mover><mi>S</mi><mo accent=\"true\" stretchy=\"false\">˜</mo></mover>" "$1" && ! grep -q "accent=\"true\">̃<" "$1"' - "$g"
expect "the hat: U+02C6 over its base" grep -q '<mo accent="true" stretchy="false">ˆ</mo>' "$g"
expect "the page opens with a table of contents linking its sections" \
  sh -c 'grep -q "<nav id=\"TOC\"" "$1" && grep -q "href=\"#sec:fx-accent\"" "$1" && grep -q "href=\"#sec:fx-scripts\"" "$1"' - "$g"

r=$t/book/paper.html
tex() { grep -qF "application/x-tex\">$1<" "$2"; }
expect "notation: the report sets f1^(c) as f_1^{(c)}" tex 'f_{1}^{{(}c{)}}' "$r"
expect "notation: alpha, chi^2 and 4x1 as math" sh -c 'for x in "\\alpha" "\\chi^{2}" "4\\times 1"; do grep -qF "application/x-tex\">$x<" "$1" || exit 1; done' - "$r"
expect "notation: a row id is left as written" sh -c 'grep -q "rep\.fig1\.chi2 stays" "$1" && ! grep -q "x-tex\">[^<]*chi_" "$1"' - "$r"
expect "notation: the chapter's check table too" tex 'f_{1}^{{(}c{)}}' "$g"
expect "notation: a figure caption's f1 and L1" sh -c 'grep -qF "application/x-tex\">f_{1}<" "$1" && grep -qF "application/x-tex\">\\mathcal L_{1}<" "$1"' - "$g"

p1=$t/book/03a-one.html p2=$t/book/03b-two.html
expect "parts: a chunk of the other part links to its page" grep -q 'class="chunk-ref" href="03b-two.html#chunk-2"' "$p1"
expect "parts: the chunks are numbered through the chapter" grep -q 'id="chunk-2"' "$p2"
expect "parts: @sec: shows the number and links to the other page" \
  sh -c 'tr "\n" " " < "$1" | grep -q "<a href=\"03b-two.html#sec:fx-two\" class=\"section-ref\">3.2</a>"' - "$p1"
expect "parts: a [text](#sec:...) link goes to the other page" grep -q 'href="03b-two.html#sec:fx-two">its second part' "$p1"
expect "parts: the equation box of part 1 links to the rows on part 2" grep -q 'href="03b-two.html#check-fix.one">2 checks' "$p1"
expect "parts: only the last part shows the check table" sh -c '! grep -q "id=\"equation-checks\"" "$1" && grep -q "id=\"equation-checks\"" "$2"' - "$p1" "$p2"

out=$("$here/check-book.sh" "$t/book" "$t/book/index.html" "$g" "$t/book/02-bad.html" "$p1" "$p2" "$t/book/paper.html")
printf '%s\n' "$out" > "$t/check-book.tap"
good=$(printf '%s\n' "$out" | grep ' 01-good.html: ' || true)
expect "a chapter in parts passes every browser check" sh -c '! printf "%s\n" "$1" | grep -q "^not ok - book 03" && printf "%s\n" "$1" | grep -q "^ok - book 03b-two.html"' - "$out"
expect "the good chapter passes every browser check" sh -c '! printf "%s\n" "$1" | grep -q "^not ok" && printf "%s\n" "$1" | grep -q "^ok"' - "$good"
expect "the good chapter: its two images (quick and paper tier) load" sh -c 'printf "%s\n" "$1" | grep -q "^ok - book 01-good.html: 2 images load"' - "$good"
expect "the good chapter: title math counts (MathML in title and nav)" sh -c 'printf "%s\n" "$1" | grep -q "^ok - book 01-good.html: [0-9]* MathML elements render"' - "$good"
caught() { # caught DESCRIPTION PATTERN
  if printf '%s\n' "$out" | grep -q "^not ok - book 02-bad.html: .*$2"; then ok "caught: $1"; else bad "not caught: $1"; fi
}
caught "a missing image" "image: .*no_such_figure.png"
caught "a dangling same-page anchor" "broken anchor #nowhere"
caught "a link to a missing page" "broken link no-such-page.html(no-file)"
caught "a link to a missing fragment of another page" "broken link 01-good.html#no-such-id(no-id)"
caught "an unresolved chunk reference" "unresolved <<a chunk nobody defines>>"
caught "math pandoc could not convert" "math: not converted"
caught "fewer <math> elements than the source has math" "<math> elements in the browser"
caught "a display equation wider than the page" "overflow: math"
caught "raw TeX left in the prose" "math: raw TeX \\\\frac"
caught "a section the table of contents does not link" "toc: section raw-section"

# A second scratch book, of one page: the good chapter made longer than the
# window, its table of contents taken out, its math font missing.
d=$t/defects/book # its DOM dumps go to $t/defects/book-check, not over the first book's
rm -rf "$d" && mkdir -p "$d"
cp "$t/book/book.css" "$t/book/book-check.js" "$d/"
awk '/<nav id="TOC"/ { skip = 1 } !skip { print } skip && /<\/nav>/ { skip = 0 }' "$g" |
  sed 's|</main>|<div style="height: 2400px"></div></main>|' > "$d/01-good.html"
out2=$("$here/check-book.sh" "$d" "$d/01-good.html")
printf '%s\n' "$out2" > "$t/check-book-defects.tap"
caught2() { # caught2 DESCRIPTION PATTERN
  if printf '%s\n' "$out2" | grep -q "^not ok - book 01-good.html: .*$2"; then ok "caught: $1"; else bad "not caught: $1"; fi
}
caught2 "a page longer than the window without a table of contents" "toc: a page of [0-9]* px has no table of contents"
caught2 "the math font missing from the book" "math: the math font (fonts/book-math.otf) is error"
expect "the index is checked and reaches every page" sh -c 'printf "%s\n" "$1" | grep -q "^ok - book: every page is reachable"' - "$out"

#!/bin/sh
# test-lint.sh -- TAP lines: the chapter lint catches what it promises to
# catch.  Each fixture is a chapter with one defect; lint must report it.
# Support code: explains no physics.
set -u
# shellcheck source=SCRIPTDIR/lib.sh
. "$(dirname "$0")/lib.sh"
wb_tmpdir
fence='```'
expect_bad() {  # name, file
  if tests/lint-chapters.sh "$2" | grep -q '^not ok'; then ok "lint rejects $1"; else nok "lint accepts $1"; fi
}
printf '%sc\n<<x.c>>=\nint x;\n@\n%s\n%sc\n<<stray chunk>>=\nint y;\n@\n%s\n' "$fence" "$fence" "$fence" "$fence" > "$tmp/orphan.md"
expect_bad "an orphan root chunk" "$tmp/orphan.md"
printf '%sc\n<<x.c>>=\n<<never defined>>\n@\n%s\n' "$fence" "$fence" > "$tmp/undef.md"
expect_bad "an undefined chunk reference" "$tmp/undef.md"
printf '%sc\n<<x.c>>=\nint x;\n%s\n' "$fence" "$fence" > "$tmp/unclosed.md"
expect_bad "a chunk not closed before its fence" "$tmp/unclosed.md"
printf '%sc\nint x;\n%s\n' "$fence" "$fence" > "$tmp/nochunk.md"
expect_bad "a code fence without a chunk" "$tmp/nochunk.md"
printf '%sc\n<<x.c>>=\nint x;\n@\n%s\n' "$fence" "$fence" > "$tmp/good.md"
if tests/lint-chapters.sh "$tmp/good.md" | grep -q '^not ok'; then nok "lint rejects a good chapter"; else ok "lint accepts a good chapter"; fi
# Includes: support headers, and headers of this or an earlier chapter (no cycle, no reaching forward).
printf '%sc\n<<x.c>>=\n#include "ed.h"\nint x;\n@\n%s\n' "$fence" "$fence" > "$tmp/00-early.md"
expect_bad "a module that includes a later chapter's header" "$tmp/00-early.md"
printf '%sc\n<<x.c>>=\n#include "wb_test.h"\nint x;\n@\n%s\n' "$fence" "$fence" > "$tmp/wbtest.md"
expect_bad "a module (not a test driver) that includes wb_test.h" "$tmp/wbtest.md"
printf '%sc\n<<x.c>>=\n#include "nowhere.h"\nint x;\n@\n%s\n' "$fence" "$fence" > "$tmp/nowhere.md"
expect_bad "an include of a header no chapter roots" "$tmp/nowhere.md"
printf '%sc\n<<x_state.h>>=\n/* Private to the x_* modules. */\nint x_n;\n@\n%s\n%sc\n<<x_core.c>>=\n#include "x_state.h"\nint x;\n@\n%s\n' "$fence" "$fence" "$fence" "$fence" > "$tmp/private.md"
if tests/lint-chapters.sh "$tmp/private.md" | grep -q '^not ok'; then echo "not ok - lint rejects a module including its own private header"; else echo "ok - lint accepts a module including its own private header"; fi
printf '%sc\n<<x_state.h>>=\n/* Private to the x_* modules. */\nint x_n;\n@\n%s\n%sc\n<<x_main.c>>=\n#include "x_state.h"\nint main(void) { return 0; }\n@\n%s\n' "$fence" "$fence" "$fence" "$fence" > "$tmp/private-main.md"
expect_bad "a program that includes a private header" "$tmp/private-main.md"
printf '%sc\n<<test_x.c>>=\n#include "hcs.h"\n#include "wb_test.h"\n#include "wb_cmd.h"\nint x;\n@\n%s\n' "$fence" "$fence" > "$tmp/99-late.md"
if tests/lint-chapters.sh "$tmp/99-late.md" | grep -q '^not ok'; then nok "lint rejects a test driver including an earlier chapter's, wb_test.h and a support header"; else ok "lint accepts a test driver including an earlier chapter's, wb_test.h and a support header"; fi
# Sections: numbered in order, cross-references to labels some heading has;
# a chapter in parts is linted as one source (a chunk of part b used in part a).
printf '## 98.1 One {#sec:lint-one}\nSee Section @sec:lint-nowhere.\n' > "$tmp/98-badref.md"
expect_bad "a cross-reference to a label no section has" "$tmp/98-badref.md"
printf '## 97.2 Two {#sec:lint-two}\n' > "$tmp/97-order.md"
expect_bad "sections numbered out of order" "$tmp/97-order.md"
mkdir -p "$tmp/parts"
printf '## 96.1 A {#sec:lint-a}\nAs Section @sec:lint-b shows.\n%sc\n<<p.c>>=\n<<defined in part b>>\n@\n%s\n' "$fence" "$fence" > "$tmp/parts/96a-one.md"
printf '## 96.2 B {#sec:lint-b}\n%sc\n<<defined in part b>>=\nint p;\n@\n%s\n' "$fence" "$fence" > "$tmp/parts/96b-two.md"
if tests/lint-chapters.sh "$tmp/parts/96a-one.md" "$tmp/parts/96b-two.md" | grep -q '^not ok'; then nok "lint rejects a chapter in two parts"; else ok "lint accepts a chapter in two parts, linted as one source"; fi
# The check tables cite the paper's labels: a made-up one is caught, a real one with a qualifier passes.
printf 'x.a\teq:nowhere\td\t1\t1\t0\tPASS\n' > "$tmp/badlabel.tsv"
if tests/check-tables.sh "$tmp/badlabel.tsv" | grep -q '^not ok.*not a label of the paper: eq:nowhere'; then ok "check-tables rejects a label the paper does not have"; else nok "check-tables accepts eq:nowhere"; fi
printf 'x.b\teq:km, appen:1 a2\td\t1\t1\t0\tPASS\n' > "$tmp/goodlabel.tsv"
if tests/check-tables.sh "$tmp/goodlabel.tsv" | grep -q '^ok'; then ok "check-tables accepts real labels with a qualifier"; else nok "check-tables rejects eq:km, appen:1 a2"; fi
# The list of labels is the paper's, where the paper is at hand.
tex=${WB_PAPER_TEX:-../shared/paper/hcs-casimir.tex}
if [ -f "$tex" ]; then
  grep -v '^#' tests/paper-labels.txt > "$tmp/listed"
  grep -o '\\label{[^}]*}' "$tex" | sed 's/\\label{\(.*\)}/\1/; s/ //g' > "$tmp/labels"
  if cmp -s "$tmp/listed" "$tmp/labels"; then
    ok "tests/paper-labels.txt lists the labels of $tex"
  else
    nok "tests/paper-labels.txt differs from the labels of $tex"
  fi
else
  skip "the paper's source is not at $tex (set WB_PAPER_TEX)"
fi

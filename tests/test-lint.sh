#!/bin/sh
# test-lint.sh -- TAP lines: the chapter lint catches what it promises to
# catch.  Each fixture is a chapter with one defect; lint must report it.
# Support code: explains no physics.
set -u
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fence='```'
expect_bad() {  # name, file
  if src/lint-chapters.sh "$2" | grep -q '^not ok'; then echo "ok - lint rejects $1"; else echo "not ok - lint accepts $1"; fi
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
if src/lint-chapters.sh "$tmp/good.md" | grep -q '^not ok'; then echo "not ok - lint rejects a good chapter"; else echo "ok - lint accepts a good chapter"; fi

#!/bin/sh
# lint-chapters.sh CHAPTER.md... -- TAP lines: is every chapter a well-formed
# literate source?  Checks, per chapter:
#   - every root chunk is a file name (name.c or name.h): any other root is an
#     orphan chunk, defined but never used;
#   - tangling every root gives no warning (an undefined chunk reference);
#   - every ```c fence holds exactly one chunk: it opens with <<name>>= and
#     closes with @ on the line before the closing fence;
#   - every #include "X.h" of a root names a support header (src/wb_*.h; and
#     tests/wb_test.h, in a test driver test_*.c only) or a header rooted in
#     this chapter or an earlier one (by file name: chapters/*.md and the
#     chapters given), so the module graph has no cycle and no chapter
#     reaches forward.  A program (X_main.c) is never included.  A private
#     header -- one that says "Private to the P_* modules" in its first five
#     lines -- may be included only by the roots P_*.c and P_*.h of its own
#     chapter, not by a program or a test driver.
# A chapter may be one file or several parts, chapters/NN-slug.md or
# chapters/NNa-slug.md, chapters/NNb-slug.md ...: the parts of chapter NN are
# linted (and tangled, by the Makefile) together, as one source.  Per
# chapter, also:
#   - its sections are numbered NN.1, NN.2 ... in order through its parts;
#   - every cross-reference (@sec: and a label) names a section heading
#     ("## NN.M Title {#sec:ed-box}") of some chapter; so does every one
#     in the README, the instructor notes, the .mk files, src/, tests/ and tools/.
# Support code: explains no physics.
# shellcheck source=SCRIPTDIR/lib.sh
. "$(dirname "$0")/lib.sh"
# the chapter of a file: NN for chapters/NN*-slug.md, the file itself otherwise
chapter_of() { b=${1##*/}; n=${b%%[!0-9]*}; if [ -n "$n" ]; then echo "$n"; else echo "$b"; fi; }
# the files of a file's chapter: its parts beside it, in order
parts_of() {
  b=${1##*/}; n=${b%%[!0-9]*}
  if [ -n "$n" ]; then ls "$(dirname "$1")/$n"[!0-9]*.md; else echo "$1"; fi
}
# header -> the chapter whose root it is
headers=$(for c in chapters/*.md "$@"; do
  [ -f "$c" ] && noroots "$c" | sed -n "s|^<<\(.*\.h\)>>\$|\1 $(chapter_of "$c")|p"
done | sort -u)
# private header -> the prefix of the modules it is private to
private=$(for c in chapters/*.md "$@"; do
  [ -f "$c" ] && for h in $(noroots "$c" | sed -n 's|^<<\(.*\.h\)>>$|\1|p'); do
    p=$(notangle -R"$h" $(parts_of "$c") 2>/dev/null | head -5 | sed -n 's/.*Private to the \([a-z0-9]*\)_\* modules.*/\1/p' | head -1)
    [ -n "$p" ] && echo "$h $p"
  done
done | sort -u)
# the section labels of every chapter
sections=$(for c in chapters/*.md "$@"; do [ -f "$c" ] && awk '/^```/ { f = !f } !f' "$c"; done |
  sed -n 's/^## [0-9.]* .*{#\(sec:[A-Za-z0-9_-]*\)}[[:space:]]*$/\1/p' | sort -u)
unknown_sections() {  # files...: the @sec: labels they use that no heading has
  grep -ho '@sec:[A-Za-z0-9_-]*[A-Za-z0-9]' "$@" 2>/dev/null | sed 's/^@//' | sort -u |
    while read -r l; do printf '%s\n' "$sections" | grep -qx "$l" || printf '%s ' "$l"; done
}
done_chapters=" "
for arg in "$@"; do
  ch=$(chapter_of "$arg")
  case $done_chapters in *" $ch "*) continue ;; esac
  done_chapters="$done_chapters$ch "
  files=$(parts_of "$arg")
  c=$(printf '%s\n' "$files" | head -1)
  [ "$(printf '%s\n' "$files" | wc -l)" -gt 1 ] && c="$(dirname "$c")/$ch*.md"
  roots=$(noroots $files | sed -n 's/^<<\(.*\)>>$/\1/p')
  orphans=$(printf '%s\n' "$roots" | grep -v -E '^[a-z0-9_]+\.[ch]$' | grep -v '^$' | tr '\n' ' ')
  if [ -z "$orphans" ]; then ok "lint $c: every root chunk is a file"; else nok "lint $c: orphan root chunks: $orphans"; fi
  warn=""
  for r in $roots; do
    w=$(notangle -R"$r" $files 2>&1 >/dev/null)
    [ -n "$w" ] && warn="$warn $r: $w"
  done
  if [ -z "$warn" ]; then ok "lint $c: every root tangles without warnings"; else nok "lint $c: $warn"; fi
  fences=$(awk '
    /^```c[[:space:]]*$/ { if (infence) print NR ": fence opened twice"; infence = 1; first = 1; last = ""; next }
    /^```[[:space:]]*$/ && infence { if (last != "@") print NR ": chunk not closed with @ before the fence"; infence = 0; next }
    infence { if (first && $0 !~ /^<<.*>>=[[:space:]]*$/) print NR ": fence does not open with <<name>>="; first = 0; last = $0 }
    END { if (infence) print FILENAME ": unclosed fence" }
    FNR == 1 && NR > 1 && infence { print FILENAME ": a fence runs into the next part"; infence = 0 }' $files)
  if [ -z "$fences" ]; then ok "lint $c: every code fence is one well-formed chunk"; else nok "lint $c: $(echo $fences)"; fi
  wrong=""
  for r in $roots; do
    for h in $(notangle -R"$r" $files 2>/dev/null | sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p'); do
      case $h in
        wb_test.h) case $r in test_*.c) continue ;; esac; wrong="$wrong $r: $h (test drivers only);" ;;
        wb_*.h) [ -f "src/$h" ] && continue; wrong="$wrong $r: $h (no such support header);" ;;
        *) home=$(printf '%s\n' "$headers" | awk -v h="$h" '$1 == h { print $2; exit }')
           if [ -z "$home" ]; then wrong="$wrong $r: $h (no chapter has this root);"
           elif [ "$(printf '%s\n%s\n' "$home" "$ch" | LC_ALL=C sort | head -1)" != "$home" ]; then
             wrong="$wrong $r: $h (from the later chapter $home);"
           fi
           pre=$(printf '%s\n' "$private" | awk -v h="$h" '$1 == h { print $2; exit }')
           if [ -n "$pre" ]; then
             case $r in
               test_*|*_main.c) wrong="$wrong $r: $h (private to the ${pre}_* modules);" ;;
               "${pre}"_*) [ "$home" = "$ch" ] || wrong="$wrong $r: $h (private to a module of $home);" ;;
               *) wrong="$wrong $r: $h (private to the ${pre}_* modules);" ;;
             esac
           fi ;;
      esac
    done
  done
  if [ -z "$wrong" ]; then ok "lint $c: every include is support code or an earlier chapter's header"; else nok "lint $c:$wrong"; fi
  bad=$(awk '/^```/ { f = !f } !f && /^## [0-9]/ { print $2 }' $files | awk -v n="$ch" '
    { want = (n + 0) "." NR; if ($1 != want) printf "%s (want %s) ", $1, want }')
  if [ -z "$bad" ]; then ok "lint $c: its sections are numbered in order"; else nok "lint $c: sections out of order: $bad"; fi
  bad=$(unknown_sections $files)
  if [ -z "$bad" ]; then ok "lint $c: every @sec: cross-reference names a section"; else nok "lint $c: unknown section labels: $bad"; fi
done
if [ -d chapters ] && [ -d instructor ]; then
  # (not test-lint.sh: its fixtures cite made-up labels on purpose)
  bad=$(unknown_sections README.md instructor/* chapters/*.mk mk/*.mk src/*.[ch] src/*.sh $(ls tests/*.sh | grep -v test-lint) tests/*/*.c tools/*/*)
  if [ -z "$bad" ]; then ok "lint: every @sec: outside the chapters names a section"; else nok "lint: unknown section labels outside the chapters: $bad"; fi
fi

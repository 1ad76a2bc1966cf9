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
# Support code: explains no physics.
# shellcheck source=SCRIPTDIR/lib.sh
. "$(dirname "$0")/lib.sh"
# header -> the chapter (file name) whose root it is
headers=$(for c in chapters/*.md "$@"; do
  [ -f "$c" ] && noroots "$c" | sed -n "s|^<<\(.*\.h\)>>\$|\1 ${c##*/}|p"
done | sort -u)
# private header -> the prefix of the modules it is private to
private=$(for c in chapters/*.md "$@"; do
  [ -f "$c" ] && for h in $(noroots "$c" | sed -n 's|^<<\(.*\.h\)>>$|\1|p'); do
    p=$(notangle -R"$h" "$c" 2>/dev/null | head -5 | sed -n 's/.*Private to the \([a-z0-9]*\)_\* modules.*/\1/p' | head -1)
    [ -n "$p" ] && echo "$h $p"
  done
done | sort -u)
for c in "$@"; do
  roots=$(noroots "$c" | sed -n 's/^<<\(.*\)>>$/\1/p')
  orphans=$(printf '%s\n' "$roots" | grep -v -E '^[a-z0-9_]+\.[ch]$' | grep -v '^$' | tr '\n' ' ')
  if [ -z "$orphans" ]; then ok "lint $c: every root chunk is a file"; else nok "lint $c: orphan root chunks: $orphans"; fi
  warn=""
  for r in $roots; do
    w=$(notangle -R"$r" "$c" 2>&1 >/dev/null)
    [ -n "$w" ] && warn="$warn $r: $w"
  done
  if [ -z "$warn" ]; then ok "lint $c: every root tangles without warnings"; else nok "lint $c: $warn"; fi
  fences=$(awk '
    /^```c[[:space:]]*$/ { if (infence) print NR ": fence opened twice"; infence = 1; first = 1; last = ""; next }
    /^```[[:space:]]*$/ && infence { if (last != "@") print NR ": chunk not closed with @ before the fence"; infence = 0; next }
    infence { if (first && $0 !~ /^<<.*>>=[[:space:]]*$/) print NR ": fence does not open with <<name>>="; first = 0; last = $0 }
    END { if (infence) print "end: unclosed fence" }' "$c")
  if [ -z "$fences" ]; then ok "lint $c: every code fence is one well-formed chunk"; else nok "lint $c: $(echo $fences)"; fi
  wrong=""
  for r in $roots; do
    for h in $(notangle -R"$r" "$c" 2>/dev/null | sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p'); do
      case $h in
        wb_test.h) case $r in test_*.c) continue ;; esac; wrong="$wrong $r: $h (test drivers only);" ;;
        wb_*.h) [ -f "src/$h" ] && continue; wrong="$wrong $r: $h (no such support header);" ;;
        *) home=$(printf '%s\n' "$headers" | awk -v h="$h" '$1 == h { print $2; exit }')
           if [ -z "$home" ]; then wrong="$wrong $r: $h (no chapter has this root);"
           elif [ "$(printf '%s\n%s\n' "$home" "${c##*/}" | LC_ALL=C sort | head -1)" != "$home" ]; then
             wrong="$wrong $r: $h (from the later chapter $home);"
           fi
           pre=$(printf '%s\n' "$private" | awk -v h="$h" '$1 == h { print $2; exit }')
           if [ -n "$pre" ]; then
             case $r in
               test_*|*_main.c) wrong="$wrong $r: $h (private to the ${pre}_* modules);" ;;
               "${pre}"_*) [ "$home" = "${c##*/}" ] || wrong="$wrong $r: $h (private to a module of $home);" ;;
               *) wrong="$wrong $r: $h (private to the ${pre}_* modules);" ;;
             esac
           fi ;;
      esac
    done
  done
  if [ -z "$wrong" ]; then ok "lint $c: every include is support code or an earlier chapter's header"; else nok "lint $c:$wrong"; fi
done

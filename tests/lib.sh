# shellcheck shell=sh
# tests/lib.sh -- what the TAP test scripts of tests/ share.
# Sourced, POSIX sh:  . "$(dirname "$0")/lib.sh"   (make check runs the
# scripts from the workbench's root, so are their relative paths).
# Support code: explains no physics.
#
#   ok MESSAGE, nok MESSAGE   one TAP line, "ok N - MESSAGE" / "not ok N - MESSAGE",
#                             numbered by the counter t
#   check STATUS MESSAGE      ok when STATUS is 0, else not ok
#   is NAME GOT WANT          ok when GOT is WANT, else not ok showing both
#   skip REASON               "ok N # SKIP REASON"
#   wb_tmpdir                 $tmp: a new folder, removed at exit (after the
#                             script's own on_exit, if it defines one)
#   refuses WHAT PATTERN CMD... one TAP line: ok when CMD exits 2 with nothing on
#                             stdout and one line on stderr holding PATTERN (grep);
#                             its stdout and stderr are left in ./out and ./err
#   values FILE               the name<TAB>value lines of an ed summary, without
#                             the ones that measure time
#   scratch_clone [OPTION...] $r: a git clone (git clone OPTION...) of this checkout
#                             in $tmp, for a make of its own; outside a git
#                             checkout one SKIP line and exit 0
# WB_BIN (the programs' folder, make check sets it) defaults to build/bin.

WB_BIN=${WB_BIN:-build/bin}
t=0
ok()    { t=$((t + 1)); echo "ok $t - $*"; }
nok()   { t=$((t + 1)); echo "not ok $t - $*"; }
check() { if [ "$1" = 0 ]; then shift; ok "$@"; else shift; nok "$@"; fi; }
is()    { if [ "$2" = "$3" ]; then ok "$1"; else nok "$1: got '$2', want '$3'"; fi; }
skip()  { t=$((t + 1)); echo "ok $t # SKIP $*"; }

wb_tmpdir() {
  tmp=$(mktemp -d)
  trap 'if command -v on_exit > /dev/null; then on_exit; fi; rm -rf "$tmp"' EXIT
}

refuses() {
  _what=$1 _pat=$2
  shift 2
  "$@" > out 2> err; _rc=$?
  check $([ $_rc = 2 ] && [ ! -s out ] && [ "$(wc -l < err)" = 1 ] && grep -q -- "$_pat" err && echo 0 || echo 1) "$_what: exit $_rc, $(head -c 300 err)"
}

values() { awk -F '\t' '!/^#/ && $1 !~ /^(cpu_seconds|collisions_per_second|ns_per_collision|peak_rss_kb)$/' "$1"; }

# The clone is built by its own make: not with the SAN=1 (or any other
# variable, or the jobserver) that the make check running this test passes
# down in MAKEFLAGS.
scratch_clone() {
  unset MAKEFLAGS MFLAGS MAKELEVEL MAKEOVERRIDES
  if ! git rev-parse --git-dir > /dev/null 2>&1; then skip "not a git checkout: no scratch clone"; exit 0; fi
  [ -n "${tmp:-}" ] || wb_tmpdir
  r=$tmp/r
  git clone -q "$@" . "$r" 2> /dev/null || { nok "git clone of the checkout failed"; exit 0; }
}

# serial_ref DIR N OPTION...: the reference of the tests of parallel runs
# (tests/test-ssh.sh, tests/test-slurm.sh): ed OPTION... with the seeds 1..N
# one after the other into DIR/r<seed>.tsv, and their ed merge into
# DIR/merged.tsv; exit status 1 when one fails.
serial_ref() {
  _d=$1 _n=$2; shift 2
  mkdir -p "$_d" || return 1
  _k=1 _rc=0
  while [ $_k -le "$_n" ]; do
    "$WB_BIN/ed" "$@" --seed $_k --progress 0 --out "$_d/r$_k.tsv" > /dev/null || _rc=1
    _k=$((_k + 1))
  done
  _k=$_n; set --
  while [ "$_k" -ge 1 ]; do set -- "$_d/r$_k.tsv" "$@"; _k=$((_k - 1)); done
  "$WB_BIN/ed" merge "$@" > "$_d/merged.tsv" || _rc=1
  return $_rc
}
# same A B: exit 0 when the two ed summaries have the same non-timing values
# (values, above) and at least one (an empty file equals an empty file, which
# proves nothing); uses $tmp/a and $tmp/b.
same() { [ -s "$1" ] && [ -s "$2" ] && values "$1" > "$tmp/a" && values "$2" > "$tmp/b" && [ -s "$tmp/a" ] && cmp -s "$tmp/a" "$tmp/b"; }

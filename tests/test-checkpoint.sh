#!/bin/bash
# test-checkpoint.sh -- TAP lines: a checkpoint that is not exactly what this
# build wrote for this run is refused (issue 21, README "Data safety"):
# truncated at many lengths, a byte flipped at ~200 places, a forged header
# of another build (revision, state layout) with a correct crc32, a valid
# envelope around a damaged state, another run's options, an empty file, a
# directory, a missing file, the checkpoint format of the earlier ed.  Each:
# exit status 2, one line on stderr naming --resume (or the option) and the
# reason, nothing on stdout.  And the intact checkpoint resumes into the
# summary the uninterrupted run printed.  Binaries: $WB_BIN (else build/bin).
# A few seconds.  Support code: explains no physics.
set -u
# shellcheck source=SCRIPTDIR/lib.sh
. "$(dirname "$0")/lib.sh"
ed=$WB_BIN/ed
wb_tmpdir

run="--d 2 --alpha 0.85 --density 0.025 --L1 2 --L2 1 --collisions-per-particle 200 --transient 10 --seed 3"
# shellcheck disable=SC2086
$ed $run > "$tmp/full.txt" 2>/dev/null || nok "the reference run failed"
# shellcheck disable=SC2086
$ed $run --checkpoint "$tmp/ck" --every 0 > /dev/null 2>&1
ck=$tmp/ck
size=$(stat -c %s "$ck" 2>/dev/null || echo 0)
if [ "$size" -gt 1000 ]; then ok "a run with --checkpoint --every 0 writes a checkpoint ($size bytes)"; else nok "no checkpoint written"; exit 0; fi
$ed --resume "$ck" > "$tmp/res.txt" 2>"$tmp/err" && [ "$(values "$tmp/full.txt")" = "$(values "$tmp/res.txt")" ] \
  && ok "the intact checkpoint resumes into the uninterrupted run's summary" || nok "the intact checkpoint did not resume: $(head -c 300 "$tmp/err")"

# refused FILE LABEL [PATTERN] [EXTRA OPTIONS...]: exit 2, one line, PATTERN in it, no stdout
bad=0
refused() {
  local f=$1 label=$2 pat=${3:-} rc
  shift 3
  $ed --resume "$f" "$@" > "$tmp/out" 2> "$tmp/err"; rc=$?
  if [ $rc = 2 ] && [ ! -s "$tmp/out" ] && [ "$(wc -l < "$tmp/err")" = 1 ] && grep -q -- "--" "$tmp/err" && { [ -z "$pat" ] || grep -q -- "$pat" "$tmp/err"; }; then
    return 0
  fi
  echo "# $label: exit $rc, stdout $(wc -c < "$tmp/out") bytes, stderr: $(head -c 300 "$tmp/err")"
  return 1
}
one() { if refused "$@"; then ok "$2 is refused: $(cat "$tmp/err")"; else nok "$2 is not refused as it should be"; fi; }

# Truncated at many lengths: every length up to the header's end, then ~100 more.
bad=0; n=0
hl=$(head -n 1 "$ck" | wc -c)
lens=$(seq 0 $((hl + 2)); seq $((hl + 3)) $(( (size - hl) / 60 + 1 )) $((size - 1)); echo $((size - 1)); echo $((size - 15)))
for L in $lens; do
  head -c "$L" "$ck" > "$tmp/trunc"
  refused "$tmp/trunc" "truncated to $L bytes" "--resume" || bad=$((bad + 1))
  n=$((n + 1))
done
[ $bad = 0 ] && ok "truncated at $n lengths (0 to $((size - 1)) bytes): each refused, exit 2, one line" || nok "$bad of $n truncations not refused"

# A file one byte longer.
{ cat "$ck"; printf 'x'; } > "$tmp/long"
one "$tmp/long" "a checkpoint with a byte appended" "--resume"

# One byte flipped (XOR 0x20) at ~200 places spread over the file, the header and trailer included.
bad=0; n=0
step=$(( size / 190 + 1 ))
for pos in $(seq 0 7 70; seq 0 "$step" $((size - 1)); seq $((size - 15)) $((size - 1))); do
  cp "$ck" "$tmp/flip"
  b=$(od -An -tu1 -j "$pos" -N1 "$ck" | tr -d ' ')
  printf "\\$(printf '%03o' $(( b ^ 32 )))" | dd of="$tmp/flip" bs=1 seek="$pos" conv=notrunc status=none
  refused "$tmp/flip" "byte $pos flipped" "--resume" || bad=$((bad + 1))
  n=$((n + 1))
done
[ $bad = 0 ] && ok "one byte flipped at $n places: each refused, exit 2, one line" || nok "$bad of $n flipped files not refused"

# Forgeries with a correct crc32 (gzip's trailer holds the crc32 of its input).
crc() { gzip -c | tail -c 8 | head -c 4 | od -An -tx4 | tr -d ' \n'; }
body() { tail -n +2 "$ck" | head -c -15; }  # the payload
forge() {  # header line, payload file -> stdout: an envelope with a correct crc
  local h=$1 p=$2 c
  c=$({ printf '%s\n' "$h"; cat "$p"; } | crc)
  { printf '%s\n' "$h"; cat "$p"; printf 'crc32=%s\n' "$c"; }
}
body > "$tmp/payload"
head1=$(head -n 1 "$ck")
forge "$head1" "$tmp/payload" > "$tmp/same"
cmp -s "$tmp/same" "$ck" && ok "the test's forger rebuilds the checkpoint byte for byte (gzip's crc32 is zlib's)" || nok "the forger does not reproduce the checkpoint"
forge "$(echo "$head1" | sed 's/layout=[0-9a-f]*/layout=deadbeef/')" "$tmp/payload" > "$tmp/layout"
one "$tmp/layout" "a checkpoint of a build with another state layout (forged, correct crc)" "another state layout"
forge "$(echo "$head1" | sed 's/revision=[^ ]*/revision=0123abc/')" "$tmp/payload" > "$tmp/rev"
one "$tmp/rev" "a checkpoint of another revision (forged, correct crc)" "another build"
forge "$(echo "$head1" | sed 's/ ed / hcs /')" "$tmp/payload" > "$tmp/kind"
one "$tmp/kind" "a checkpoint of another program (forged, correct crc)" "not a checkpoint of ed"
# a valid envelope around a damaged state: the state record's N set absurd, or the particles cut short
head -c -128 "$tmp/payload" > "$tmp/short"
forge "$(echo "$head1" | sed "s/bytes=[0-9]*/bytes=$(stat -c %s "$tmp/short")/")" "$tmp/short" > "$tmp/cut"
one "$tmp/cut" "a correct envelope around a state one particle short" "truncated or damaged"
head -c 10 "$tmp/payload" > "$tmp/tiny"
forge "$(echo "$head1" | sed 's/bytes=[0-9]*/bytes=10/')" "$tmp/tiny" > "$tmp/tinyck"
one "$tmp/tinyck" "a correct envelope around 10 bytes" "too short"

# Another run's options, given with --resume.
one "$ck" "--resume with another --seed" "--seed" --seed 4
one "$ck" "--resume with another --alpha" "--alpha" --alpha 0.9
one "$ck" "--resume with another --L1" "--L1" --L1 3
$ed --resume "$ck" --seed 3 --alpha 0.85 > /dev/null 2>&1 && ok "--resume with agreeing options runs" || nok "--resume with agreeing options refused"

# Not checkpoints at all.
: > "$tmp/empty"
one "$tmp/empty" "an empty file" "is empty"
mkdir "$tmp/dir"
one "$tmp/dir" "a directory" "is a directory"
one "$tmp/missing" "a missing file" "No such file"
printf 'hcs-workbench ed checkpoint 1\n' > "$tmp/old"; head -c 3000 /dev/zero >> "$tmp/old"
one "$tmp/old" "a checkpoint of the earlier format (no checksum)" "older ed"
head -c 4000 "$ed" > "$tmp/elf"
one "$tmp/elf" "a binary that is not a checkpoint" "not a checkpoint"
echo "$t tests" | sed 's/^/# /'

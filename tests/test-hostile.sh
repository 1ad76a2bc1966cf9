#!/bin/bash
# test-hostile.sh -- TAP lines: the cases of issue 29 (items 2, 3, 7 to 14)
# and issue 30 item 5 that ed, hcs and the option parser once mishandled,
# each as a reproducer (README "Data safety"):
#   outputs that are a symbolic link, a FIFO or a device are refused before
#   the run (ed and hcs), and so are two outputs in one file and an output
#   that is the --resume checkpoint; the provenance of a resumed run says the
#   options are the saved run's; a checkpoint that can never be written is
#   said once and the run exits 1; --resume of a FIFO is refused at once; a
#   forged checkpoint (correct crc) with options out of range or not those
#   of its state is refused; SIGHUP saves the run like SIGINT; a checkpoint
#   in use by another run is refused (flock) and the temporaries of a run
#   killed with -9 are removed by the next; the option messages; no NaN or
#   inf as an answer (no measured collisions, one sample).
# Binaries: $WB_BIN (else build/bin).  About 15 s.  Support code.
set -u
# shellcheck source=SCRIPTDIR/lib.sh
. "$(dirname "$0")/lib.sh"
WB_BIN=$(cd "$WB_BIN" && pwd)   # absolute: the script works in $tmp (make check passes build/bin)
ed=$WB_BIN/ed
wb_tmpdir
cd "$tmp" || exit 1
ms() { echo $(( $(date +%s%N) / 1000000 )); }
small="--d 2 --alpha 0.85 --density 0.025 --L1 2 --L2 1 --collisions-per-particle 200 --transient 10 --seed 3 --quiet"
long="--d 2 --alpha 0.85 --density 0.025 --L1 4 --L2 2 --collisions-per-particle 8000 --seed 11 --quiet"

# --- item 2: outputs that are not regular files -----------------------------
echo keep > target.tsv; ln -s target.tsv link.tsv; mkfifo fifo
for o in out series modes checkpoint; do
  # shellcheck disable=SC2086
  refuses "ed --$o to a symbolic link" "is a symbolic link" "$ed" $small --$o link.tsv
done
[ "$(cat target.tsv)" = keep ] && [ -L link.tsv ] && ok "... the link and its target are untouched" || nok "the link or its target changed"
# shellcheck disable=SC2086
refuses "ed --out /dev/full (a device that would hide ENOSPC)" "is a character device" "$ed" $small --out /dev/full
# shellcheck disable=SC2086
refuses "ed --series to a FIFO" "is a FIFO" timeout 20 "$ed" $small --series fifo
refuses "hcs scan --out to a symbolic link" "is a symbolic link" "$WB_BIN/hcs" scan --d 2 --n 10 --out link.tsv
refuses "hcs scan --out /dev/full" "is a character device" "$WB_BIN/hcs" scan --d 2 --n 10 --out /dev/full

# --- item 3: one file for two outputs ----------------------------------------
for o in checkpoint series modes; do
  # shellcheck disable=SC2086
  refuses "ed --out x --$o x" "is also the --out file" "$ed" $small --out x.tsv --$o x.tsv
done
mkdir -p sub
# shellcheck disable=SC2086
refuses "ed --out x --series ./sub/../x (one file, two names)" "is also the --out file" "$ed" $small --out x.tsv --series ./sub/../x.tsv
# shellcheck disable=SC2086
"$ed" $small --checkpoint ck --every 0 > /dev/null 2>&1
refuses "ed --resume ck --out ck (the results over the checkpoint)" "is the --resume checkpoint" "$ed" --resume ck --out ck
[ ! -e x.tsv ] && ok "... nothing was written" || nok "x.tsv was written"

# --- item 7: the provenance of a resumed run ------------------------------------
"$ed" --resume ck --out resumed.tsv > /dev/null 2>&1
check $(grep -q '^# param: --alpha = 0.85 (the saved run.s)$' resumed.tsv && grep -q '^# param: --L1 = 2 (the saved run.s)$' resumed.tsv \
  && ! grep -q '^# param: --alpha.*(default)' resumed.tsv && grep -q '^# resumed: the run saved in ck' resumed.tsv && echo 0 || echo 1) \
  "a resumed --out says its options are the saved run's, and which checkpoint: $(grep -E '^# (resumed|param: --alpha)' resumed.tsv | tr '\n' ' ')"

# --- item 8: a checkpoint that can never be written ------------------------------
if [ "$(id -u)" != 0 ]; then
  skip "not root: no tmpfs can be mounted for the full-disk checkpoint test"
elif ! mkdir mnt || ! mount -t tmpfs -o size=64k tmpfs mnt 2>/dev/null; then
  skip "mounting a tmpfs failed here"
else
  dd if=/dev/zero of=mnt/filler bs=1k count=1000 status=none 2>/dev/null
  # shellcheck disable=SC2086
  "$ed" $small --checkpoint mnt/ck --every 0 > out 2> err; rc=$?
  n=$(grep -c "could not write the checkpoint" err)
  check $([ $rc = 1 ] && [ "$n" = 1 ] && grep -q "checkpoints could not be written to mnt/ck (.*No space left on device).*the exit status is 1" err && [ -s out ] && echo 0 || echo 1) \
    "a checkpoint that can never be written (full disk, --every 0): one warning, one closing line, the summary, exit 1 (got $rc, $n warnings: $(head -c 300 err))"
  umount mnt
fi

# --- item 9: --resume of a FIFO -----------------------------------------------
t0=$(ms)
refuses "ed --resume FIFO" "not a regular file (a FIFO)" timeout 10 "$ed" --resume fifo
check $([ $(( $(ms) - t0 )) -lt 5000 ] && echo 0 || echo 1) "... at once, not after the 10 s timeout"

# --- item 10: a forged checkpoint with a correct crc ------------------------------
crc() { gzip -c | tail -c 8 | head -c 4 | od -An -tx4 | tr -d ' \n'; }
head1=$(head -n 1 ck)
tail -n +2 ck | head -c -15 > payload
# forge OFFSET HEXBYTES: the payload with 8 bytes at OFFSET replaced, in a correct envelope -> forged
forge() {
  cp payload p2
  printf "$(echo "$2" | sed 's/../\\x&/g')" | dd of=p2 bs=1 seek="$1" conv=notrunc status=none
  c=$({ printf '%s\n' "$head1"; cat p2; } | crc)
  { printf '%s\n' "$head1"; cat p2; printf 'crc32=%s\n' "$c"; } > forged
}
# the run options are 14 doubles (ed_main.c's table order), the target (3 doubles), then the CPU time
forge 72 0000000000001440    # --representation = 5.0: no such choice
refuses "a forged checkpoint with --representation 5 (correct crc)" "not a choice of --representation" "$ed" --resume forged
forge 0 0000000000000840     # --d = 3 on a 2D state
refuses "a forged checkpoint with d = 3 on a 2D state" "do not describe its state" "$ed" --resume forged
forge 8 cdccccccccccec3f     # --alpha = 0.9 against the state's 0.85
refuses "a forged checkpoint with --alpha 0.9 on a state of 0.85" "do not describe its state (the value of the state is not the saved options' alpha)" "$ed" --resume forged
forge 8 000000000000f87f     # --alpha = NaN
refuses "a forged checkpoint with --alpha NaN" "is outside" "$ed" --resume forged
forge 136 000000000000f87f   # the CPU time NaN
refuses "a forged checkpoint with a NaN CPU time" "CPU time" "$ed" --resume forged
forge 0 0000000000000040; cmp -s forged ck && ok "... the forger rebuilds the intact checkpoint byte for byte" || nok "the forger does not rebuild the checkpoint"

# --- item 11: SIGHUP ------------------------------------------------------------
rm -f ck2
# shellcheck disable=SC2086
"$ed" $long --checkpoint ck2 > /dev/null 2> err &
pid=$!; sleep 0.5; kill -HUP $pid; wait $pid; rc=$?
check $([ $rc = 129 ] && grep -q "interrupted by SIGHUP; the run is saved in ck2" err && [ -s ck2 ] && echo 0 || echo 1) "SIGHUP (a closed terminal): a final checkpoint, the resume line, exit 129 (got $rc: $(head -c 200 err))"

# --- items 12, 13: one checkpoint, one run; the leftovers of kill -9 -------------
# shellcheck disable=SC2086
"$ed" $long --checkpoint shared.ck --every 0 > /dev/null 2>&1 &
pid=$!; sleep 0.5
# shellcheck disable=SC2086
refuses "a second run with the --checkpoint of a running one" "shared.ck is in use: another run writes it" "$ed" $long --checkpoint shared.ck
kill -9 $pid; wait $pid 2> /dev/null
: > shared.ck.tmp.AbC123     # what a kill -9 in the middle of a write leaves
# shellcheck disable=SC2086
"$ed" $small --checkpoint shared.ck > /dev/null 2>&1; rc=$?
check $([ $rc = 0 ] && ! ls shared.ck.tmp.* > /dev/null 2>&1 && [ ! -e shared.ck.lock ] && echo 0 || echo 1) \
  "after kill -9 the next run takes the checkpoint (the lock went with the process), removes the stale temporary and its lock file (rc $rc: $(ls | tr "\n" " "))"

# --- item 14: option messages ------------------------------------------------------
refuses "ed -alpha 0.8 (one dash)" "ed: -alpha: unknown option (options take two dashes: --alpha)" "$ed" -alpha 0.8
refuses "an option given twice" "ed: --alpha: given twice" "$ed" --alpha 0.8 --alpha 0.9
# shellcheck disable=SC2086
"$ed" $small --wall-every 1e9 > out 2> err
check $([ $? = 0 ] && [ -s out ] && echo 0 || echo 1) "--wall-every 1e9 is the integer 1000000000 ($(head -c 200 err))"
refuses "--wall-every 2.5" "'2.5' is not an integer (valid \[1, 1000000000\])" "$ed" --wall-every 2.5
refuses "a saved choice differs: named, not numbered" "cooling differs from steady" "$ed" --resume ck --representation cooling
long_path=$(printf 'd%.0s' $(seq 1 4400))
refuses "a 4400-character output path: the reason shows" "does not exist" "$ed" --out "$long_path/x"
"$WB_BIN/structure" --d 2 --alpha 0.9 --k 1 --noise coloured > a.txt 2> err && "$WB_BIN/structure" --d 2 --alpha 0.9 --k 1 --noise colored > b.txt 2>> err && cmp -s a.txt b.txt
check $? "structure --noise takes coloured and colored alike ($(head -c 200 err))"
c="--d 2 --alpha 0.9 --L1 4 --L2 4 --correlation exact --flux convective"
# shellcheck disable=SC2086
"$WB_BIN/casimir" $c --transverse colored > a.txt 2> err; rc1=$?
# shellcheck disable=SC2086
"$WB_BIN/casimir" $c --transverse coloured > b.txt 2>> err; rc2=$?
check $([ $rc1 = 0 ] && [ $rc2 = 0 ] && [ -s a.txt ] && cmp -s a.txt b.txt && echo 0 || echo 1) "casimir --transverse takes colored and coloured alike ($rc1 $rc2: $(head -c 200 err))"

# --- issue 30 item 5: no NaN or inf as an answer ---------------------------------
refuses "--collisions-per-particle 0 (no measurement: every estimate NaN)" "collisions-per-particle: 0 is outside (0, " "$ed" --L1 4 --L2 2 --collisions-per-particle 0
refuses "--collisions-per-particle 1 (one sample: every error inf)" "an error needs at least 2" "$ed" --L1 4 --L2 2 --collisions-per-particle 1
# shellcheck disable=SC2086
"$ed" $small > out 2>&1
check $(awk -F '\t' '$2 !~ /^-?[0-9]/ { bad = 1 } END { exit bad }' out && echo 0 || echo 1) "a run that answers prints only finite numbers"

# --- the memory a run needs, estimated before it allocates --------------------------
# (AddressSanitizer reserves terabytes of shadow address space at start: under an
# address-space limit a sanitizer build dies before main, so these two are for the
# plain build only.)
if case "$WB_BIN" in */san/*) true ;; *) false ;; esac; then
  skip "the address-space limit of a sanitizer build stops ASan itself, before ed runs"
  skip "the address-space limit of a sanitizer build stops ASan itself, before ed runs"
elif command -v prlimit > /dev/null; then
  refuses "a box of 6.4 million disks under a 1 GB address-space limit" "L1: the run would need about 2.[0-9]* GB of memory (N = 6400000 particles" \
    prlimit --as=1000000000 "$ed" --L1 400 --L2 400
  refuses "a run whose samples would not fit (1e9 collisions per particle)" "collisions-per-particle: the run would need about" \
    prlimit --as=1000000000 "$ed" --L1 10 --L2 10 --collisions-per-particle 1e9
else
  skip "prlimit (util-linux) is not installed"
fi

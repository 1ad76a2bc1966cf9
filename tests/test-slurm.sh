#!/bin/sh
# test-slurm.sh -- TAP lines: the paper tier's Slurm path (tools/ed/slurm-array.sh,
# tools/ed/submit-tier.sh, mk/sched.mk; issue 31) on a real Slurm: a one-node
# cluster started here from Debian's packages (slurm-wlm, munge; installed
# when missing, as root) -- munged, slurmctld and slurmd with a slurm.conf, a
# MUNGE key, state and spool folders of their own in a temporary folder, on
# free ports of 127.0.0.1, the node with CPUs=2 -- and stopped again at exit,
# failure included (no job, daemon or file of it is left).
#   - slurm-array.sh as a job array of 3 seeds plus the dependent merge: each
#     summary and the merge equal, value for value (time lines aside), the
#     same seeds run here one after the other and `ed merge`;
#   - submit-tier.sh on a small quick tier (two boxes, one with structure
#     factors): the merged summaries equal those that make itself writes for
#     the same boxes here; a second submission while they run submits nothing;
#     a deleted run is all a later submission submits; a failing run makes
#     the box "failed", and a new submission cancels its stuck merge;
#   - the README's path at paper quality on one box: a copy of the committed
#     tier, adopted by make paper-data-adopt, one small box deleted:
#     submit-tier.sh submits it alone, and its 10 files equal the committed
#     ones, value for value.
# The cluster is started and stopped by tests/slurm-cluster.sh.
# Before the cluster, without Slurm: the paper tier's job list (a dry run of
# every box at QUALITY=paper: GNU make 4.3 crashed there before the stamps
# were named, Makefile "parameters") and the bad submissions (exit 2, one line).
# Not root, or the packages not installable: the Slurm part is one SKIP line.
# About a minute and a half.  Support code: explains no physics.
set -u
# shellcheck source=SCRIPTDIR/lib.sh
. "$(dirname "$0")/lib.sh"
export WB_BIN
ed=$WB_BIN/ed
sub=tools/ed/submit-tier.sh
root=$(pwd -P)
# The make that submit-tier.sh runs is not the make check around this test:
# its own flags, the sanitizer build (and its programs) when WB_BIN is it.
unset MAKEFLAGS MFLAGS MAKELEVEL MAKEOVERRIDES
san=0; case $WB_BIN in build/san/*) san=1 ;; esac
wb_tmpdir

# one_line RC WANT FILE: exit 0 when RC is WANT and FILE has exactly one line
one_line() { [ "$1" = "$2" ] && [ "$(wc -l < "$3")" = 1 ]; }

# ---------------------------------------------------------------- without Slurm
boxes="fig2/a1_1x1 fig1/a0.85_0.5x1"
tv="QUALITY=quick SAN=$san DATA=$tmp/data STAMPS=$tmp/stamps"
# The paper tier's job list runs in the background while the cluster starts
# (no other make runs meanwhile: they would share $(B)); make_checks waits for it.
OUT=$tmp/dry "$sub" --dry-run SAN=$san STAMPS="$tmp/stamps-paper" > "$tmp/dry.out" 2> "$tmp/dry.err" &
dry=$!
on_exit() { [ -z "$dry" ] || wait "$dry"; }
make_checks() {
  wait "$dry"
  rc=$?
  dry=""
  last=$(tail -1 "$tmp/dry.out")
  n=$(echo "$last" | sed -n 's/^submit-tier.sh: \([0-9]*\) boxes to submit, \([0-9]*\) done.*/\1 \2/p')
  figs=$(sed -n 's|^submit-tier.sh: \([a-z0-9]*\)/.*|\1|p' "$tmp/dry.out" | sort -u | paste -sd' ')
  if [ $rc = 0 ] && [ -n "$n" ] && [ "$(grep -c 'would submit runs' "$tmp/dry.out")" = "${n% *}" ]; then
    ok "submit-tier.sh --dry-run at QUALITY=paper lists the tier: $last (figures: $figs)"
  else nok "submit-tier.sh --dry-run at QUALITY=paper exits $rc: $(tail -1 "$tmp/dry.err") $last"; fi
  # shellcheck disable=SC2086 # tv is a list of make variables
  OUT=$tmp/x "$sub" --dry-run --boxes 'fig9/*' $tv > "$tmp/out" 2> "$tmp/err"
  rc=$?
  if one_line $rc 2 "$tmp/err" && grep -q "fig9" "$tmp/err"; then ok "submit-tier.sh --boxes matching no box exits 2 with one line"
  else nok "submit-tier.sh --boxes 'fig9/*' exits $rc: $(tail -2 "$tmp/err")"; fi
}

env -u OUT "$sub" QUALITY=quick > "$tmp/out" 2> "$tmp/err"
rc=$?
if one_line $rc 2 "$tmp/err" && grep -q OUT "$tmp/err"; then ok "submit-tier.sh without OUT exits 2 with one line naming OUT"
else nok "submit-tier.sh without OUT exits $rc: $(head -2 "$tmp/err")"; fi
(cd "$tmp" && OUT=x "$root/$sub" QUALITY=quick) > "$tmp/out" 2> "$tmp/err"
rc=$?
if one_line $rc 2 "$tmp/err" && grep -q "project root" "$tmp/err"; then ok "submit-tier.sh from outside the project root exits 2 with one line"
else nok "submit-tier.sh from outside the project root exits $rc: $(head -2 "$tmp/err")"; fi
OUT=$tmp/x "$sub" --no-such-option > "$tmp/out" 2> "$tmp/err"
one_line $? 2 "$tmp/err"
check $? "submit-tier.sh --no-such-option exits 2 with one line"
(cd "$tmp" && OUT=$tmp/o SLURM_ARRAY_TASK_ID=1 "$root/tools/ed/slurm-array.sh" --d 2) > "$tmp/out" 2> "$tmp/err"
rc=$?
if one_line $rc 2 "$tmp/err" && grep -q "project root" "$tmp/err"; then ok "slurm-array.sh started outside the project root exits 2 with one line"
else nok "slurm-array.sh outside the project root exits $rc: $(head -2 "$tmp/err")"; fi
for s in "$sub" tools/ed/slurm-job.sh; do
  "$s" --help > "$tmp/help" 2>&1
  rc=$?
  if [ $rc = 0 ] && grep -q '^usage:' "$tmp/help"; then ok "$(basename "$s") --help prints its usage and exits 0"
  else nok "$(basename "$s") --help exits $rc"; fi
done

# ---------------------------------------------------------------- the cluster
if [ "$(id -u)" != 0 ]; then make_checks; skip "not root: no Slurm cluster started (slurm-wlm and munge need root to install and run)"; exit 0; fi
need=""
for p in slurm-wlm munge; do dpkg-query -W -f='${Status}\n' $p 2>/dev/null | grep -q 'install ok installed' || need="$need $p"; done
if [ -n "$need" ]; then
  # No service of the packages may start (there is no init here, and the test
  # runs its own): Debian's policy-rc.d says so to invoke-rc.d.
  policy=""
  if [ ! -e /usr/sbin/policy-rc.d ]; then printf '#!/bin/sh\nexit 101\n' > /usr/sbin/policy-rc.d; chmod +x /usr/sbin/policy-rc.d; policy=1; fi
  # shellcheck disable=SC2086 # need is a list of package names
  { DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $need ||
    { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $need; }; } > "$tmp/apt.log" 2>&1
  rc=$?
  [ -n "$policy" ] && rm -f /usr/sbin/policy-rc.d
  if [ $rc != 0 ]; then make_checks; skip "apt-get could not install$need (exit $rc: $(tail -1 "$tmp/apt.log")): no Slurm cluster"; exit 0; fi
fi
for c in munged mungekey slurmctld slurmd sbatch squeue scontrol scancel sinfo; do
  command -v $c > /dev/null || { make_checks; skip "$c missing after installing slurm-wlm and munge: no Slurm cluster"; exit 0; }
done

c=$tmp/cluster
export SLURM_CONF=$c/slurm.conf
on_exit() {
  [ -z "$dry" ] || wait "$dry"
  tests/slurm-cluster.sh stop "$c"
}
tests/slurm-cluster.sh start "$c" > "$tmp/cluster.out" 2>&1
case $? in
  0) ok "munged, slurmctld and slurmd start (tests/slurm-cluster.sh): $(sed 's/^cluster: //; s/; SLURM_CONF.*/)/' "$tmp/cluster.out")" ;;
  3) make_checks; skip "$(tail -1 "$tmp/cluster.out"): no Slurm cluster"; exit 0 ;;
  *) make_checks; nok "$(tail -1 "$tmp/cluster.out")"; exit 0 ;;
esac

# wait_jobs IDS SECONDS: until none of the jobs IDS (comma-separated) is queued
wait_jobs() {
  i=0
  while [ $i -lt "$2" ] && [ -n "$(timeout 5 squeue -h -j "$1" 2> /dev/null)" ]; do sleep 1; i=$((i + 1)); done
  [ $i -lt "$2" ]
}

# ---------------------------------------------------------------- slurm-array.sh
opts="--d 2 --alpha 0.85 --density 0.025 --L1 2 --L2 1 --collisions-per-particle 50 --transient 5"
# shellcheck disable=SC2086 # opts is a list of options
serial_ref "$tmp/serial" 3 $opts
check $? "the serial reference: 3 realizations and ed merge"
a=$tmp/array
# shellcheck disable=SC2086
jid=$(OUT=$a sbatch --parsable --array=1-3 --output="$tmp/array-%a.log" tools/ed/slurm-array.sh $opts 2> "$tmp/err")
mid=$(sbatch --parsable --dependency=afterok:"$jid" --output="$tmp/array-merge.log" \
        --wrap "$ed merge $a/r1.tsv $a/r2.tsv $a/r3.tsv > $a/merged.tsv.tmp && mv $a/merged.tsv.tmp $a/merged.tsv" 2>> "$tmp/err")
if [ -n "$jid" ] && [ -n "$mid" ]; then ok "sbatch takes slurm-array.sh as an array of 3 (job $jid) and the merge after it (job $mid)"
else nok "sbatch refused the array or the merge: $(head -1 "$tmp/err")"; fi
wait_jobs "$jid,$mid" 90
check $? "the array and its merge finish within 90 s"
bad=""
for s in 1 2 3; do same "$a/r$s.tsv" "$tmp/serial/r$s.tsv" || bad="$bad $s"; done
if [ -z "$bad" ]; then ok "slurm-array.sh: seeds 1..3 give the serial summaries"
else nok "slurm-array.sh: seed(s)$bad differ from the serial run ($(head -1 "$tmp/array-1.log" 2> /dev/null))"; fi
same "$a/merged.tsv" "$tmp/serial/merged.tsv"
check $? "the dependent merge equals ed merge of the serial files"

# ---------------------------------------------------------------- submit-tier.sh
make_checks
# tier: submit-tier.sh on the two boxes of the test's tier
# shellcheck disable=SC2086 # tv is a list of make variables
tier() { OUT=$tmp/jobs "$sub" --boxes "$boxes" $tv > "$tmp/tier.out" 2> "$tmp/tier.err"; }
tier
rc=$?
if [ $rc = 0 ] && grep -q "^submit-tier.sh: 2 boxes submitted (3 array tasks, 2 merges)" "$tmp/tier.out"; then ok "submit-tier.sh submits the two boxes: 3 array tasks, 2 merges"
else nok "submit-tier.sh exits $rc: $(tail -1 "$tmp/tier.out") $(tail -1 "$tmp/tier.err")"; fi
tier
if grep -q "^submit-tier.sh: 0 boxes submitted .*, 2 queued or running" "$tmp/tier.out"; then ok "submitted again at once, it submits nothing: both boxes are queued or running"
else nok "a second submission: $(tail -1 "$tmp/tier.out") $(tail -1 "$tmp/tier.err")"; fi
timeout 120 "$sub" --wait --boxes "$boxes" $tv > "$tmp/wait.out" 2> "$tmp/wait.err"
rc=$?
if [ $rc = 0 ] && grep -q "^status: all 2 boxes done" "$tmp/wait.out"; then ok "submit-tier.sh --wait: $(tail -1 "$tmp/wait.out" | cut -d';' -f1)"
else nok "submit-tier.sh --wait exits $rc: $(tail -1 "$tmp/wait.out") $(tail -1 "$tmp/wait.err")"; fi

# The same boxes made here by make itself, the reference (WB_RECORD=1: without
# command stamps, which only decide what to remake).
make --no-print-directory -s WB_RECORD=1 QUALITY=quick SAN=$san DATA="$tmp/local" \
  "$tmp/local/ed/fig2/a1_1x1.tsv" "$tmp/local/ed/fig1/a0.85_0.5x1.tsv" > "$tmp/make.log" 2>&1
check $? "make writes the same two boxes locally"
# compare: every summary of the two boxes, merged, runs and structure factors
compare() {
  bad="" n=0
  for f in fig2/a1_1x1.tsv fig2/runs/a1_1x1_s1.tsv fig1/a0.85_0.5x1.tsv fig1/k/a0.85_0.5x1.tsv \
           fig1/runs/a0.85_0.5x1_s1.tsv fig1/runs/a0.85_0.5x1_s2.tsv fig1/runs/k/a0.85_0.5x1_s2.tsv; do
    n=$((n + 1)); same "$tmp/data/ed/$f" "$tmp/local/ed/$f" || bad="$bad $f"
  done
  if [ -z "$bad" ]; then ok "$1: the $n summaries (merged, runs, structure factors) equal make's, value for value"
  else nok "$1: differ from make's:$bad"; fi
}
compare "through Slurm"

# Resume: a box whose merge and one realization are missing (make keeps the
# other: .SECONDARY) gets that realization and the merge, nothing else.
rm -f "$tmp/data/ed/fig1/runs/a0.85_0.5x1_s2.tsv" "$tmp/data/ed/fig1/a0.85_0.5x1.tsv"
tier
if grep -q "^submit-tier.sh: fig1/a0.85_0.5x1: runs 2 (job [0-9]*), merge" "$tmp/tier.out" &&
   grep -q "^submit-tier.sh: 1 boxes submitted (1 array tasks, 1 merges), 1 done" "$tmp/tier.out"; then
  ok "a box missing its merge and seed 2: a new submission submits seed 2 and the merge only"
else nok "resubmission after a deleted run: $(grep fig1 "$tmp/tier.out") $(tail -1 "$tmp/tier.out")"; fi
timeout 120 "$sub" --wait --boxes "$boxes" $tv > "$tmp/wait.out" 2>&1
check $? "submit-tier.sh --wait after the resubmission: $(tail -1 "$tmp/wait.out" | cut -d';' -f1)"
compare "resumed"
tier
grep -q "^submit-tier.sh: 0 boxes submitted (0 array tasks, 0 merges), 2 done" "$tmp/tier.out"
check $? "with everything done, a submission submits nothing"

# The README's path at paper quality, on one box: a copy of the committed
# tier, adopted (make paper-data-adopt: a fresh record would rerun it all),
# one box of the second alpha deleted; submit-tier.sh, as the README has it,
# submits that box alone, and its summaries and structure factors equal the
# committed ones value for value (its 4 runs: about 7 CPU s).
pb=alpha2/a0.7_0.5x1
pv="SAN=$san DATA=$tmp/paper STAMPS=$tmp/stamps-p"
mkdir -p "$tmp/paper" && cp -a data/paper/ed "$tmp/paper/"
# shellcheck disable=SC2086 # pv is a list of make variables
make --no-print-directory -s $pv paper-data-adopt > "$tmp/adopt.log" 2>&1
check $? "make paper-data-adopt on a copy of the committed tier: $(tail -n 1 "$tmp/adopt.log")"
rm -f "$tmp/paper/ed/$pb.tsv" "$tmp/paper/ed/${pb%/*}/k/${pb#*/}.tsv" "$tmp/paper/ed/${pb%/*}/runs/${pb#*/}"_s*.tsv "$tmp/paper/ed/${pb%/*}/runs/k/${pb#*/}"_s*.tsv
# shellcheck disable=SC2086
OUT=$tmp/pjobs "$sub" $pv > "$tmp/psub.out" 2>&1
grep -q "^submit-tier.sh: 1 boxes submitted (4 array tasks, 1 merges), [1-9][0-9]* done" "$tmp/psub.out" && grep -q "^submit-tier.sh: $pb: runs 1,2,3,4 (job" "$tmp/psub.out"
check $? "then, with $pb deleted, submit-tier.sh (the whole paper tier) submits that box alone: $(tail -n 1 "$tmp/psub.out" | cut -d';' -f1)"
# shellcheck disable=SC2086
timeout 300 "$sub" --wait --boxes "$pb" $pv > "$tmp/pwait.out" 2>&1
check $? "submit-tier.sh --wait --boxes $pb: $(tail -n 1 "$tmp/pwait.out" | cut -d';' -f1)"
bad="" n=0
for f in $(cd data/paper/ed && ls "$pb.tsv" "${pb%/*}/k/${pb#*/}.tsv" "${pb%/*}/runs/${pb#*/}"_s*.tsv "${pb%/*}/runs/k/${pb#*/}"_s*.tsv); do
  n=$((n + 1)); same "$tmp/paper/ed/$f" "data/paper/ed/$f" || bad="$bad $f"
done
if [ -z "$bad" ]; then ok "the paper box through Slurm: its $n files (merged, structure factors, runs) equal the committed ones, value for value"
else nok "the paper box through Slurm differs from the committed files:$bad"; fi

# A failing realization (its folder of runs made a plain file: mkdir fails in
# the job): the box is "failed", --wait exits non-zero, and a new submission
# cancels the merge that waits.
rm -rf "$tmp/data/ed/fig2/runs" "$tmp/data/ed/fig2/a1_1x1.tsv"
: > "$tmp/data/ed/fig2/runs"
fv=$tv
# shellcheck disable=SC2086
OUT=$tmp/jobs-fail "$sub" --boxes fig2/a1_1x1 $fv > "$tmp/fail.out" 2>&1
m1=$(sed -n 's/.*merge (job \([0-9]*\)).*/\1/p' "$tmp/fail.out")
# shellcheck disable=SC2086
timeout 60 "$sub" --wait --boxes fig2/a1_1x1 $fv > "$tmp/wait.out" 2>&1
rc=$?
if [ $rc != 0 ] && grep -q "^fig2/a1_1x1 *failed" "$tmp/wait.out"; then ok "a failing realization: --status says failed, --wait exits $rc"
else nok "a failing realization: --wait exits $rc: $(head -1 "$tmp/wait.out")"; fi
# shellcheck disable=SC2086
OUT=$tmp/jobs-fail "$sub" --boxes fig2/a1_1x1 $fv > "$tmp/fail.out" 2>&1
sleep 1
if [ -n "$m1" ] && [ -z "$(timeout 5 squeue -h -j "$m1" 2> /dev/null)" ] && grep -q "^submit-tier.sh: 1 boxes submitted" "$tmp/fail.out"; then
  ok "submitted again, the failed box's waiting merge (job $m1) is cancelled and the box submitted anew"
else nok "resubmitting a failed box: merge job '$m1' $(timeout 5 squeue -h -j "$m1" 2> /dev/null); $(tail -1 "$tmp/fail.out")"; fi

on_exit
left=""
for f in slurmd slurmctld munged; do [ -s "$c/$f.pid" ] && kill -0 "$(cat "$c/$f.pid")" 2> /dev/null && left="$left $f"; done
if [ -z "$left" ]; then ok "the cluster is stopped: no slurmctld, slurmd or munged of the test left"
else nok "still running after the test:$left"; fi

#!/bin/bash
# tools/ed/submit-tier.sh -- the paper tier's simulations (chapter 7) on a Slurm
# cluster: every box's realizations as one job array, its merge as a job that
# waits for the array (afterok).  The runs are make's own: `make
# paper-data-jobs` (mk/sched.mk) lists what make paper-data-runs would still
# run, so a second submission submits only what is missing or out of date,
# and boxes whose jobs are still queued or running are left alone.
# Tested on a one-node cluster by tests/test-slurm.sh.  Support code: explains no physics.
set -euo pipefail
usage() {
  cat <<'EOF'
usage: OUT=DIR tools/ed/submit-tier.sh [--boxes GLOBS] [--dry-run] [VAR=VALUE...]
       tools/ed/submit-tier.sh --status|--wait [--boxes GLOBS] [VAR=VALUE...]

From the project root of a checkout on the cluster's shared file system:
submit every simulation of the paper tier (chapters/07-reproduction.mk)
that make would still run: per box one job array, task k running the
realization of seed k, then the merge as a job that starts when the whole
array succeeded.  ed is built first (make), on this node.  Run it again to
resume: what is done is skipped, so is every box with a job still queued or
running; a box whose array failed (its merge can never start) is cancelled
and submitted again.  When --status says all boxes are done, `make paper-data`
writes the manifest and the figures without running a simulation.

  OUT=DIR        folder for the job scripts and the Slurm logs (required to
                 submit): DIR/FIG/BOX/run-<seed>.sh, run-<seed>.log,
                 merge.sh, merge.log
  --boxes GLOBS  only the boxes FIG/NAME matching one of the shell patterns
                 GLOBS, separated by spaces (e.g. 'fig2/*' or
                 'fig1/a0.85_1x1 modes/*'); default every box
  --dry-run      print what would be submitted (without asking the queue),
                 submit nothing; needs no Slurm
  --status       one line per box (done, running, queued, failed, to
                 submit) and a total; submits nothing
  --wait         as --status, after waiting until no selected box has a job
                 queued or running; exit 0 only when every box is done
  VAR=VALUE      make variables (default QUALITY=paper; QUALITY=quick is the
                 quick tier, a test)
Each job asks 1 CPU, 500 MB and 4 hours (the #SBATCH lines of
tools/ed/slurm-job.sh); sbatch's own variables (SBATCH_PARTITION,
SBATCH_ACCOUNT, SBATCH_TIMELIMIT, ...) choose the rest.
EOF
}
bad() { echo "submit-tier.sh: $*; see tools/ed/submit-tier.sh --help" >&2; exit 2; }
mode=submit boxes='*'
vars=(QUALITY=paper)
while [ $# -gt 0 ]; do
  case $1 in
    -h|--help) usage; exit 0 ;;
    --status) mode=status ;;
    --wait) mode="wait" ;;
    --dry-run) mode=dry ;;
    --boxes) [ $# -ge 2 ] || bad "--boxes needs a pattern"; boxes=$2; shift ;;
    [A-Za-z_]*=*) vars+=("$1") ;;
    *) bad "unknown argument '$1'" ;;
  esac
  shift
done
case " ${vars[*]:1} " in *" QUALITY="*) vars=("${vars[@]:1}") ;; esac   # the default QUALITY, unless given
root=$(cd "$(dirname "$0")/../.." && pwd -P)
[ "$(pwd -P)" = "$root" ] || bad "run it from the project root $root, not from $(pwd)"
if [ $mode = submit ] || [ $mode = dry ]; then
  [ -n "${OUT:-}" ] || bad "set OUT to the folder for the job scripts and logs (OUT=slurm tools/ed/submit-tier.sh)"
fi
if [ $mode != dry ]; then
  for c in sbatch squeue scancel; do
    command -v $c > /dev/null || bad "$c not found: submit from a Slurm login node (or use --dry-run)"
  done
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# The jobs of this user in the queue: id, name, state, reason.
queue() {
  if [ $mode = dry ]; then return 0; fi      # a dry run does not ask the queue
  squeue -h -u "$(id -un)" -o '%i|%j|%T|%r' 2> "$tmp/squeue.err" || {
    echo "submit-tier.sh: squeue failed: $(head -1 "$tmp/squeue.err")" >&2; exit 1; }
}
# state KEY: done | running | queued | failed | todo, from the plan and the queue
state() {
  local k=$1 seeds=$2 merge=$3 name
  name=wb:${k#"$root"/}
  if [ "$seeds" = - ] && [ "$merge" = 0 ]; then echo "done"; return; fi
  awk -F '|' -v a="$name" -v b="$name:merge" '
    $2 == a || $2 == b { n++; if ($3 == "RUNNING" || $3 == "COMPLETING") r++; else if ($4 ~ /DependencyNeverSatisfied/) f++ }
    END { print (r ? "running" : f ? "failed" : n ? "queued" : "todo") }' "$tmp/queue"
}
# selected KEY: prints FIG/NAME when it matches one of the --boxes patterns
read -r -a pats <<< "$boxes"
selected() {
  local n=${1#"$root"/} p
  n=${n%/*}; n=${n##*/}/${1##*/}
  # shellcheck disable=SC2053 # p is a pattern
  for p in "${pats[@]}"; do [[ $n == $p ]] && { echo "$n"; return 0; }; done
  return 1
}

# plan: what make would still run, per box, into $tmp/plan
plan() {
  # What make would still run, recorded (mk/sched.mk); ed is built here.
  rm -rf "$tmp/jobs" "$tmp/jobs.boxes" "$tmp/cmd"
  if ! SCHED_JOBS=$tmp/jobs make --no-print-directory -s "${vars[@]}" paper-data-jobs >&2; then
    echo "submit-tier.sh: make paper-data-jobs ${vars[*]} failed (see above)" >&2; exit 1
  fi
  touch "$tmp/jobs"
  # Per box: its key (the summary without .tsv), the seeds of its runs to do,
  # whether its merge is to do; the commands go to $tmp/cmd/<box>-run-<seed>.sh
  # and <box>-merge.sh, in make's order.
  mkdir -p "$tmp/cmd"
  awk -v cmd="$tmp/cmd" '
    function key_of(t,   k, b) {
      if (t ~ /\/runs\/[^\/]*_s[0-9]+\.tsv$/) {
        k = t; sub(/\/runs\/[^\/]*$/, "", k); b = t; sub(/.*\//, "", b); sub(/_s[0-9]+\.tsv$/, "", b)
        return k "/" b
      }
      k = t; sub(/\.tsv$/, "", k); sub(/\/k\//, "/", k)      # the modes merge is the box merge
      return k
    }
    /^#@box / { k = substr($0, 7); sub(/\.tsv$/, "", k); if (k ~ /\/k\/[^\/]*$/) next
                if (!(k in id)) { id[k] = ++n; box[n] = k }; file = ""; next }
    /^#@job / { t = substr($0, 7); k = key_of(t)
                if (!(k in id)) { print "submit-tier.sh: make runs " t ", which belongs to no box" > "/dev/stderr"; bad = 1; exit }
                if (t ~ /\/runs\//) { s = t; sub(/.*_s/, "", s); sub(/\.tsv$/, "", s)
                                      if (!((k, s) in has)) { has[k, s] = 1; seeds[k] = seeds[k] (seeds[k] == "" ? "" : ",") s }
                                      file = cmd "/" id[k] "-run-" s ".sh" }
                else { merge[k] = 1; file = cmd "/" id[k] "-merge.sh" }
                next }
    file != "" { print >> file; close(file) }
    END { if (bad) exit 1
          for (i = 1; i <= n; i++) { k = box[i]; printf "%d\t%s\t%s\t%d\n", i, k, seeds[k] == "" ? "-" : seeds[k], merge[k] + 0 } }
  ' "$tmp/jobs.boxes" "$tmp/jobs" > "$tmp/plan" || exit 1
}

report() {
  local i k seeds merge n st total=0 nd=0 nr=0 nq=0 nf=0 nt=0
  while IFS=$'\t' read -r i k seeds merge; do
    n=$(selected "$k") || continue
    st=$(state "$k" "$seeds" "$merge")
    total=$((total + 1))
    case $st in
      done) nd=$((nd + 1)) ;; running) nr=$((nr + 1)) ;; queued) nq=$((nq + 1)) ;;
      failed) nf=$((nf + 1)) ;; todo) nt=$((nt + 1)) ;;
    esac
    [ "$1" = quiet ] && continue
    case $st in
      done) printf '%-28s done\n' "$n" ;;
      failed) printf '%-28s failed: a realization failed, the merge cannot start (logs in OUT/%s; submit again)\n' "$n" "$n" ;;
      todo) printf '%-28s to submit: runs %s%s\n' "$n" "$seeds" "$([ "$merge" = 1 ] && echo ", merge")" ;;
      *) printf '%-28s %s\n' "$n" "$st" ;;
    esac
  done < "$tmp/plan"
  [ $total -gt 0 ] || bad "no box matches --boxes '$boxes'"
  if [ $nd = $total ]; then echo "status: all $total boxes done (${vars[*]}); $(case " ${vars[*]} " in *" QUALITY=paper "*) echo "make paper-data writes the manifest and the figures" ;; *) echo "make figures ${vars[*]} draws the figures" ;; esac)"
  else echo "status: $total boxes: $nd done, $nr running, $nq queued, $nf failed, $nt to submit (${vars[*]})"; fi
  all_done=$([ $nd = $total ] && echo 1 || echo 0)
}

# waiting: exit 0 when a job of a selected box (of any tier: the queue knows the
# boxes by name, FIG/NAME the end of the job name) is queued or running
waiting() {
  local name reason k n p
  while IFS="|" read -r _ name _ reason; do
    case $name in wb:*) ;; *) continue ;; esac
    case $reason in *DependencyNeverSatisfied*) continue ;; esac
    k=${name#wb:}; k=${k%:merge}; n=${k%/*}; n=${n##*/}/${k##*/}
    # shellcheck disable=SC2053 # p is a pattern
    for p in "${pats[@]}"; do [[ $n == $p ]] && return 0; done
  done < "$tmp/queue"
  return 1
}

if [ $mode = wait ]; then
  while queue > "$tmp/queue" && waiting; do sleep 2; done
  mode=status waited=1
fi
# The queue first, then make: a job that ends in between is seen done by make.
queue > "$tmp/queue"; plan
if [ $mode = status ]; then report verbose; [ "$all_done" = 1 ] || [ -z "${waited:-}" ]; exit; fi

# 4. Submit what is neither done nor in the queue.
mkdir -p "$OUT"
out=$(cd "$OUT" && pwd -P)
nd=0 nb=0 ns=0 ntask=0 nmerge=0
while IFS=$'\t' read -r i k seeds merge; do
  n=$(selected "$k") || continue
  st=$(state "$k" "$seeds" "$merge")
  case $st in
    done) nd=$((nd + 1)); continue ;;
    running|queued) nb=$((nb + 1)); echo "submit-tier.sh: $n: $st, left alone"; continue ;;
  esac
  name=wb:${k#"$root"/}
  d=$out/$n
  if [ $mode = dry ]; then
    echo "submit-tier.sh: $n: would submit runs $seeds$([ "$merge" = 1 ] && echo ", then the merge")"
    ns=$((ns + 1)); continue
  fi
  if [ "$st" = failed ]; then                     # the merge that waits for a failed array
    awk -F '|' -v a="$name" -v b="$name:merge" '$2 == a || $2 == b { print $1 }' "$tmp/queue" | xargs -r scancel
  fi
  mkdir -p "$d"
  rm -f "$d"/run-*.sh "$d"/merge.sh
  jid=""
  if [ "$seeds" != - ]; then
    for s in ${seeds//,/ }; do cp "$tmp/cmd/$i-run-$s.sh" "$d/run-$s.sh"; ntask=$((ntask + 1)); done
    jid=$(sbatch --parsable --job-name="$name" --array="$seeds" --chdir="$root" --output="$d/run-%a.log" \
            tools/ed/slurm-job.sh "$d" run) || { echo "submit-tier.sh: sbatch failed for the runs of $n" >&2; exit 1; }
    jid=${jid%%;*}
  fi
  if [ "$merge" = 1 ]; then
    cp "$tmp/cmd/$i-merge.sh" "$d/merge.sh"
    mid=$(sbatch --parsable --job-name="$name:merge" ${jid:+--dependency=afterok:$jid} --chdir="$root" \
            --output="$d/merge.log" tools/ed/slurm-job.sh "$d" merge) || { echo "submit-tier.sh: sbatch failed for the merge of $n" >&2; exit 1; }
    nmerge=$((nmerge + 1))
  fi
  echo "submit-tier.sh: $n: runs $seeds${jid:+ (job $jid)}$([ "$merge" = 1 ] && echo ", merge (job ${mid%%;*})")"
  ns=$((ns + 1))
done < "$tmp/plan"
[ $((nd + nb + ns)) -gt 0 ] || bad "no box matches --boxes '$boxes'"
if [ $mode = dry ]; then echo "submit-tier.sh: $ns boxes to submit, $nd done, $nb queued or running (dry run: nothing submitted)"
else echo "submit-tier.sh: $ns boxes submitted ($ntask array tasks, $nmerge merges), $nd done, $nb queued or running; logs in $out"; fi

#!/bin/sh
# tools/ed/sched-record.sh -- make's shell for the runs and merges of the paper
# tier while `make paper-data-jobs` lists them (mk/sched.mk): appends the
# command (the last argument) to $SCHED_JOBS after a line "#@job $SCHED_TARGET",
# and runs nothing.  Support code: explains no physics.
[ -n "${SCHED_JOBS:-}" ] && [ -n "${SCHED_TARGET:-}" ] && [ $# -ge 2 ] || {
  echo "sched-record.sh: only make paper-data-jobs runs this (SCHED_JOBS, SCHED_TARGET and a command needed)" >&2; exit 2; }
for cmd; do :; done          # the last argument
printf '#@job %s\n%s\n' "$SCHED_TARGET" "$cmd" >> "$SCHED_JOBS"

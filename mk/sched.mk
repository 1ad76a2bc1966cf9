# mk/sched.mk -- the paper tier's simulations as jobs for a batch scheduler
# (tools/ed/submit-tier.sh).  Support code: explains no physics.
#
#   SCHED_JOBS=FILE make paper-data-jobs [QUALITY=paper]
#
# is make paper-data-runs (chapters/07-reproduction.mk: every rep_box's
# realizations and merges) with one difference: the recipes of the files under
# $(DATA)/ed/ are not run but appended to FILE, each command after a line
# "#@job TARGET", by the shell tools/ed/sched-record.sh.  So FILE holds
# exactly what make would still run for the tier -- missing or out-of-date
# runs and merges, command stamps and ed's own time included -- in make's
# order, and nothing is simulated here; ed itself is built as usual.  Then
# FILE.boxes lists every box's summaries (done or not), "#@box SUMMARY" each.
# SCHED_JOBS comes from the environment, so it does not count as a changed
# parameter for the command stamps.  The name paper-data-jobs also makes the
# runs' rules exist at QUALITY=paper.
ifneq ($(filter paper-data-jobs,$(MAKECMDGOALS)),)
ifeq ($(SCHED_JOBS),)
$(error paper-data-jobs: set SCHED_JOBS to the file that receives the jobs (tools/ed/submit-tier.sh does))
endif
$(DATA)/ed/%.tsv: private SHELL := tools/ed/sched-record.sh
$(DATA)/ed/%.tsv: private .SHELLFLAGS := -c
$(DATA)/ed/%.tsv: private export SCHED_TARGET = $@
$(DATA)/ed/%.tsv: private export SCHED_JOBS := $(abspath $(SCHED_JOBS))
.PHONY: paper-data-jobs
paper-data-jobs: $(REP_ALL_SUMMARIES)
	@printf '#@box %s\n' $(REP_ALL_SUMMARIES) > $(SCHED_JOBS).boxes
WB_RECORD_GOALS += paper-data-jobs
endif

# A one-node Slurm cluster on this machine runs slurm-array.sh and
# submit-tier.sh for real (as root; a SKIP line otherwise).
CHECK_TAP += tests/test-slurm.sh
# tools/ed/parallel.sh --sshloginfile through a real sshd on 127.0.0.1 (root; else SKIP).
CHECK_TAP += tests/test-ssh.sh

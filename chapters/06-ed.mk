# chapters/06-ed.mk -- the figures, checks, benchmarks and paper data of chapter 6
# (event-driven simulation).  Included by the Makefile; $(B), $(DATA), $(FIG)
# and $(QUALITY) come from it.
ED := $(B)/bin/ed
# GNU parallel runs tools/ed/parallel.sh (Section @sec:ed-realizations: many realizations,
# locally or over ssh with --sshloginfile); tests/test-ed-parallel.sh runs it.
PKGS += parallel

ED_FIGS := ed_series ed_eos ed_tradeoff ed_shear ed_scaling ed_modes ed_coverage
FIGURES += $(patsubst %,$(FIG)/%.png,$(ED_FIGS))
CHECKS += $(DATA)/checks/ed.tsv
# The coverage table of ed --target-error (written with the figure ed_coverage) is a
# check table of both tiers once the paper tier's is committed (make figures
# QUALITY=paper writes it, about 6 CPU minutes): the book's report page needs it.
CHECKS += $(if $(wildcard data/paper/checks/ed-target.tsv),$(DATA)/checks/ed-target.tsv)
# tools/ed/parallel.sh run here, with and without an sshloginfile, against
# the same seeds run serially (Section @sec:ed-realizations).
CHECK_TAP += tests/test-ed-parallel.sh
# Progress lines only on a terminal (a pseudo-terminal from script(1), util-linux).
CHECK_TAP += tests/test-ed-progress.sh
# ed --target-error: exit statuses, bad input, resume with a target (Section @sec:ed-blocks).
CHECK_TAP += tests/test-ed-target.sh

# ---------------------------------------------------------------- parameters
# What the figures and the check table simulate (Sections @sec:ed-checks, @sec:ed-figures): edit a
# line here and make remakes that figure's data, nothing else.  X_quick and
# X_paper are the two qualities (QUALITY=paper runs are ten times longer).
# the check table: its measured lengths (collisions, realizations) times this
ED_CHECKS_LENGTHS_quick := 1
ED_CHECKS_LENGTHS_paper := 10
# series: a cooling run (Haff's law) and a steady run in the square box of
# N = 400 disks at n sigma^2 = 0.025
ED_SERIES_ALPHA := 0.85
ED_SERIES_COOLING_CPP := 200
ED_SERIES_TRANSIENT := 20
ED_SERIES_CPP_quick := 2000
ED_SERIES_CPP_paper := 20000
# eos: P/(nT) against density, elastic and inelastic, in boxes of N disks
# (their sides grow with the density: they shear where longer than 2 pi/k_m)
# and in stable boxes of side L mean free paths (2 pi/4 = 1.7 k_m at 0.85)
ED_EOS_ALPHA := 0.85
ED_EOS_N := 400
ED_EOS_L := 4
ED_EOS_TRANSIENT := 20
ED_EOS_CPP_quick := 200
ED_EOS_CPP_paper := 2000
# tradeoff: the error of f1 against CPU time (100 to 3.2 CPP collisions per
# particle), the rate against the cell width (CPP/50) and the rescaling interval (CPP)
ED_TRADEOFF_ALPHA := 0.85
ED_TRADEOFF_CPP_quick := 1000
ED_TRADEOFF_CPP_paper := 10000
# shear: RUNS realizations of three boxes to s = S_MAX
ED_SHEAR_ALPHA := 0.85
ED_SHEAR_S_MAX := 60
ED_SHEAR_RUNS_quick := 16
ED_SHEAR_RUNS_paper := 160
# scaling: measured collisions per size, loads per latency measurement
ED_SCALING_COLLISIONS_quick := 1e6
ED_SCALING_COLLISIONS_paper := 4e6
ED_SCALING_LOADS_quick := 1e6
ED_SCALING_LOADS_paper := 4e6
# modes: the elastic gas in a square box of side L mean free paths
ED_MODES_L := 4
ED_MODES_TRANSIENT := 20
ED_MODES_CPP_quick := 20000
ED_MODES_CPP_paper := 200000

# coverage: SEEDS runs to --target-error f1_minus_f2=E in the 2 x 1 box, each
# against a run LONGER times as long (Section @sec:ed-blocks, measuring the rule);
# the paper tier's is the full measurement (about 5 CPU minutes)
ED_COVERAGE_SEEDS_quick := 10
ED_COVERAGE_SEEDS_paper := 100
ED_COVERAGE_E_quick := 1e-2
ED_COVERAGE_E_paper := 5e-3
ED_COVERAGE_LONGER := 20

ED_FIG_series = --alpha $(ED_SERIES_ALPHA) --cooling-collisions-per-particle $(ED_SERIES_COOLING_CPP) \
  --transient $(ED_SERIES_TRANSIENT) --collisions-per-particle $(ED_SERIES_CPP_$(QUALITY))
ED_FIG_eos = --alpha $(ED_EOS_ALPHA) --N $(ED_EOS_N) --L $(ED_EOS_L) --transient $(ED_EOS_TRANSIENT) \
  --collisions-per-particle $(ED_EOS_CPP_$(QUALITY))
ED_FIG_tradeoff = --alpha $(ED_TRADEOFF_ALPHA) --collisions-per-particle $(ED_TRADEOFF_CPP_$(QUALITY))
ED_FIG_shear = --alpha $(ED_SHEAR_ALPHA) --s-max $(ED_SHEAR_S_MAX) --runs $(ED_SHEAR_RUNS_$(QUALITY))
ED_FIG_scaling = --collisions $(ED_SCALING_COLLISIONS_$(QUALITY)) --loads $(ED_SCALING_LOADS_$(QUALITY))
ED_FIG_modes = --L $(ED_MODES_L) --transient $(ED_MODES_TRANSIENT) --collisions-per-particle $(ED_MODES_CPP_$(QUALITY))
ED_FIG_coverage = --alpha 0.85 --transient 20 --seeds $(ED_COVERAGE_SEEDS_$(QUALITY)) --target $(ED_COVERAGE_E_$(QUALITY)) \
  --longer $(ED_COVERAGE_LONGER) --checks $(DATA)/checks/ed-target.tsv

$(DATA)/checks/ed.tsv: $(ED) | $(DATA)/checks
	$(ED) checks --quality $(QUALITY) --lengths $(ED_CHECKS_LENGTHS_$(QUALITY)) --out $@

$(DATA)/ed_%.tsv $(DATA)/gp/ed_%.gp &: $(ED) | $(DATA)/gp
	$(ED) figure --quality $(QUALITY) --name $* $(ED_FIG_$*) --out $(DATA)/ed_$*.tsv --gp $(DATA)/gp/ed_$*.gp --fig $(FIG)/ed_$*

# the coverage figure also writes its check table
$(DATA)/ed_coverage.tsv $(DATA)/gp/ed_coverage.gp $(DATA)/checks/ed-target.tsv &: $(ED) | $(DATA)/gp $(DATA)/checks
	$(ED) figure --quality $(QUALITY) --name coverage $(ED_FIG_coverage) --out $(DATA)/ed_coverage.tsv --gp $(DATA)/gp/ed_coverage.gp --fig $(FIG)/ed_coverage

# ---------------------------------------------------------------- bench
# Collisions per CPU second, ns per collision and peak memory for the benchmark
# sizes (ed bench, Section @sec:ed-cost): first one realization at a time, then two
# at once, as make -j2 runs the paper's realizations on this 2-core machine.
BENCH += bench-ed
.PHONY: bench-ed
bench-ed: $(ED)
	$(ED) bench
	$(ED) bench --parallel 2

# The paper-quality simulations (Figs. 1, 2 and the d = 3 test) are scheduled by
# chapters/07-reproduction.mk (make paper-data).

# chapters/06-ed.mk -- the figures, checks, benchmarks and paper data of chapter 6
# (event-driven simulation).  Included by the Makefile; $(B), $(DATA), $(FIG)
# and $(QUALITY) come from it.
ED := $(B)/bin/ed

ED_FIGS := ed_series ed_eos ed_tradeoff
FIGURES += $(patsubst %,$(FIG)/%.png,$(ED_FIGS))
CHECKS += $(DATA)/checks/ed.tsv

$(DATA)/checks/ed.tsv: $(ED) | $(DATA)/checks
	$(ED) checks --quality $(QUALITY) --out $@

$(DATA)/ed_%.tsv $(DATA)/gp/ed_%.gp &: $(ED) | $(DATA)/gp
	$(ED) figure --quality $(QUALITY) --name $* --out $(DATA)/ed_$*.tsv --gp $(DATA)/gp/ed_$*.gp --fig $(FIG)/ed_$*

# ---------------------------------------------------------------- bench
# Collisions per CPU second, ns per collision and peak memory for the sizes of
# the brief, at n sigma^d = 0.025, alpha = 1 and 0.85.  Each run is its own
# process (peak memory is per process) of about 2e6 collisions.
ED_BENCH_2 := 40:1 400:3.16227766 4000:10 40000:31.6227766
ED_BENCH_3 := 864:0.8143253 8788:1.7643715
BENCH += bench-ed
.PHONY: bench-ed
bench-ed: $(ED)
	@printf 'd\tN\talpha\tcollisions/s\tns/collision\tpeak RSS [kB]\tcrossings/collision\tcells/axis\n'
	@for a in 1 0.85; do \
	  for c in $(ED_BENCH_2); do n=$${c%%:*}; L=$${c#*:}; \
	    $(ED) --d 2 --alpha $$a --density 0.025 --L1 $$L --L2 $$L --transient 2 --collisions-per-particle $$((4000000 / n)) --seed 1 --progress 0 \
	    | awk -F '\t' -v a=$$a '{v[$$1]=$$2} END {printf "2\t%d\t%s\t%.3g\t%.0f\t%d\t%.2f\t%d\n", v["N"], a, v["collisions_per_second"], v["ns_per_collision"], v["peak_rss_kb"], v["crossings_per_collision"], v["cells1"]}'; \
	  done; \
	  for c in $(ED_BENCH_3); do n=$${c%%:*}; L=$${c#*:}; \
	    $(ED) --d 3 --alpha $$a --density 0.025 --L1 $$L --L2 $$L --L3 $$L --transient 2 --collisions-per-particle $$((4000000 / n)) --seed 1 --progress 0 \
	    | awk -F '\t' -v a=$$a '{v[$$1]=$$2} END {printf "3\t%d\t%s\t%.3g\t%.0f\t%d\t%.2f\t%d\n", v["N"], a, v["collisions_per_second"], v["ns_per_collision"], v["peak_rss_kb"], v["crossings_per_collision"], v["cells1"]}'; \
	  done; \
	done

# ---------------------------------------------------------------- paper data
# Fig. 1 / Fig. 2 of the paper: total forces f1, f2 on the walls against the
# horizontal side L1 at n sigma^2 = 0.025, for L2 = 1 and 2 and alpha = 1 and
# 0.85; ED_REAL realizations of ED_CPP collisions per particle after a transient
# of ED_TRANSIENT (Appendix D: 1e4 and 1e5).  Explicit target only:
#   make ed-paper-data [ED_REAL=10 ED_CPP=100000 ED_TRANSIENT=10000] -j2
# Each realization is its own make target (cached under data/paper/ed/), so
# make -j runs them in parallel and an interrupted build resumes.
ED_REAL ?= 10
ED_CPP ?= 100000
ED_TRANSIENT ?= 10000
ED_L1 := 0.5 0.75 1 1.25 1.5 1.75 2 2.5 3
ED_L2 := 1 2
ED_ALPHA := 1 0.85
ED_PD := data/paper/ed
ED_POINTS := $(foreach a,$(ED_ALPHA),$(foreach l2,$(ED_L2),$(foreach l1,$(ED_L1),a$(a)_L$(l1)x$(l2))))
ED_MERGED := $(patsubst %,$(ED_PD)/%.tsv,$(ED_POINTS))
ED_SEEDS := $(shell seq 1 $(ED_REAL))

.PHONY: ed-paper-data
ed-paper-data: $(ED_PD)/forces.tsv
	@echo "ed-paper-data: $(words $(ED_MERGED)) points, $(ED_REAL) realizations each, in $(ED_PD)/"

# one realization: a<alpha>_L<L1>x<L2>.r<seed>.tsv
$(ED_PD)/real/%.tsv: $(ED)
	@mkdir -p $(@D)
	p='$*'; a=$${p%%_L*}; a=$${a#a}; l=$${p#*_L}; l=$${l%%.r*}; seed=$${p##*.r}; \
	$(ED) --quality paper --d 2 --alpha $$a --density 0.025 --L1 $${l%%x*} --L2 $${l#*x} \
	  --transient $(ED_TRANSIENT) --collisions-per-particle $(ED_CPP) --seed $$seed --progress 0 --out $@ > /dev/null

define ed_point_rule
$(ED_PD)/$(1).tsv: $(foreach s,$(ED_SEEDS),$(ED_PD)/real/$(1).r$(s).tsv)
	$(ED) merge $$^ > $$@.tmp && mv $$@.tmp $$@
endef
$(foreach p,$(ED_POINTS),$(eval $(call ed_point_rule,$(p))))

$(ED_PD)/forces.tsv: $(ED_MERGED)
	@printf '# f1, f2 against L1: alpha, L1, L2, N, f1, f1_err, f2, f2_err, f1-f2, err, realizations\n' > $@.tmp
	@for f in $^; do awk -F '\t' '{v[$$1]=$$2} END {printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n", v["alpha"], v["L1"], v["L2"], v["N"], v["f1"], v["f1_err"], v["f2"], v["f2_err"], v["f1_minus_f2"], v["f1_minus_f2_err"], v["realizations"]}' $$f; done >> $@.tmp
	@mv $@.tmp $@

# The figure of the paper data (explicit: make ed-paper-figure [same variables]).
.PHONY: ed-paper-figure
ed-paper-figure: $(ED_PD)/forces.tsv $(ED)
	@mkdir -p $(ED_PD)/gp figures/paper
	$(ED) figure --quality paper --name forces --in $(ED_PD)/forces.tsv --out $(ED_PD)/ed_forces.tsv --gp $(ED_PD)/gp/ed_forces.gp --fig figures/paper/ed_forces
	$(GNUPLOT) $(ED_PD)/gp/ed_forces.gp
	@test -s figures/paper/ed_forces.png

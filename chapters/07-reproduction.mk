# chapters/07-reproduction.mk -- the simulations behind Figs. 1 and 2, the
# boxes beyond them (past eq:f1c's minimum, a second alpha), the structure
# factors of Section III and the d = 3 test, and the figures that compare them
# with the theory (chapter 7).  Every parameter of the runs is here; repro
# reads the box from each summary.
REPRO := $(B)/bin/repro
REP_ED := $(B)/bin/ed
REP_ALPHA := 0.85
REP_DENSITY := 0.025

REP_FIG1_L2 := 1 2
REP_FIG1_L1_quick := 0.5 1 1.5 2 3 4
REP_FIG1_L1_paper := 0.5 0.75 1 1.25 1.5 2 2.5 3 3.5 4
# beyond eq:f1c's minimum at L1 = 4.84 L2 (chapter 5), still stable at L2 = 1
REP_FIG1_BEYOND := 5 6
REP_FIG2_L_quick := 1 2 4
REP_FIG2_L_paper := 1 2 4
# a second alpha, L2 = 1: boxes stable there (2 pi / L1 > k_m(0.7) = 1.21 for L1 < 5.19)
REP_ALPHA2 := 0.7
REP_ALPHA2_L1 := 0.5 2 3 4
# the structure factors of Section III (ed --modes): boxes of Fig. 1, a large
# stable box whose lowest k is near k_m, the same box elastic, one d = 3 box
# |n_i| <= NMAX in 2D (the long waves of every rectangle of Fig. 1), 3 in the cube
REP_MODES_NMAX := 8
REP_MODES_NMAX_3D := 3
REP_3D_L := 1
REP_3D_L3_quick := 0.5 2
REP_3D_L3_paper := 0.5 1.5 2
REP_C_quick := 2000
REP_T_quick := 200
REP_C_paper := 100000
REP_T_paper := 10000
REP_SEEDS1_quick := 1 2
REP_SEEDS1_paper := 1 2 3 4
REP_SEEDS2_quick := 1
REP_SEEDS2_paper := 1 2
# d = 3 boxes: f3 - (f1 + f2)/2 to a standard error of 1e-4 (chapter 7)
REP_SEEDS3_quick := 1
REP_SEEDS3_paper := 1 2 3 4 5
# modes runs: measured collisions per particle
REP_CM_quick := 2000
REP_CM_paper := 100000
# d = 3: measured collisions per particle of the 1 x 1 x 1 box; a box of
# height L3 runs C3 / L3, the same number of collisions (and CPU time) per box
REP_C3_quick := 200
REP_C3_paper := 200000
REP_T3_quick := 20
REP_T3_paper := 1000
REP_C3M_quick := 500
REP_C3M_paper := 10000

REP_C := $(REP_C_$(QUALITY))
REP_T := $(REP_T_$(QUALITY))
REP_CM := $(REP_CM_$(QUALITY))
REP_C3 := $(REP_C3_$(QUALITY))
REP_T3 := $(REP_T3_$(QUALITY))
REP_C3M := $(REP_C3M_$(QUALITY))
REP_PARAMS := alpha=$(REP_ALPHA) density=$(REP_DENSITY) fig1_L1=[$(REP_FIG1_L1_$(QUALITY))] fig1_L2=[$(REP_FIG1_L2)] \
  beyond=[$(REP_FIG1_BEYOND)] alpha2=$(REP_ALPHA2) alpha2_L1=[$(REP_ALPHA2_L1)] modes_nmax=$(REP_MODES_NMAX)/$(REP_MODES_NMAX_3D) \
  fig2_L=[$(REP_FIG2_L_$(QUALITY))] L3d=$(REP_3D_L) L3=[$(REP_3D_L3_$(QUALITY))] C=$(REP_C) T=$(REP_T) CM=$(REP_CM) \
  C3=$(REP_C3)/L3 T3=$(REP_T3) C3M=$(REP_C3M) seeds1=[$(REP_SEEDS1_$(QUALITY))] seeds2=[$(REP_SEEDS2_$(QUALITY))] seeds3=[$(REP_SEEDS3_$(QUALITY))]

# At paper quality the summaries are committed: make figures uses them, after
# checking the manifest; only make paper-data runs the simulations again.
REP_FROZEN :=
ifeq ($(QUALITY),paper)
ifeq ($(filter paper-data%,$(MAKECMDGOALS)),)
REP_FROZEN := 1
endif
endif

REP_SUMMARIES_fig1 :=
REP_SUMMARIES_fig2 :=
REP_SUMMARIES_alpha2 :=
REP_SUMMARIES_modes :=
REP_SUMMARIES_box3d :=

# rep_box FIG NAME SEEDS ED-ARGUMENTS [NMAX]: the realizations of one box and
# their merge, ed/FIG/NAME.tsv; with NMAX also the structure factors at
# |n_i| <= NMAX (ed --modes), merged into ed/FIG/k/NAME.tsv.
define rep_box
REP_SUMMARIES_$(1) += $(DATA)/ed/$(1)/$(2).tsv $(if $(5),$(DATA)/ed/$(1)/k/$(2).tsv)
ifeq ($(REP_FROZEN),)
$(foreach s,$(3),$(DATA)/ed/$(1)/runs/$(2)_s$(s).tsv): $(DATA)/ed/$(1)/runs/$(2)_s%.tsv: $(REP_ED)
	@mkdir -p $$(@D)/k
	$(REP_ED) $(4) --seed $$* --quality $(QUALITY) --progress 0 $(if $(5),--modes-nmax $(5) --modes $$(@D)/k/$(2)_s$$*.tsv) --out $$@ > /dev/null
$(DATA)/ed/$(1)/$(2).tsv $(if $(5),$(DATA)/ed/$(1)/k/$(2).tsv) &: $(foreach s,$(3),$(DATA)/ed/$(1)/runs/$(2)_s$(s).tsv)
	@mkdir -p $(DATA)/ed/$(1)/k
	$(REP_ED) merge $$^ > $(DATA)/ed/$(1)/$(2).tsv.tmp && mv $(DATA)/ed/$(1)/$(2).tsv.tmp $(DATA)/ed/$(1)/$(2).tsv
	$(if $(5),$(REP_ED) merge $(foreach s,$(3),$(DATA)/ed/$(1)/runs/k/$(2)_s$(s).tsv) > $(DATA)/ed/$(1)/k/$(2).tsv.tmp && mv $(DATA)/ed/$(1)/k/$(2).tsv.tmp $(DATA)/ed/$(1)/k/$(2).tsv)
endif
endef

REP_2D = --d 2 --alpha $(1) --density $(REP_DENSITY) --L1 $(2) --L2 $(3) --collisions-per-particle $(4) --transient $(REP_T)
$(foreach h,$(REP_FIG1_L2),$(foreach l,$(sort $(REP_FIG1_L1_$(QUALITY)) $(h)),\
  $(eval $(call rep_box,fig1,a$(REP_ALPHA)_$(l)x$(h),$(REP_SEEDS1_$(QUALITY)),$(call REP_2D,$(REP_ALPHA),$(l),$(h),$(REP_C)),$(REP_MODES_NMAX)))))
$(foreach l,$(REP_FIG1_BEYOND),\
  $(eval $(call rep_box,fig1,a$(REP_ALPHA)_$(l)x1,$(REP_SEEDS1_$(QUALITY)),$(call REP_2D,$(REP_ALPHA),$(l),1,$(REP_C)),$(REP_MODES_NMAX))))
$(foreach l,$(sort $(REP_ALPHA2_L1) 1),\
  $(eval $(call rep_box,alpha2,a$(REP_ALPHA2)_$(l)x1,$(REP_SEEDS1_$(QUALITY)),$(call REP_2D,$(REP_ALPHA2),$(l),1,$(REP_C)),$(REP_MODES_NMAX))))
$(foreach a,1 $(REP_ALPHA),$(foreach l,$(REP_FIG2_L_$(QUALITY)),\
  $(eval $(call rep_box,fig2,a$(a)_$(l)x$(l),$(REP_SEEDS2_$(QUALITY)),$(call REP_2D,$(a),$(l),$(l),$(REP_C))))\
  $(eval $(call rep_box,fig2,a$(a)_$(shell awk "BEGIN { print 2 * $(l) }")x$(l),$(REP_SEEDS2_$(QUALITY)),$(call REP_2D,$(a),$(shell awk "BEGIN { print 2 * $(l) }"),$(l),$(REP_C))))))
$(eval $(call rep_box,modes,a$(REP_ALPHA)_6x6,$(REP_SEEDS2_$(QUALITY)),$(call REP_2D,$(REP_ALPHA),6,6,$(REP_CM)),$(REP_MODES_NMAX)))
$(eval $(call rep_box,modes,a1_6x6,$(REP_SEEDS2_$(QUALITY)),$(call REP_2D,1,6,6,$(REP_CM)),$(REP_MODES_NMAX)))
$(eval $(call rep_box,modes,a$(REP_ALPHA)_1x1x1,$(REP_SEEDS2_$(QUALITY)),\
  --d 3 --alpha $(REP_ALPHA) --density $(REP_DENSITY) --L1 1 --L2 1 --L3 1 --collisions-per-particle $(REP_C3M) --transient $(REP_T3),$(REP_MODES_NMAX_3D)))
$(foreach l,$(sort $(REP_3D_L3_$(QUALITY)) $(REP_3D_L)),\
  $(eval $(call rep_box,box3d,a$(REP_ALPHA)_$(REP_3D_L)x$(REP_3D_L)x$(l),$(REP_SEEDS3_$(QUALITY)),\
    --d 3 --alpha $(REP_ALPHA) --density $(REP_DENSITY) --L1 $(REP_3D_L) --L2 $(REP_3D_L) --L3 $(l) \
    --collisions-per-particle $(shell awk "BEGIN { printf \"%d\", $(REP_C3) / $(l) + 0.5 }") --transient $(REP_T3))))

# The validity map (Section @sec:rep-validity): at each alpha the rectangles
# L1 x 1 whose lowest wave number 2 pi / L1 is 1.3, 2 and 3 times k_m(alpha)
# (eq:km; L1 to three digits, row rep.valid.ratio checks the multiples), and the
# square control, with the structure factors.
REP_VALID_ALPHAS := 0.7 0.8 0.85 0.9 0.95
REP_VALID_L1_0.7 := 3.99 2.59 1.73
REP_VALID_L1_0.8 := 4.71 3.06 2.04
REP_VALID_L1_0.85 := 5.33 3.47 2.31
REP_VALID_L1_0.9 := 6.4 4.16 2.77
REP_VALID_L1_0.95 := 8.84 5.75 3.83
REP_VALID_MULTIPLES := 1.3 2 3
REP_CV_quick := 4000
REP_CV_paper := 200000
REP_CV := $(REP_CV_$(QUALITY))
REP_SEEDSV_quick := 1
REP_SEEDSV_paper := 1 2 3 4
# The density series (Section @sec:rep-density): the same boxes in mean free
# paths at alpha = 0.85 and half and a quarter of Fig. 1's density (N doubles
# each time); the collisions per particle grow with N so that N f^(c) keeps
# its relative error (cost ~ N^2).  Fig. 1's own runs are the first density.
REP_DENS_N := 0.0125 0.00625
REP_DENS_L1 := 1 3 4 6
REP_CD_0.0125_quick := 3000
REP_CD_0.00625_quick := 4000
REP_CD_0.0125_paper := 100000
REP_CD_0.00625_paper := 200000
REP_SEEDSD_quick := 1
REP_SEEDSD_paper := 1 2 3 4
# The cutoff study (Section @sec:rep-measured): three boxes of Fig. 1 again with
# |n_i| <= 16, so that the isotropic sums reach twice the k of Fig. 1's runs.
REP_KC_L1 := 2 4 6
REP_KC_NMAX := 16
REP_2DN = --d 2 --alpha $(1) --density $(5) --L1 $(2) --L2 $(3) --collisions-per-particle $(4) --transient $(REP_T)
$(foreach a,$(REP_VALID_ALPHAS),$(foreach l,1 $(REP_VALID_L1_$(a)),\
  $(eval $(call rep_box,valid/a$(a),a$(a)_$(l)x1,$(REP_SEEDSV_$(QUALITY)),$(call REP_2D,$(a),$(l),1,$(REP_CV)),$(REP_MODES_NMAX)))))
$(foreach l,$(REP_KC_L1),\
  $(eval $(call rep_box,kc16,a$(REP_ALPHA)_$(l)x1,$(REP_SEEDS1_$(QUALITY)),$(call REP_2D,$(REP_ALPHA),$(l),1,$(REP_C)),$(REP_KC_NMAX))))
$(foreach n,$(REP_DENS_N),$(foreach l,$(REP_DENS_L1),\
  $(eval $(call rep_box,dens/n$(n),a$(REP_ALPHA)_$(l)x1,$(REP_SEEDSD_$(QUALITY)),$(call REP_2DN,$(REP_ALPHA),$(l),1,$(REP_CD_$(n)_$(QUALITY)),$(n)),$(REP_MODES_NMAX)))))

REP_PARAMS += valid=[$(foreach a,$(REP_VALID_ALPHAS),$(a):$(REP_VALID_L1_$(a)))] CV=$(REP_CV) seedsV=[$(REP_SEEDSV_$(QUALITY))] \
  dens=[$(foreach n,$(REP_DENS_N),$(n):$(REP_CD_$(n)_$(QUALITY)))] dens_L1=[$(REP_DENS_L1)] seedsD=[$(REP_SEEDSD_$(QUALITY))] kc16=[$(REP_KC_L1)]/$(REP_KC_NMAX)
REP_SUMMARIES_valid := $(foreach a,$(REP_VALID_ALPHAS),$(REP_SUMMARIES_valid/a$(a)))

REP_SUMMARIES_dens := $(foreach n,$(REP_DENS_N),$(REP_SUMMARIES_dens/n$(n)))
REP_ALL_SUMMARIES := $(REP_SUMMARIES_fig1) $(REP_SUMMARIES_fig2) $(REP_SUMMARIES_alpha2) $(REP_SUMMARIES_modes) $(REP_SUMMARIES_box3d) $(REP_SUMMARIES_valid) $(REP_SUMMARIES_kc16) $(REP_SUMMARIES_dens)
REP_MANIFEST := $(DATA)/ed/MANIFEST

ifeq ($(REP_FROZEN),1)
# The committed summaries, checked against the manifest before any use.
REP_VERIFIED := $(B)/repro-paper-verified
$(REP_VERIFIED): $(REP_MANIFEST) $(REP_ALL_SUMMARIES)
	@test "$$(sed -n 's/^# params: //p' $(REP_MANIFEST))" = "$(strip $(REP_PARAMS))" || \
	  { echo "repro: $(REP_MANIFEST) was made with other parameters than chapters/07-reproduction.mk; run make paper-data" >&2; exit 1; }
	@grep -v '^#' $(REP_MANIFEST) | sha256sum -c --quiet - || \
	  { echo "repro: the paper summaries do not match $(REP_MANIFEST); run make paper-data" >&2; exit 1; }
	@mkdir -p $(@D) && touch $@
$(DATA)/ed/%.tsv:
	@echo "repro: $@ is missing: the paper-quality simulations are committed, and rebuilt only by make paper-data" >&2; exit 1
$(REP_MANIFEST):
	@echo "repro: $@ is missing: the paper-quality simulations are committed, and rebuilt only by make paper-data" >&2; exit 1
else
REP_VERIFIED :=
endif

# the folders whose runs measured the structure factors (colon-separated for repro)
REP_MODES_DIRS := $(DATA)/ed/fig1:$(DATA)/ed/alpha2:$(DATA)/ed/modes
REP_EMPTY :=
REP_SPACE := $(REP_EMPTY) $(REP_EMPTY)
rep_join = $(subst $(REP_SPACE),:,$(strip $(1)))
REP_VALID_DIRS := $(call rep_join,$(foreach a,$(REP_VALID_ALPHAS),$(DATA)/ed/valid/a$(a)))
REP_DENS_DIRS := $(call rep_join,$(foreach n,$(REP_DENS_N),$(DATA)/ed/dens/n$(n)))
REP_FIGS := repro_fig1 repro_fig2 repro_alpha2 repro_split repro_modes repro_box3d repro_cost repro_measured repro_validity repro_density
FIGURES += $(patsubst %,$(FIG)/%.png,$(REP_FIGS))
CHECKS += $(DATA)/checks/repro.tsv

$(DATA)/repro_fig1.tsv $(DATA)/gp/repro_fig1.gp &: $(REPRO) $(REP_SUMMARIES_fig1) $(REP_VERIFIED) | $(DATA)/gp
	$(REPRO) fig1 --quality $(QUALITY) --dir $(DATA)/ed/fig1 --n $(if $(filter paper,$(QUALITY)),71,36) \
	  --out $(DATA)/repro_fig1.tsv --gp $(DATA)/gp/repro_fig1.gp --fig $(FIG)/repro_fig1
$(DATA)/repro_alpha2.tsv $(DATA)/gp/repro_alpha2.gp &: $(REPRO) $(REP_SUMMARIES_alpha2) $(REP_VERIFIED) | $(DATA)/gp
	$(REPRO) fig1 --quality $(QUALITY) --dir $(DATA)/ed/alpha2 --alpha $(REP_ALPHA2) --n $(if $(filter paper,$(QUALITY)),71,36) \
	  --out $(DATA)/repro_alpha2.tsv --gp $(DATA)/gp/repro_alpha2.gp --fig $(FIG)/repro_alpha2
$(DATA)/repro_split.tsv $(DATA)/gp/repro_split.gp &: $(REPRO) $(REP_SUMMARIES_fig1) $(REP_SUMMARIES_alpha2) $(REP_SUMMARIES_modes) $(REP_VERIFIED) | $(DATA)/gp
	$(REPRO) split --quality $(QUALITY) --dir $(REP_MODES_DIRS) \
	  --out $(DATA)/repro_split.tsv --gp $(DATA)/gp/repro_split.gp --fig $(FIG)/repro_split
$(DATA)/repro_modes.tsv $(DATA)/gp/repro_modes.gp &: $(REPRO) $(REP_SUMMARIES_fig1) $(REP_SUMMARIES_alpha2) $(REP_SUMMARIES_modes) $(REP_VERIFIED) | $(DATA)/gp
	$(REPRO) modes --quality $(QUALITY) --dir $(REP_MODES_DIRS) \
	  --out $(DATA)/repro_modes.tsv --gp $(DATA)/gp/repro_modes.gp --fig $(FIG)/repro_modes
$(DATA)/repro_fig2.tsv $(DATA)/gp/repro_fig2.gp &: $(REPRO) $(REP_SUMMARIES_fig2) $(REP_VERIFIED) | $(DATA)/gp
	$(REPRO) fig2 --quality $(QUALITY) --dir $(DATA)/ed/fig2 --out $(DATA)/repro_fig2.tsv --gp $(DATA)/gp/repro_fig2.gp --fig $(FIG)/repro_fig2
$(DATA)/repro_box3d.tsv $(DATA)/gp/repro_box3d.gp &: $(REPRO) $(REP_SUMMARIES_box3d) $(REP_VERIFIED) | $(DATA)/gp
	$(REPRO) box3d --quality $(QUALITY) --dir $(DATA)/ed/box3d --out $(DATA)/repro_box3d.tsv --gp $(DATA)/gp/repro_box3d.gp --fig $(FIG)/repro_box3d
$(DATA)/repro_cost.tsv $(DATA)/gp/repro_cost.gp &: $(REPRO) $(REP_SUMMARIES_fig1) $(REP_VERIFIED) | $(DATA)/gp
	$(REPRO) cost --quality $(QUALITY) --dir $(DATA)/ed/fig1/runs --out $(DATA)/repro_cost.tsv --gp $(DATA)/gp/repro_cost.gp --fig $(FIG)/repro_cost
$(DATA)/repro_measured.tsv $(DATA)/gp/repro_measured.gp &: $(REPRO) $(REP_SUMMARIES_fig1) $(REP_VERIFIED) | $(DATA)/gp
	$(REPRO) measured-kc --quality $(QUALITY) --dir $(DATA)/ed/fig1 \
	  --out $(DATA)/repro_measured.tsv --gp $(DATA)/gp/repro_measured.gp --fig $(FIG)/repro_measured
$(DATA)/repro_validity.tsv $(DATA)/gp/repro_validity.gp &: $(REPRO) $(REP_SUMMARIES_valid) $(REP_VERIFIED) | $(DATA)/gp
	$(REPRO) validity --quality $(QUALITY) --dir $(REP_VALID_DIRS) \
	  --out $(DATA)/repro_validity.tsv --gp $(DATA)/gp/repro_validity.gp --fig $(FIG)/repro_validity
$(DATA)/repro_density.tsv $(DATA)/gp/repro_density.gp &: $(REPRO) $(REP_SUMMARIES_fig1) $(REP_SUMMARIES_dens) $(REP_VERIFIED) | $(DATA)/gp
	$(REPRO) density --quality $(QUALITY) --dir $(DATA)/ed/fig1:$(REP_DENS_DIRS) \
	  --out $(DATA)/repro_density.tsv --gp $(DATA)/gp/repro_density.gp --fig $(FIG)/repro_density
$(DATA)/checks/repro.tsv: $(REPRO) $(REP_ALL_SUMMARIES) $(REP_VERIFIED) | $(DATA)/checks
	$(REPRO) checks --quality $(QUALITY) --fig1 $(DATA)/ed/fig1 --fig2 $(DATA)/ed/fig2 --alpha2 $(DATA)/ed/alpha2 \
	  --modes $(REP_MODES_DIRS) --box3d $(DATA)/ed/box3d --valid $(REP_VALID_DIRS) --kc16 $(DATA)/ed/kc16 --dens $(REP_DENS_DIRS) --out $@

# make paper-data: the only target that runs the paper-quality simulations
# (chapter 7, Section @sec:rep-cost gives the cost of each part; make -j2 paper-data),
# then writes the manifest with the revisions of ed that wrote the runs.
.PHONY: paper-data
paper-data:
	$(MAKE) QUALITY=paper paper-data-runs
	$(MAKE) QUALITY=paper figures
ifeq ($(QUALITY),paper)
# one part of the tier (make -j2 QUALITY=paper paper-data-valid, paper-data-kc16, paper-data-dens); paper-data-runs then writes the manifest
.PHONY: paper-data-valid paper-data-dens paper-data-kc16
paper-data-valid: $(REP_SUMMARIES_valid)
paper-data-kc16: $(REP_SUMMARIES_kc16)
paper-data-dens: $(REP_SUMMARIES_dens)
.PHONY: paper-data-runs
paper-data-runs: $(REP_ALL_SUMMARIES)
	@{ echo "# params: $(strip $(REP_PARAMS))"; \
	   echo "# ed revision: $$(sed -n 's/^# revision: //p' $(DATA)/ed/*/runs/*.tsv $(DATA)/ed/*/*/runs/*.tsv | sort -u | paste -sd' ')"; \
	   sha256sum $(REP_ALL_SUMMARIES); } > $(REP_MANIFEST).tmp
	@mv $(REP_MANIFEST).tmp $(REP_MANIFEST)
	@echo "paper-data: $(words $(REP_ALL_SUMMARIES)) summaries and $(REP_MANIFEST) written"
endif
# make paper-data-adopt: in a fresh clone every committed summary is older
# than the ed just built and the command stamps just written, so make would
# run the whole tier again.  This marks the committed runs and merges current
# (touch, in make's order) where the manifest's parameters are this file's
# and a merged summary's checksum is the manifest's (its box's realizations
# with it; the manifest's paths read under this DATA); a missing or changed
# box is left to make paper-data or tools/ed/submit-tier.sh.  It trusts that this build of ed computes what the
# one the manifest names did: tests/test-slurm.sh reruns a box to check it.
.PHONY: paper-data-adopt
ifeq ($(QUALITY),paper)
paper-data-adopt:
	@test "$$(sed -n 's/^# params: //p' $(REP_MANIFEST))" = "$(strip $(REP_PARAMS))" || \
	  { echo "paper-data-adopt: $(REP_MANIFEST) was made with other parameters than chapters/07-reproduction.mk: nothing adopted" >&2; exit 1; }
	@rm -f $(B)/adopt.jobs && SCHED_JOBS=$(B)/adopt.jobs $(MAKE) --no-print-directory -s QUALITY=paper paper-data-jobs
	@ok=$$(grep -v '^#' $(REP_MANIFEST) | sed 's|  .*/ed/|  $(DATA)/ed/|' | { sha256sum -c 2> /dev/null || :; } | sed -n 's/: OK$$//p'); runs=""; \
	for f in $$ok; do case $$f in */k/*) continue ;; esac; b=$${f##*/}; b=$${b%.tsv}; \
	  runs="$$runs $$(ls $${f%/*}/runs/$${b}_s*.tsv $${f%/*}/runs/k/$${b}_s*.tsv 2> /dev/null || :)"; done; \
	[ -z "$$ok" ] || touch $$runs $$ok; \
	echo "paper-data-adopt: $$(echo $$ok | wc -w) of $(words $(REP_ALL_SUMMARIES)) summaries match $(REP_MANIFEST), marked current with their $$(echo $$runs | wc -w) realization files"
else
paper-data-adopt:
	@$(MAKE) --no-print-directory QUALITY=paper paper-data-adopt
endif
CHECK_TAP += tests/test-report.sh
CHECK_TAP += tests/test-repro-measured.sh
CHECK_TAP += tests/test-tiers.sh
# Command stamps (Makefile, "parameters"): none for the committed summaries; paper-data-runs defines the runs' rules.
WB_UNSTAMPED += $(if $(REP_FROZEN),$(DATA)/ed/%)
WB_RECORD_GOALS += paper-data-runs

# make plan ERR=5e-4 [QUALITY=paper]: the price of that error for every simulation
# of the tier's figures, before anything runs (repro plan, Section @sec:rep-cost).
.PHONY: plan
plan: $(REPRO)
	@test -n "$(ERR)" || { echo "make plan: give the target error, e.g. make plan ERR=5e-4" >&2; exit 2; }
	$(REPRO) plan --tier $(QUALITY) --target-error $(ERR)
CHECK_TAP += tests/test-repro-plan.sh

# make figures ERR=E (quick tier): the figures of Figs. 1 and 2, the second
# alpha and the 3D boxes again, every realization run to a target error
# (ed --target-error, Section @sec:rep-cost) so that the merged point has the
# error E on the quantity its figure plots: f1^(c) = (f1 - f2)/2 (target
# 2 E sqrt(R) on f1_minus_f2 for R realizations), f1 (E sqrt(R)), f3^(c) =
# (2/3) f3_minus_f12 (1.5 E sqrt(R)).  The price comes first: repro plan of
# the tier's own runs (made as usual), printed for these boxes; each run's
# ceiling is REP_ERR_SAFETY times its planned collisions per particle, so a
# run never runs away (a ceiling reached: exit 3 of ed, accepted, and said
# by the summaries and the figure).  Everything goes to data/quick/errE/,
# figures/quick/errE/: the quick tier itself stays as it is.
REP_ERR_SAFETY := 3
ifneq ($(ERR),)
REP_ERR_OK := $(if $(or $(findstring ',$(ERR)),$(word 2,$(ERR))),0,$(shell awk -v e='$(ERR)' 'BEGIN { print (e ~ /^[+]?([0-9]+[.]?[0-9]*|[.][0-9]+)([eE][-+]?[0-9]+)?$$/ && e + 0 > 0 && e + 0 <= 1000) ? 1 : 0 }'))
ifneq ($(REP_ERR_OK),1)
$(error ERR=$(ERR) is outside the valid range 0 < ERR <= 1000: the target error of each figure's quantity, for example make figures ERR=5e-4)
endif
ifeq ($(QUALITY),quick)
REP_ERR_DIR := $(DATA)/err$(ERR)
REP_ERR_GP := $(DATA)/gp/err$(ERR)
REP_ERR_FIG := $(FIG)/err$(ERR)
rep_err_each = $(shell awk 'BEGIN { printf "%.6g", $(1) * $(ERR) * sqrt($(words $(2))) }')
REP_ERR_E1 := $(call rep_err_each,2,$(REP_SEEDS1_quick))
REP_ERR_E2 := $(call rep_err_each,1,$(REP_SEEDS2_quick))
REP_ERR_E3 := $(call rep_err_each,1.5,$(REP_SEEDS3_quick))

# rep_box_err GROUP NAME SEEDS ED-ARGUMENTS ESTIMATE E' QUANTITY: the
# realizations of one box to the target E' on ESTIMATE each, and their merge,
# errE/ed/GROUP/NAME.tsv, headed by the target E on QUANTITY.
define rep_box_err
REP_ERR_SUMMARIES_$(1) += $(REP_ERR_DIR)/ed/$(1)/$(2).tsv
$(foreach s,$(3),$(REP_ERR_DIR)/ed/$(1)/runs/$(2)_s$(s).tsv): $(REP_ERR_DIR)/ed/$(1)/runs/$(2)_s%.tsv: $(REP_ED) $(REP_ERR_DIR)/plan.tsv
	@mkdir -p $$(@D)
	c=$$$$(awk -F '\t' '$$$$1 == "$(1)" && $$$$2 == "$(2)" { printf "%.0f", $(REP_ERR_SAFETY) * $$$$8 }' $(REP_ERR_DIR)/plan.tsv); \
	test -n "$$$$c" || { echo "make figures ERR=$(ERR): $(1)/$(2) is not in $(REP_ERR_DIR)/plan.tsv" >&2; exit 1; }; \
	$(REP_ED) $(4) --target-error $(5)=$(6) --collisions-per-particle $$$$c --seed $$* --quality $(QUALITY) --progress 0 --out $$@ > /dev/null || test $$$$? = 3
$(REP_ERR_DIR)/ed/$(1)/$(2).tsv: $(foreach s,$(3),$(REP_ERR_DIR)/ed/$(1)/runs/$(2)_s$(s).tsv)
	{ echo "# target error: $(ERR) ($(7), merged over $(words $(3)) realizations; make figures ERR=$(ERR))"; $(REP_ED) merge $$^; } > $$@.tmp && mv $$@.tmp $$@
endef

REP_ERR_Q1 := f1^(c) = (f1 - f2)/2
REP_2DE = --d 2 --alpha $(1) --density $(REP_DENSITY) --L1 $(2) --L2 $(3) --transient $(REP_T)
$(foreach h,$(REP_FIG1_L2),$(foreach l,$(sort $(REP_FIG1_L1_quick) $(h)),\
  $(eval $(call rep_box_err,fig1,a$(REP_ALPHA)_$(l)x$(h),$(REP_SEEDS1_quick),$(call REP_2DE,$(REP_ALPHA),$(l),$(h)),f1_minus_f2,$(REP_ERR_E1),$(REP_ERR_Q1)))))
$(foreach l,$(REP_FIG1_BEYOND),\
  $(eval $(call rep_box_err,fig1,a$(REP_ALPHA)_$(l)x1,$(REP_SEEDS1_quick),$(call REP_2DE,$(REP_ALPHA),$(l),1),f1_minus_f2,$(REP_ERR_E1),$(REP_ERR_Q1))))
$(foreach l,$(sort $(REP_ALPHA2_L1) 1),\
  $(eval $(call rep_box_err,alpha2,a$(REP_ALPHA2)_$(l)x1,$(REP_SEEDS1_quick),$(call REP_2DE,$(REP_ALPHA2),$(l),1),f1_minus_f2,$(REP_ERR_E1),$(REP_ERR_Q1))))
$(foreach a,1 $(REP_ALPHA),$(foreach l,$(REP_FIG2_L_quick),\
  $(eval $(call rep_box_err,fig2,a$(a)_$(l)x$(l),$(REP_SEEDS2_quick),$(call REP_2DE,$(a),$(l),$(l)),f1,$(REP_ERR_E2),f1))\
  $(eval $(call rep_box_err,fig2,a$(a)_$(shell awk "BEGIN { print 2 * $(l) }")x$(l),$(REP_SEEDS2_quick),$(call REP_2DE,$(a),$(shell awk "BEGIN { print 2 * $(l) }"),$(l)),f1,$(REP_ERR_E2),f1))))
$(foreach l,$(sort $(REP_3D_L3_quick) $(REP_3D_L)),\
  $(eval $(call rep_box_err,box3d,a$(REP_ALPHA)_$(REP_3D_L)x$(REP_3D_L)x$(l),$(REP_SEEDS3_quick),\
    --d 3 --alpha $(REP_ALPHA) --density $(REP_DENSITY) --L1 $(REP_3D_L) --L2 $(REP_3D_L) --L3 $(l) --transient $(REP_T3),\
    f3_minus_f12,$(REP_ERR_E3),f3^(c) = (2/3) (f3 - (f1 + f2)/2))))

# The price first: the plan of the tier's own runs, for these boxes.
REP_ERR_GROUPS := fig1 fig2 alpha2 box3d
$(REP_ERR_DIR)/plan.tsv: $(REPRO) $(foreach g,$(REP_ERR_GROUPS),$(REP_SUMMARIES_$(g)))
	@mkdir -p $(@D)
	$(REPRO) plan --tier quick --ed $(DATA)/ed --target-error $(ERR) --out $@ > /dev/null
	@awk -F '\t' '!/^#/ && $$1 ~ /^($(subst $(REP_SPACE),|,$(REP_ERR_GROUPS)))$$/ { n++; t += $$9; printf "  %s/%s: %d x %.0f collisions per particle, %.3g CPU minutes\n", $$1, $$2, $$4, $$8, $$9 } \
	  END { printf "make figures ERR=$(ERR): %d boxes to an error $(ERR), about %.3g CPU minutes at the speed of the quick runs (each run stops at its target, at most %g x its price)\n", n, t, $(REP_ERR_SAFETY) }' $@

$(REP_ERR_DIR)/repro_fig1.tsv $(REP_ERR_GP)/repro_fig1.gp &: $(REPRO) $(REP_ERR_SUMMARIES_fig1)
	@mkdir -p $(REP_ERR_GP) $(REP_ERR_FIG)
	$(REPRO) fig1 --quality $(QUALITY) --dir $(REP_ERR_DIR)/ed/fig1 --n 36 --out $(REP_ERR_DIR)/repro_fig1.tsv --gp $(REP_ERR_GP)/repro_fig1.gp --fig $(REP_ERR_FIG)/repro_fig1
$(REP_ERR_DIR)/repro_alpha2.tsv $(REP_ERR_GP)/repro_alpha2.gp &: $(REPRO) $(REP_ERR_SUMMARIES_alpha2)
	@mkdir -p $(REP_ERR_GP) $(REP_ERR_FIG)
	$(REPRO) fig1 --quality $(QUALITY) --dir $(REP_ERR_DIR)/ed/alpha2 --alpha $(REP_ALPHA2) --n 36 --out $(REP_ERR_DIR)/repro_alpha2.tsv --gp $(REP_ERR_GP)/repro_alpha2.gp --fig $(REP_ERR_FIG)/repro_alpha2
$(REP_ERR_DIR)/repro_fig2.tsv $(REP_ERR_GP)/repro_fig2.gp &: $(REPRO) $(REP_ERR_SUMMARIES_fig2)
	@mkdir -p $(REP_ERR_GP) $(REP_ERR_FIG)
	$(REPRO) fig2 --quality $(QUALITY) --dir $(REP_ERR_DIR)/ed/fig2 --out $(REP_ERR_DIR)/repro_fig2.tsv --gp $(REP_ERR_GP)/repro_fig2.gp --fig $(REP_ERR_FIG)/repro_fig2
$(REP_ERR_DIR)/repro_box3d.tsv $(REP_ERR_GP)/repro_box3d.gp &: $(REPRO) $(REP_ERR_SUMMARIES_box3d)
	@mkdir -p $(REP_ERR_GP) $(REP_ERR_FIG)
	$(REPRO) box3d --quality $(QUALITY) --dir $(REP_ERR_DIR)/ed/box3d --out $(REP_ERR_DIR)/repro_box3d.tsv --gp $(REP_ERR_GP)/repro_box3d.gp --fig $(REP_ERR_FIG)/repro_box3d
FIGURES += $(patsubst %,$(REP_ERR_FIG)/repro_%.png,fig1 alpha2 fig2 box3d)
else ifneq ($(filter figures,$(or $(MAKECMDGOALS),all)),)
$(error ERR=$(ERR) with QUALITY=$(QUALITY): make figures ERR=E runs the quick tier to a target; the paper tier's runs are remade only by make paper-data (make plan ERR=$(ERR) QUALITY=paper prices them))
endif
endif
CHECK_TAP += tests/test-figures-err.sh

# chapters/01-hcs.mk -- the figures and checks of chapter 1 (the HCS).
# Included by the Makefile; $(B), $(DATA), $(FIG) and $(QUALITY) come from it.
HCS := $(B)/bin/hcs
HCS_N_quick := 400
HCS_N_paper := 4000
HCS_N := $(HCS_N_$(QUALITY))

HCS_FIGS := hcs_coefficients_d2 hcs_coefficients_d3 hcs_cancellation hcs_cooling hcs_physical
FIGURES += $(patsubst %,$(FIG)/%.png,$(HCS_FIGS))
CHECKS += $(DATA)/checks/hcs.tsv

$(DATA)/hcs_coefficients_d%.tsv $(DATA)/gp/hcs_coefficients_d%.gp &: $(HCS) | $(DATA)/gp
	$(HCS) scan --quality $(QUALITY) --d $* --n $(HCS_N) --out $(DATA)/hcs_coefficients_d$*.tsv \
	  --gp $(DATA)/gp/hcs_coefficients_d$*.gp --fig $(FIG)/hcs_coefficients_d$*

$(DATA)/hcs_%.tsv $(DATA)/gp/hcs_%.gp &: $(HCS) | $(DATA)/gp
	$(HCS) $* --quality $(QUALITY) --n $(if $(filter physical,$*),$(HCS_N),$(if $(filter paper,$(QUALITY)),100,20)) \
	  --out $(DATA)/hcs_$*.tsv --gp $(DATA)/gp/hcs_$*.gp --fig $(FIG)/hcs_$*

$(DATA)/checks/hcs.tsv: $(HCS) | $(DATA)/checks
	$(HCS) checks --quality $(QUALITY) --out $@

# The precision map (Section sec:hcs-precision): every output of hcs coefficients
# against the MPFR reference of tests/mpref.c, a check table and a figure.
FIGURES += $(FIG)/hcs_precision.png
CHECKS += $(DATA)/checks/hcs_precision.tsv
$(DATA)/hcs_precision.tsv $(DATA)/gp/hcs_precision.gp $(DATA)/checks/hcs_precision.tsv &: $(MPMAP)hcs | $(DATA)/gp $(DATA)/checks
	$(MPMAP)hcs --quality $(QUALITY) --checks $(DATA)/checks/hcs_precision.tsv --out $(DATA)/hcs_precision.tsv \
	  --gp $(DATA)/gp/hcs_precision.gp --fig $(FIG)/hcs_precision

BENCH += bench-hcs
.PHONY: bench-hcs
bench-hcs: $(HCS)
	$(HCS) bench

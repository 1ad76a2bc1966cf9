# chapters/04-weak.mk -- the figures and checks of chapter 4 (weak dissipation, cost).
WEAK := $(B)/bin/weak
WK_N_quick := 40
WK_N_paper := 200
WK_CALLS_quick := 20000
WK_CALLS_paper := 1000000

FIGURES += $(patsubst %,$(FIG)/%.png,wk_maps_d2 wk_maps_d3 wk_limit wk_cost)
CHECKS += $(DATA)/checks/weak.tsv

$(DATA)/wk_maps_d%.tsv $(DATA)/gp/wk_maps_d%.gp &: $(WEAK) | $(DATA)/gp
	$(WEAK) maps --quality $(QUALITY) --d $* --n $(WK_N_$(QUALITY)) --out $(DATA)/wk_maps_d$*.tsv \
	  --gp $(DATA)/gp/wk_maps_d$*.gp --fig $(FIG)/wk_maps_d$*

$(DATA)/wk_limit.tsv $(DATA)/gp/wk_limit.gp &: $(WEAK) | $(DATA)/gp
	$(WEAK) limit --quality $(QUALITY) --n $(if $(filter paper,$(QUALITY)),20,5) --out $(DATA)/wk_limit.tsv \
	  --gp $(DATA)/gp/wk_limit.gp --fig $(FIG)/wk_limit

$(DATA)/wk_cost.tsv $(DATA)/gp/wk_cost.gp &: $(WEAK) | $(DATA)/gp
	$(WEAK) cost --quality $(QUALITY) --n $(WK_CALLS_$(QUALITY)) --out $(DATA)/wk_cost.tsv \
	  --gp $(DATA)/gp/wk_cost.gp --fig $(FIG)/wk_cost

$(DATA)/checks/weak.tsv: $(WEAK) | $(DATA)/checks
	$(WEAK) checks --quality $(QUALITY) --out $@

BENCH += bench-weak
.PHONY: bench-weak
bench-weak: $(WEAK)
	$(WEAK) bench --n 1000000

# The precision map (Section sec:wk-accuracy): every output of weak entries
# against the MPFR reference of tests/mpref.c, a check table and a figure.
FIGURES += $(FIG)/wk_precision.png
CHECKS += $(DATA)/checks/wk_precision.tsv
$(DATA)/wk_precision.tsv $(DATA)/gp/wk_precision.gp $(DATA)/checks/wk_precision.tsv &: $(MPMAP)weak | $(DATA)/gp $(DATA)/checks
	$(MPMAP)weak --quality $(QUALITY) --checks $(DATA)/checks/wk_precision.tsv --out $(DATA)/wk_precision.tsv \
	  --gp $(DATA)/gp/wk_precision.gp --fig $(FIG)/wk_precision

# chapters/02-structure.mk -- the figures and checks of chapter 2 (structure factors).
# Included by the Makefile; $(B), $(DATA), $(FIG) and $(QUALITY) come from it.
STRUCTURE := $(B)/bin/structure
FH_N_quick := 120
FH_N_paper := 1500
FH_MAP_quick := 70
FH_MAP_paper := 300

FH_FIGS := fh_structure_d2 fh_structure_d3 fh_stability
FIGURES += $(patsubst %,$(FIG)/%.png,$(FH_FIGS))
CHECKS += $(DATA)/checks/structure.tsv

$(DATA)/fh_structure_d%.tsv $(DATA)/gp/fh_structure_d%.gp &: $(STRUCTURE) | $(DATA)/gp
	$(STRUCTURE) scan --quality $(QUALITY) --d $* --n $(FH_N_$(QUALITY)) --out $(DATA)/fh_structure_d$*.tsv \
	  --gp $(DATA)/gp/fh_structure_d$*.gp --fig $(FIG)/fh_structure_d$*

$(DATA)/fh_stability.tsv $(DATA)/gp/fh_stability.gp &: $(STRUCTURE) | $(DATA)/gp
	$(STRUCTURE) stability --quality $(QUALITY) --n $(FH_MAP_$(QUALITY)) --out $(DATA)/fh_stability.tsv \
	  --gp $(DATA)/gp/fh_stability.gp --fig $(FIG)/fh_stability

$(DATA)/checks/structure.tsv: $(STRUCTURE) | $(DATA)/checks
	$(STRUCTURE) checks --quality $(QUALITY) --out $@

# The precision map (Section sec:fh-precision): every entry of S against the MPFR
# reference of tests/mpref.c, a check table and a figure.
FIGURES += $(FIG)/fh_precision.png
CHECKS += $(DATA)/checks/structure_precision.tsv
$(DATA)/fh_precision.tsv $(DATA)/gp/fh_precision.gp $(DATA)/checks/structure_precision.tsv &: $(MPMAP)structure | $(DATA)/gp $(DATA)/checks
	$(MPMAP)structure --quality $(QUALITY) --checks $(DATA)/checks/structure_precision.tsv --out $(DATA)/fh_precision.tsv \
	  --gp $(DATA)/gp/fh_precision.gp --fig $(FIG)/fh_precision

BENCH += bench-structure
.PHONY: bench-structure
bench-structure: $(STRUCTURE)
	$(STRUCTURE) bench

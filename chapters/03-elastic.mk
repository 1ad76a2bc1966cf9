# chapters/03-elastic.mk -- the figures and checks of chapter 3 (elastic expansion).
ELASTIC := $(B)/bin/elastic
EL_N_quick := 200
EL_N_paper := 2000

FIGURES += $(FIG)/el_errors.png
CHECKS += $(DATA)/checks/elastic.tsv

$(DATA)/el_errors.tsv $(DATA)/gp/el_errors.gp &: $(ELASTIC) | $(DATA)/gp
	$(ELASTIC) errors --quality $(QUALITY) --n $(EL_N_$(QUALITY)) --out $(DATA)/el_errors.tsv \
	  --gp $(DATA)/gp/el_errors.gp --fig $(FIG)/el_errors

$(DATA)/checks/elastic.tsv: $(ELASTIC) | $(DATA)/checks
	$(ELASTIC) checks --quality $(QUALITY) --n $(EL_N_$(QUALITY)) --out $@

BENCH += bench-elastic
.PHONY: bench-elastic
bench-elastic: $(ELASTIC)
	$(ELASTIC) bench

# The precision map (Section sec:el-accuracy): elastic coefficients and range
# against the MPFR reference of tests/mpref.c, a check table and a figure.
FIGURES += $(FIG)/el_precision.png
CHECKS += $(DATA)/checks/el_precision.tsv
$(DATA)/el_precision.tsv $(DATA)/gp/el_precision.gp $(DATA)/checks/el_precision.tsv &: $(MPMAP)elastic | $(DATA)/gp $(DATA)/checks
	$(MPMAP)elastic --quality $(QUALITY) --checks $(DATA)/checks/el_precision.tsv --out $(DATA)/el_precision.tsv \
	  --gp $(DATA)/gp/el_precision.gp --fig $(FIG)/el_precision

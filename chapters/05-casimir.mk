# chapters/05-casimir.mk -- the figures and checks of chapter 5 (Casimir-like forces).
CASIMIR := $(B)/bin/casimir
CAS_N_quick := 36
CAS_N_paper := 141
CAS_N := $(CAS_N_$(QUALITY))

CAS_FIGS := casimir_fig1 casimir_convergence casimir_chain casimir_box3d casimir_flux
FIGURES += $(patsubst %,$(FIG)/%.png,$(CAS_FIGS))
CHECKS += $(DATA)/checks/casimir.tsv

$(DATA)/casimir_fig1.tsv $(DATA)/gp/casimir_fig1.gp &: $(CASIMIR) | $(DATA)/gp
	$(CASIMIR) fig1 --quality $(QUALITY) --n $(CAS_N) --out $(DATA)/casimir_fig1.tsv --gp $(DATA)/gp/casimir_fig1.gp --fig $(FIG)/casimir_fig1
$(DATA)/casimir_convergence.tsv $(DATA)/gp/casimir_convergence.gp &: $(CASIMIR) | $(DATA)/gp
	$(CASIMIR) convergence --quality $(QUALITY) --n $(if $(filter paper,$(QUALITY)),40,12) --out $(DATA)/casimir_convergence.tsv --gp $(DATA)/gp/casimir_convergence.gp --fig $(FIG)/casimir_convergence
$(DATA)/casimir_chain.tsv $(DATA)/gp/casimir_chain.gp &: $(CASIMIR) | $(DATA)/gp
	$(CASIMIR) chain --quality $(QUALITY) --out $(DATA)/casimir_chain.tsv --gp $(DATA)/gp/casimir_chain.gp --fig $(FIG)/casimir_chain
$(DATA)/casimir_box3d.tsv $(DATA)/gp/casimir_box3d.gp &: $(CASIMIR) | $(DATA)/gp
	$(CASIMIR) box3d --quality $(QUALITY) --n $(if $(filter paper,$(QUALITY)),31,7) --out $(DATA)/casimir_box3d.tsv --gp $(DATA)/gp/casimir_box3d.gp --fig $(FIG)/casimir_box3d
$(DATA)/casimir_flux.tsv $(DATA)/gp/casimir_flux.gp &: $(CASIMIR) | $(DATA)/gp
	$(CASIMIR) flux --quality $(QUALITY) --n $(if $(filter paper,$(QUALITY)),36,15) --out $(DATA)/casimir_flux.tsv --gp $(DATA)/gp/casimir_flux.gp --fig $(FIG)/casimir_flux
$(DATA)/checks/casimir.tsv: $(CASIMIR) | $(DATA)/checks
	$(CASIMIR) checks --quality $(QUALITY) --out $@

BENCH += bench-casimir
.PHONY: bench-casimir
bench-casimir: $(CASIMIR)
	$(CASIMIR) bench

# The precision map (Section sec:cas-accuracy): the force of every method
# against references of higher precision (tests/mpref.c and long double),
# a check table and a figure.
FIGURES += $(FIG)/cas_precision.png
CHECKS += $(DATA)/checks/cas_precision.tsv
$(DATA)/cas_precision.tsv $(DATA)/gp/cas_precision.gp $(DATA)/checks/cas_precision.tsv &: $(MPMAP)casimir | $(DATA)/gp $(DATA)/checks
	$(MPMAP)casimir --quality $(QUALITY) --checks $(DATA)/checks/cas_precision.tsv --out $(DATA)/cas_precision.tsv \
	  --gp $(DATA)/gp/cas_precision.gp --fig $(FIG)/cas_precision

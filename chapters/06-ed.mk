# chapters/06-ed.mk -- the figures, checks and benchmarks of chapter 6 (event-driven simulation).
# Included by the Makefile; $(B), $(DATA), $(FIG) and $(QUALITY) come from it.
ED := $(B)/bin/ed

CHECKS += $(DATA)/checks/ed.tsv

$(DATA)/checks/ed.tsv: $(ED) | $(DATA)/checks
	$(ED) checks --quality $(QUALITY) --out $@

# hcs-workbench -- a literate reproduction of Jimenez Oliva, Rodriguez-Lopez and
# Khalil, "Fluctuations, correlations, and Casimir-like forces in the
# homogeneous cooling state of a granular gas".
#
#   make            build every program and test driver
#   make figures    every figure and equation-check table (QUALITY=quick|paper)
#   make check      every test, ending with "N passed, N failed" (SAN=1: sanitizers)
#   make report     collect the check tables into paper.md
#   make chapters   weave each chapter into a self-contained HTML page
#   make book       weave every chapter and the report into one offline site (build/book)
#   make bench      benchmarks (speed is measured here, never in a test)
#   make deps       install the Debian packages the workbench needs
#   make clean      remove build/, data/quick and figures/quick (never paper data)
#
# The chapters (chapters/NN-slug.md) are the source: their noweb chunks are
# tangled with notangle -L into $(B)/src, so compiler errors and the debugger
# point at chapter lines.  Each chapter's figures and checks are described in
# chapters/NN-slug.mk, included below.

.DELETE_ON_ERROR:
.SUFFIXES:
.SECONDARY:
SHELL := /bin/bash
.SHELLFLAGS := -o pipefail -ec

QUALITY ?= quick
ifneq ($(QUALITY),quick)
ifneq ($(QUALITY),paper)
$(error QUALITY=$(QUALITY) is not one of quick, paper)
endif
endif

SAN ?= 0
ifeq ($(SAN),1)
B := build/san
DATA := $(B)/data/$(QUALITY)
FIG := $(B)/figures/$(QUALITY)
SANFLAGS := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
else
B := build
DATA := data/$(QUALITY)
FIG := figures/$(QUALITY)
SANFLAGS :=
endif

CC := gcc
CFLAGS := -std=c11 -O2 -g -fno-math-errno -Wall -Wextra -Wpedantic -Werror -Wshadow -Wdouble-promotion $(SANFLAGS)
CPPFLAGS := -Isrc -I$(B)/src -Itests -MMD -MP
LDFLAGS := $(SANFLAGS)
LDLIBS := -lgsl -lgslcblas -lm
GNUPLOT := gnuplot
PKGS := build-essential libgsl-dev libcmocka-dev noweb gnuplot-nox pandoc libmpfr-dev

CHAPTERS := $(sort $(wildcard chapters/*.md))
# The revision compiled into every program and written into every data header.
# "COMMIT+HASH-dirty" means the sources differ from that commit, HASH naming the
# difference (src/revision.sh); the outputs the paper tier commits (data/paper,
# figures/paper, paper.md) do not count, or regenerating them would mark the next run dirty.
REV := $(shell sh src/revision.sh)

.PHONY: all figures check report chapters bench deps clean lint FORCE
all:

# ---------------------------------------------------------------- packages
deps:
	@missing=""; for p in $(PKGS); do \
	  dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q 'install ok installed' || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = 0 ]; then \
	    echo "deps: installing$$missing"; \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $$missing >/dev/null; \
	  else \
	    echo "deps: missing Debian packages; run:  sudo apt-get install$$missing"; exit 1; \
	  fi; \
	fi

# ---------------------------------------------------------------- tangling
# $(B)/roots.mk lists every root chunk (a file name) of every chapter and the
# rule that tangles it.  make rebuilds it, and restarts, when a chapter changes.
# A chapter in parts (chapters/06a-ed-model.md, chapters/06b-ed-engine.md ...)
# is tangled as one source: the parts of chapter NN are chapters/NN[!0-9]*.md.
NO_BUILD_GOALS := clean deps
ifeq ($(filter-out $(NO_BUILD_GOALS),$(or $(MAKECMDGOALS),all)),)
else
ifeq ($(WB_RECORD),)
$(B)/roots.mk: $(CHAPTERS) | deps
	@mkdir -p $(@D) $(B)/src
	@for n in $$(for c in $(CHAPTERS); do b=$${c#chapters/}; echo $${b%%[!0-9]*}; done | uniq); do \
	  parts=$$(echo chapters/$$n[!0-9]*.md); \
	  for r in $$(noroots $$parts | sed -n 's/^<<\(.*\)>>$$/\1/p'); do \
	    echo "TANGLED += $(B)/src/$$r"; \
	    echo "$(B)/src/$$r: $$parts ; notangle -L -R'$$r' \$$^ > \$$@.tmp && mv \$$@.tmp \$$@"; \
	  done; \
	done > $@.tmp && mv $@.tmp $@
endif
include $(B)/roots.mk
endif

TANGLED_C := $(filter %.c,$(TANGLED))
TANGLED_H := $(filter %.h,$(TANGLED))
MODULE_SRC := $(filter-out $(B)/src/test_% %_main.c,$(TANGLED_C)) $(wildcard src/*.c)
PROGRAMS := $(patsubst $(B)/src/%_main.c,$(B)/bin/%,$(filter %_main.c,$(TANGLED_C)))
TEST_SRC := $(filter $(B)/src/test_%,$(TANGLED_C)) $(filter-out tests/wb_test.c,$(wildcard tests/test_*.c))
TESTS := $(addprefix $(B)/tests/,$(basename $(notdir $(TEST_SRC))))
obj = $(B)/obj/$(basename $(notdir $(1))).o
MODULE_OBJ := $(foreach s,$(MODULE_SRC),$(call obj,$(s))) $(B)/obj/wb_revision.o

# ---------------------------------------------------------------- compiling
define compile_rule
$(call obj,$(1)): $(1) $(if $(filter $(B)/src/%,$(1)),$(TANGLED_H)) | $(B)/obj
	$$(CC) $$(CPPFLAGS) $$(CFLAGS) -c $$< -o $$@
endef
$(foreach s,$(MODULE_SRC) $(TEST_SRC) $(filter %_main.c,$(TANGLED_C)) tests/wb_test.c,\
  $(eval $(call compile_rule,$(s))))

$(B)/obj $(B)/bin $(B)/tests:
	@mkdir -p $@

# The revision is compiled in; the file changes only when the revision does.
$(B)/gen/wb_revision.c: FORCE
	@mkdir -p $(@D)
	@printf 'const char wb_revision[] = "%s";\n' '$(REV)' > $@.tmp
	@if cmp -s $@.tmp $@; then rm $@.tmp; else mv $@.tmp $@; fi
$(B)/obj/wb_revision.o: $(B)/gen/wb_revision.c | $(B)/obj
	$(CC) $(CFLAGS) -c $< -o $@

$(B)/libwb.a: $(MODULE_OBJ)
	@rm -f $@
	ar rcs $@ $^

# A program is linked again whenever its objects or the library change, the
# revision included (a commit relinks every program, so --version and the data
# headers name it).  But the time of $(B)/bin/X, which the data rules depend
# on, moves only when what X computes may have changed: when the key of
# src/link-key.sh (the objects linked into X, debug information stripped,
# wb_revision.o left out, and the link command) differs from the last link's.
# So a commit that changes no source reruns no figure, and a data file is not
# remade for a new revision string.  $(B)/link/X.done records the link itself.
$(B)/link/%.done: $(B)/obj/%_main.o $(B)/libwb.a src/link-key.sh | $(B)/bin
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) $(B)/obj/$*_main.o $(B)/libwb.a $(LDLIBS) -o $(B)/bin/$*.tmp -Wl,-t,-t > $(B)/link/$*.trace
	@key=$$(src/link-key.sh $(B)/obj $(CC) $(LDFLAGS) $(LDLIBS) < $(B)/link/$*.trace); \
	if [ -e $(B)/bin/$* ] && [ "$$key" = "$$(cat $(B)/link/$*.key 2>/dev/null)" ]; then \
	  touch -r $(B)/bin/$* $(B)/bin/$*.tmp; fi; \
	mv $(B)/bin/$*.tmp $(B)/bin/$*; echo "$$key" > $(B)/link/$*.key; touch $@
# (empty recipe: make looks at the program's time again after the link)
$(B)/bin/%: $(B)/link/%.done ;
# a deleted program is linked again
$(foreach p,$(PROGRAMS),$(if $(wildcard $(p)),,$(eval $(B)/link/$(notdir $(p)).done: FORCE)))

$(B)/tests/%: $(B)/obj/%.o $(B)/obj/wb_test.o $(B)/libwb.a | $(B)/tests
	$(CC) $(LDFLAGS) $^ $(LDLIBS) -lcmocka -o $@

all: $(PROGRAMS) $(TESTS)

# ---------------------------------------------------------------- multiple precision
# tests/mpref.c, the MPFR reference of the precision maps (tests only: the
# programs stay in double), is linked with -lmpfr -lgmp into every cmocka
# driver tests/test_*.c that includes "mpref.h" (MPREF_TESTS) and into the map
# writers tests/mpmap_NAME.c, built as $(MPMAP)NAME; a chapter's .mk runs its
# map writer like a program.
MPLIBS := -lmpfr -lgmp
MPMAP := $(B)/mp/mpmap_
MPREF_TESTS := $(patsubst tests/%.c,$(B)/tests/%,$(shell grep -l '^\#include "mpref.h"' tests/test_*.c 2>/dev/null))
$(foreach s,tests/mpref.c $(wildcard tests/mpmap_*.c),$(eval $(call compile_rule,$(s))))
$(patsubst tests/%.c,$(B)/obj/%.o,$(wildcard tests/mpmap_*.c)): $(TANGLED_H)
$(MPREF_TESTS): $(B)/obj/mpref.o
$(MPREF_TESTS): LDLIBS += $(MPLIBS)
$(MPMAP)%: $(B)/obj/mpmap_%.o $(B)/obj/mpref.o $(B)/libwb.a
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) $^ $(LDLIBS) $(MPLIBS) -o $@

-include $(wildcard $(B)/obj/*.d)

# ---------------------------------------------------------------- figures
# Each chapter's .mk adds its data rules and appends to FIGURES (PNG paths;
# the SVG comes with each) and CHECKS (check tables).  A program writes the
# data and the gnuplot script; gnuplot draws both formats.
FIGURES :=
CHECKS :=
# data targets without a command stamp (see "parameters"): the folders
WB_UNSTAMPED := $(DATA)/gp $(DATA)/checks
WB_RECORD_GOALS :=
BENCH :=
# Extra test commands (executables, no arguments; settings by exported
# variables, and WB_BIN, the programs' folder, as for the cmocka drivers),
# each writing TAP lines on stdout (run by make check).
CHECK_TAP := tests/test-lint.sh tests/test-revision.sh tests/test-params.sh tests/test-template.sh tests/test-stamp-table.sh tests/test-claims.sh tests/test-course.sh
include $(wildcard chapters/*.mk)
# Workbench-wide parts that are not chapters (the woven book, ...).
include $(wildcard mk/*.mk)

# ---------------------------------------------------------------- parameters
# Parameters are prerequisites.  Every data file T under $(DATA) that a
# recipe makes depends on a command stamp, $(STAMPS)/T.cmd: the exact commands
# of T's recipe, as make would run them, rewritten only when they change.  So
# an edit of a chapter's .mk (or a variable given on the command line, make
# HCS_N_quick=800) remakes exactly the data files whose commands it changes,
# and then their figures; a comment does not.  The stamps are recorded by
# src/cmd-stamps.sh from `make -n -B --trace` of every data file (WB_RECORD=1:
# that make records nothing itself), whenever a makefile or the command-line
# variables changed.  What a program computes is the other half (see
# "linking").  Files matched by WB_UNSTAMPED (patterns) get no stamp: the
# paper tier's committed summaries, which only make paper-data remakes.  The
# goals in WB_RECORD_GOALS change which rules exist (paper-data-runs defines
# the simulations' rules): the record is made with them when they are goals.
# .EXTRA_PREREQS keeps a stamp out of $^ and $<; private keeps it from T's
# own prerequisites.
STAMPS := $(B)/cmd/$(QUALITY)
ifeq ($(WB_RECORD)$(filter-out $(NO_BUILD_GOALS),$(or $(MAKECMDGOALS),all)),)
else ifeq ($(WB_RECORD),)
$(shell mkdir -p $(STAMPS))
WB_RECORD_WITH := $(filter $(WB_RECORD_GOALS),$(MAKECMDGOALS))
$(file >$(STAMPS)/overrides.tmp,$(filter-out REV=%,$(MAKEOVERRIDES)) $(WB_RECORD_WITH))
$(shell cmp -s $(STAMPS)/overrides.tmp $(STAMPS)/overrides && rm $(STAMPS)/overrides.tmp || mv $(STAMPS)/overrides.tmp $(STAMPS)/overrides)
WB_DATA_GOALS = $(patsubst $(FIG)/%.png,$(DATA)/%.tsv,$(FIGURES)) $(CHECKS)
$(STAMPS)/stamped.mk: Makefile $(wildcard mk/*.mk chapters/*.mk) $(STAMPS)/overrides $(B)/roots.mk src/cmd-stamps.sh
	@$(MAKE) --no-print-directory -n -B --trace WB_RECORD=1 $(WB_DATA_GOALS) $(WB_RECORD_WITH) | src/cmd-stamps.sh $(DATA) $(STAMPS) > $@.tmp
	@mv $@.tmp $@
-include $(STAMPS)/stamped.mk
WB_STAMPED_HERE := $(filter-out $(WB_UNSTAMPED),$(WB_STAMPED))
$(foreach t,$(WB_STAMPED_HERE),\
  $(eval $(t): private .EXTRA_PREREQS += $(STAMPS)/$(patsubst $(DATA)/%,%,$(t)).cmd))
# Each stamp is a target of its own, not matched by a pattern: make 4.3 enters
# a file it first meets in an .EXTRA_PREREQS into its file table while it walks
# that table (snap_deps), and crashes (exit 139) when the table grows then.
$(patsubst $(DATA)/%,$(STAMPS)/%.cmd,$(WB_STAMPED_HERE)): $(STAMPS)/stamped.mk ;
endif

# (the data too: a deleted data file reruns its program, not just gnuplot)
$(FIG)/%.png $(FIG)/%.svg: $(DATA)/gp/%.gp $(DATA)/%.tsv figures/style.gp
	@mkdir -p $(@D)
	$(GNUPLOT) $<
	@test -s $(FIG)/$*.png && test -s $(FIG)/$*.svg

# The programs check that the directory of a figure (--fig) exists; gnuplot
# writes there later.  Every figure rule needs $(DATA)/gp, so that brings $(FIG).
$(DATA)/gp: | $(FIG)
$(DATA)/gp $(DATA)/checks $(FIG):
	@mkdir -p $@

figures: deps $(FIGURES) $(CHECKS)
	@echo "figures: $(words $(FIGURES)) figures in $(FIG)/, $(words $(CHECKS)) check tables in $(DATA)/checks/"

# ---------------------------------------------------------------- tests
# Every part of the suite writes TAP lines ("ok ..." / "not ok ...") into
# $(B)/tap/; the summary counts them.
TAP := $(B)/tap
check: deps all figures
	@rm -rf $(TAP) && mkdir -p $(TAP)
	@tests/lint-chapters.sh $(CHAPTERS) > $(TAP)/lint.tap || true
	@for t in $(TESTS); do \
	  n=$$(basename $$t); \
	  rc=0; WB_BIN=$(B)/bin CMOCKA_MESSAGE_OUTPUT=TAP $$t > $(TAP)/$$n.tap 2> $(TAP)/$$n.err || rc=$$?; \
	  if [ $$rc != 0 ] && ! grep -q "^not ok" $(TAP)/$$n.tap; then \
	    echo "not ok - $$n exited with status $$rc (see $(TAP)/$$n.err)" >> $(TAP)/$$n.tap; fi; \
	done
	@tests/check-tables.sh $(CHECKS) > $(TAP)/checks.tap || true
	@tests/check-figures.sh $(FIGURES) > $(TAP)/figures.tap || true
	@tests/check-answers.sh $(B)/bin $(wildcard instructor/*.tsv) > $(TAP)/answers.tap || true
	@tests/check-prose.sh $(DATA)/checks $(CHAPTERS) > $(TAP)/prose.tap || true
	@for c in $(CHECK_TAP); do \
	  n=$$(basename $$c); rc=0; WB_BIN=$(B)/bin $$c > $(TAP)/$$n.tap 2> $(TAP)/$$n.err || rc=$$?; \
	  if [ $$rc != 0 ] && ! grep -q "^not ok" $(TAP)/$$n.tap; then \
	    echo "not ok - $$n exited with status $$rc (see $(TAP)/$$n.err)" >> $(TAP)/$$n.tap; fi; \
	  if ! grep -q "^ok\|^not ok" $(TAP)/$$n.tap; then echo "not ok - $$n printed no test line" >> $(TAP)/$$n.tap; fi; \
	done
	@grep -h '^not ok' $(TAP)/*.tap || true
	@cat $(TAP)/*.tap | awk '/^ok /{p++} /^not ok /{f++} END{printf "%d passed, %d failed\n", p, f; exit (f > 0 || p == 0)}'

# ---------------------------------------------------------------- report
report: figures
	@src/report.sh $(QUALITY) "$(FIGURES)" $(CHECKS) > paper.md.tmp && mv paper.md.tmp paper.md || { rm -f paper.md.tmp; exit 2; }
	@echo "report: paper.md from $(words $(CHECKS)) check tables"
	@if grep -qs "^# revision: .*-dirty" $(CHECKS); then echo "report: some tables were written by a build with uncommitted changes (revision ...-dirty); commit, then remove those tables and rerun for a clean provenance (a commit alone remakes nothing)" >&2; fi

# ---------------------------------------------------------------- chapters
HTML := $(patsubst chapters/%.md,$(B)/chapters/%.html,$(CHAPTERS))
chapters: deps figures $(HTML)
$(B)/chapters/%.html: chapters/%.md $(FIGURES)
	@mkdir -p $(@D)
	pandoc --standalone --self-contained --mathml --resource-path=chapters:. \
	  --metadata title="$$(sed -n 's/^# //p;q' $<)" -f markdown -t html5 $< -o $@

# ---------------------------------------------------------------- bench
# (each chapter's .mk adds its benchmark targets to BENCH)
bench: deps all $(BENCH)

clean:
	rm -rf build data/quick figures/quick

# mk/fuzz.mk -- coverage-guided fuzzing of every parser of outside input.
# Included by the Makefile.
#
#   make fuzz [FUZZ_SECONDS=180] [FUZZ_TARGETS="opts summary ckpt table repro"]
#       builds each harness of tests/fuzz/ with clang -fsanitize=fuzzer,
#       address,undefined (installing clang and libclang-rt-14-dev first, as
#       make deps does; they are not in PKGS), runs it for FUZZ_SECONDS on
#       its committed seed corpus tests/fuzz/corpus/TARGET/ plus what earlier
#       runs found ($(B)/fuzz/corpus-TARGET/), with a per-input time limit
#       (FUZZ_TIMEOUT seconds) and a memory bound (FUZZ_MALLOC_MB for one
#       allocation, FUZZ_RSS_MB for the process), and prints executions,
#       coverage and crashes.  A crash is saved as $(B)/fuzz/crash-TARGET-*:
#       copy it to tests/fuzz/regress/TARGET/ when the bug is fixed.
#   make check replays every committed corpus and regression input with
#       the same harnesses built by gcc against replay.c (no clang needed;
#       under SAN=1 with the sanitizers): tests/test-fuzz-regress.sh.
#
# The harnesses: opts (wb_opts_parse with ed's run-option table and a table
# of every option kind), summary (ed merge's readers of summaries and of
# --modes files, and the strict wb_summary_parse), ckpt (the checkpoint
# envelope, then ed_sim_load), table (wb_table_read, repro's reader of ed
# --modes files), repro (repro's validation of a folder of summaries and of a
# modes table: repro_main.c's load checks).
# The report's check-table reader is shell (src/report.sh, awk), not C: it
# has no harness.

FUZZ_SECONDS ?= 180
FUZZ_TIMEOUT ?= 10
FUZZ_MALLOC_MB ?= 256
FUZZ_RSS_MB ?= 1024
FUZZ_TARGETS ?= opts summary ckpt table repro
FUZZ_PKGS := clang libclang-rt-14-dev
FUZZ_CC := clang
FUZZ_CFLAGS := -std=c11 -O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
# glibc's <complex.h> defines C11's CMPLX for GCC only; clang has the builtin it stands for
FUZZ_CFLAGS += '-DCMPLX(x,y)=__builtin_complex((double)(x),(double)(y))'
FUZZ_LIBSRC := $(MODULE_SRC) $(B)/gen/wb_revision.c
FUZZ_DIR := $(B)/fuzz
FUZZ_REPLAY := $(addprefix $(FUZZ_DIR)/replay-,opts summary ckpt table repro)

.PHONY: fuzz fuzz-deps
fuzz-deps:
	@missing=""; for p in $(FUZZ_PKGS); do \
	  dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q 'install ok installed' || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = 0 ]; then \
	    echo "fuzz: installing$$missing"; \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $$missing >/dev/null; \
	  else \
	    echo "fuzz: missing Debian packages; run:  sudo apt-get install$$missing"; exit 1; \
	  fi; \
	fi

# The library once, instrumented for coverage (fuzzer-no-link), for every harness.
fuzz_obj = $(FUZZ_DIR)/obj/$(basename $(notdir $(1))).o
FUZZ_LIBOBJ := $(foreach s,$(FUZZ_LIBSRC),$(call fuzz_obj,$(s)))
define fuzz_compile_rule
$(call fuzz_obj,$(1)): $(1) $(TANGLED_H) | fuzz-deps
	@mkdir -p $$(@D)
	$$(FUZZ_CC) $$(subst fuzzer$$(comma),fuzzer-no-link$$(comma),$$(FUZZ_CFLAGS)) -Isrc -I$$(B)/src -c $$< -o $$@
endef
comma := ,
$(foreach s,$(FUZZ_LIBSRC),$(eval $(call fuzz_compile_rule,$(s))))

# A harness #includes a tangled program (ed_main.c, repro_main.c).
FUZZ_MAINS := $(filter %_main.c,$(TANGLED_C))
$(FUZZ_DIR)/fuzz-%: tests/fuzz/fuzz_%.c tests/fuzz/fuzz.h $(FUZZ_LIBOBJ) $(TANGLED_H) $(FUZZ_MAINS) | fuzz-deps
	@mkdir -p $(@D)
	$(FUZZ_CC) $(FUZZ_CFLAGS) -Isrc -I$(B)/src -Itests/fuzz $< $(filter-out $(FUZZ_DIR)/obj/ed_main.o,$(FUZZ_LIBOBJ)) -lgsl -lgslcblas -lm -lz -o $@

# The replay programs: the same harnesses, gcc, the build's flags (SAN=1 too).
$(FUZZ_DIR)/replay-%: tests/fuzz/fuzz_%.c tests/fuzz/replay.c tests/fuzz/fuzz.h $(B)/libwb.a $(TANGLED_H) $(FUZZ_MAINS)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) -Itests/fuzz $(CFLAGS) $(LDFLAGS) tests/fuzz/replay.c $< $(B)/libwb.a $(LDLIBS) -o $@

check: $(FUZZ_REPLAY)
export WB_FUZZ := $(FUZZ_DIR)

fuzz: $(addprefix $(FUZZ_DIR)/fuzz-,$(FUZZ_TARGETS))
	@for t in $(FUZZ_TARGETS); do \
	  mkdir -p $(FUZZ_DIR)/corpus-$$t tests/fuzz/regress/$$t; \
	  echo "fuzz: $$t for $(FUZZ_SECONDS) s (corpus tests/fuzz/corpus/$$t, per-input limit $(FUZZ_TIMEOUT) s, allocations <= $(FUZZ_MALLOC_MB) MB, RSS <= $(FUZZ_RSS_MB) MB)"; \
	  rc=0; $(FUZZ_DIR)/fuzz-$$t -max_total_time=$(FUZZ_SECONDS) -timeout=$(FUZZ_TIMEOUT) -malloc_limit_mb=$(FUZZ_MALLOC_MB) \
	    -rss_limit_mb=$(FUZZ_RSS_MB) -close_fd_mask=3 -print_final_stats=1 -artifact_prefix=$(FUZZ_DIR)/crash-$$t- \
	    $(FUZZ_DIR)/corpus-$$t tests/fuzz/corpus/$$t tests/fuzz/regress/$$t > $(FUZZ_DIR)/$$t.log 2>&1 || rc=$$?; \
	  done_line=$$(grep -E '^#[0-9]+[[:space:]]+(DONE|pulse|NEW|REDUCE|INITED)' $(FUZZ_DIR)/$$t.log | tail -n 1 || true); \
	  execs=$$(sed -n 's/^stat::number_of_executed_units: *//p' $(FUZZ_DIR)/$$t.log); \
	  secs=$$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' $(FUZZ_DIR)/$$t.log); \
	  [ -n "$$secs" ] || secs=$$(awk -v n="$$execs" '/^stat::average_exec_per_sec:/ && $$2 > 0 { printf "about %.0f", n / $$2 }' $(FUZZ_DIR)/$$t.log); \
	  crashes=$$(find $(FUZZ_DIR) -maxdepth 1 -name "crash-$$t-*" | wc -l); \
	  cov=$$(echo "$$done_line" | sed -n 's/.*cov: \([0-9]*\).*ft: \([0-9]*\).*corp: \([0-9]*\).*/\1 edges, \2 features, \3 corpus inputs/p'); \
	  echo "fuzz: $$t: $${execs:-?} executions in $${secs:-?} s (of $(FUZZ_SECONDS)), $${cov:-? coverage}, $$crashes crash files, exit $$rc (log $(FUZZ_DIR)/$$t.log)"; \
	done

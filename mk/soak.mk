# mk/soak.mk -- long soaks of the simulator of chapter 6: a
# benchmark-like target, never part of make check.
#
#   make soak [SOAK_COLLISIONS=1e8] [SOAK_CHECKS=100]
#
# Four runs of tests/soak/ed_soak.c (through ed.h), N = 4000 each, the
# overlap audit at every synchronisation (audit_every = 1), checked
# independently SOAK_CHECKS times along the run:
#   d = 2 and d = 3 at alpha = 0.85 (steady representation): no overlap
#     beyond 1e-10 sigma (all pairs, minimum image), no collapse, the
#     momentum that builds up between two synchronisations below 1e-10 of
#     sqrt(d N T);
#   d = 2 and d = 3 at alpha = 1 (cooling representation, where nothing
#     rescales the velocities): the kinetic energy recomputed from the
#     particles within 1e-12 of its start per 1e8 collisions.
# Boxes: d = 2 at n sigma^2 = 0.005, 5 x 4 mean free paths; d = 3 at
# n sigma^3 = 0.025, 1.357 mean free paths per side -- both below the shear
# instability's 2 pi / k_m (chapter 1), so the HCS stays homogeneous.
# Each run prints one "soak: ... PASS|FAIL" line; the lines are collected in
# $(B)/soak/soak.txt.

SOAK_COLLISIONS ?= 1e8
SOAK_CHECKS ?= 100
SOAK_SEED ?= 1
SOAK_RUNS := "2 0.85 steady 0.005 5 4 0" "3 0.85 steady 0.025 1.357 1.357 1.357" \
             "2 1 cooling 0.005 5 4 0" "3 1 cooling 0.025 1.357 1.357 1.357"

$(B)/soak/ed_soak: tests/soak/ed_soak.c $(B)/libwb.a $(TANGLED_H)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(CFLAGS) $(LDFLAGS) $< $(B)/libwb.a $(LDLIBS) -o $@

.PHONY: soak
soak: deps $(B)/soak/ed_soak
	@rm -f $(B)/soak/soak.txt; rc=0; \
	for r in $(SOAK_RUNS); do \
	  $(B)/soak/ed_soak $$r $(SOAK_COLLISIONS) $(SOAK_CHECKS) $(SOAK_SEED) | tee -a $(B)/soak/soak.txt || rc=1; \
	done; \
	echo "soak: $(SOAK_COLLISIONS) collisions per run; lines in $(B)/soak/soak.txt"; exit $$rc

# mk/rel.mk -- data safety: checkpoints carry a crc32 (zlib) and
# the identity of the build; the tests of the promises README's "Data
# safety" lists.  Fuzzing is mk/fuzz.mk, long soaks mk/soak.mk.
#
# LDLIBS is used in the link recipes only, which make expands when it runs
# them, after every mk/*.mk has been read: appending here reaches them all.

PKGS += zlib1g-dev
LDLIBS += -lz

CHECK_TAP += tests/test-checkpoint.sh tests/test-resume-modes.sh tests/test-hostile.sh tests/test-merge.sh tests/test-signals.sh tests/test-writes.sh tests/test-fuzz-regress.sh

# Makefile.am - one non-recursive makefile; each part of the tree adds its
# files in its own fragment (src/core.am, tests/tests.am, ...).
ACLOCAL_AMFLAGS = -I m4
AM_CPPFLAGS = -D_POSIX_C_SOURCE=200809L -I$(top_srcdir)/src -I$(top_builddir)
AM_CFLAGS = -std=c11 $(WARN_CFLAGS) $(FFTW_CFLAGS) $(GSL_CFLAGS)

noinst_LIBRARIES =
bin_PROGRAMS =
check_PROGRAMS =
TESTS =
EXTRA_DIST =
dist_man_MANS = man/pave.1 man/pave-formats.5
CLEANFILES =
bench_programs =
EXTRA_PROGRAMS =

# man/pave.1 is assembled from its parts, one per command group, so each
# group's commands are documented beside the others of the group; the
# result is distributed, and checked against the command table by
# tests/docs/check-commands.sh.
MAN_PARTS = man/pave-head.man man/cmd-session.man man/cmd-data.man \
	man/cmd-profile.man

include src/core.am
include src/spectrum.am
include src/road.am
include src/vehicle.am
include src/plot.am
include ui/ui.am
include tests/tests.am
include data/data.am

MAN_PARTS += man/pave-tail.man
EXTRA_DIST += $(MAN_PARTS) src/spectrum.am src/road.am src/vehicle.am \
	src/plot.am src/core.am ui/ui.am tests/tests.am

$(srcdir)/man/pave.1: $(MAN_PARTS:%=$(srcdir)/%)
	$(AM_V_GEN)cat $(MAN_PARTS:%=$(srcdir)/%) > $@.tmp && mv $@.tmp $@

# Benchmarks are run by hand (make bench), never as tests.
bench: $(bench_programs)
	@for b in $(bench_programs); do ./$$b || exit 1; done
.PHONY: bench

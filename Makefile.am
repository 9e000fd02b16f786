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

include src/core.am
include ui/ui.am
include tests/tests.am
include data/data.am

# Benchmarks are run by hand (make bench), never as tests.
bench: $(bench_programs)
	@for b in $(bench_programs); do ./$$b || exit 1; done
.PHONY: bench

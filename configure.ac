# configure.ac - pave: road-surface roughness and vehicle response workbench
AC_PREREQ([2.69])
AC_INIT([pave], [0.1.0], [], [pave])
AC_CONFIG_SRCDIR([src/lang/interp.c])
AC_CONFIG_AUX_DIR([build-aux])
AC_REQUIRE_AUX_FILE([tap-driver.sh])
AC_CONFIG_MACRO_DIRS([m4])
AC_CONFIG_HEADERS([config.h])
AM_INIT_AUTOMAKE([foreign subdir-objects -Wall -Wno-portability parallel-tests color-tests])
AM_SILENT_RULES([yes])

AC_PROG_CC
AM_PROG_AR
AC_PROG_RANLIB
PKG_PROG_PKG_CONFIG

# A missing library stops configure and names the Debian package to install.
PKG_CHECK_MODULES([FFTW], [fftw3], [],
  [AC_MSG_ERROR([FFTW 3 not found; on Debian: apt-get install libfftw3-dev])])
PKG_CHECK_MODULES([GSL], [gsl], [],
  [AC_MSG_ERROR([GSL not found; on Debian: apt-get install libgsl-dev])])
PKG_CHECK_MODULES([NCURSES], [ncursesw], [],
  [AC_MSG_ERROR([ncursesw not found; on Debian: apt-get install libncurses-dev])])
# readline ships a .pc file only in recent versions: fall back to the library
PKG_CHECK_MODULES([READLINE], [readline], [],
  [AC_CHECK_LIB([readline], [readline], [READLINE_LIBS=-lreadline],
    [AC_MSG_ERROR([GNU readline not found; on Debian: apt-get install libreadline-dev])])
   AC_CHECK_HEADER([readline/readline.h], [],
    [AC_MSG_ERROR([readline/readline.h not found; on Debian: apt-get install libreadline-dev])])])
AC_CHECK_LIB([m], [cos])
# POSIX threads for `set threads` (base/threads.c): in glibc's libc since
# 2.34, in libpthread before; the barrier is the one call needed beyond
# create and join.  FFTW's own threads (libfftw3_threads) are not used:
# pave's transforms are many small ones, shared out whole, each with the
# one-thread plan, so the results do not depend on the thread count.
AC_SEARCH_LIBS([pthread_barrier_wait], [pthread], [],
  [AC_MSG_ERROR([POSIX threads (pthread_barrier_wait) not found; on Debian they come with libc6-dev])])

# Optional: cairo for image export of plots.
AC_ARG_WITH([cairo], [AS_HELP_STRING([--without-cairo], [no PNG/SVG/PDF plot export])],
  [], [with_cairo=check])
have_cairo=no
AS_IF([test "x$with_cairo" != xno],
  [PKG_CHECK_MODULES([CAIRO], [cairo], [have_cairo=yes
     AC_DEFINE([HAVE_CAIRO], [1], [Define if cairo is available])], [have_cairo=no])])
AM_CONDITIONAL([HAVE_CAIRO], [test "x$have_cairo" = xyes])

AX_CFLAGS_WARN="-Wall -Wextra"
AC_SUBST([WARN_CFLAGS], ["$AX_CFLAGS_WARN"])

# Tools for optional tests (skipped when absent).
AC_PATH_PROG([TMUX], [tmux], [])
AC_SUBST([TMUX])

AC_CONFIG_FILES([Makefile])
AC_OUTPUT

AC_MSG_NOTICE([
  pave $PACKAGE_VERSION
  compiler:   $CC $CFLAGS
  fftw3:      $FFTW_LIBS
  threads:    ${ac_cv_search_pthread_barrier_wait}
  gsl:        $GSL_LIBS
  ncursesw:   $NCURSES_LIBS
  readline:   $READLINE_LIBS
  cairo:      $have_cairo (image export of plots)
  tmux:       ${TMUX:-not found (terminal tests will be skipped)}
])

#!/bin/sh
# build-found.sh - scripts/build configures again when what configure
# found has changed (issue 14: after apt-get install libcairo2-dev a build
# must pick cairo up).  A fake cairo.pc of another version on
# PKG_CONFIG_PATH must make `scripts/build --would-configure` say so; the
# build folder as built says "not needed" (when scripts/build built it:
# the folder holds found).
. "$top_srcdir/tests/lib/ptest.sh"
work=$(mktemp -d "${TMPDIR:-/tmp}/pave-found.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT INT TERM
command -v pkg-config > /dev/null || skip_all "no pkg-config"
printf 'Name: cairo\nDescription: a cairo that is not there\nVersion: 0.0.1\nLibs:\nCflags:\n' > "$work/cairo.pc"
if [ ! -f "$top_builddir/Makefile" ] || [ ! -f "$top_builddir/found" ]; then
	ok "# SKIP the build folder was not made by scripts/build"
	ok "# SKIP"
	done_testing
	exit 0
fi
PAVE_BUILD=$top_builddir
export PAVE_BUILD
out=$(PKG_CONFIG_PATH="$work" "$top_srcdir/scripts/build" --would-configure); st=$?
[ $st -eq 0 ] && [ "$out" = "configure: what configure found has changed" ] &&
	ok "another cairo: configure again" || not_ok "another cairo: $st '$out'"
out=$("$top_srcdir/scripts/build" --would-configure); st=$?
[ $st -eq 1 ] && [ "$out" = "configure: not needed" ] && ok "as built: no configure" ||
	not_ok "as built: $st '$out' (found: $(tr '\n' ' ' < "$top_builddir/found"))"
done_testing

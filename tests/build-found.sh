#!/bin/sh
# build-found.sh - scripts/build configures again when what configure
# found has changed (issue 14: after apt-get install libcairo2-dev a build
# must pick cairo up).  A fake cairo.pc of another version on
# PKG_CONFIG_PATH must make `scripts/build --would-configure` say so; the
# tree as built says "not needed" (when scripts/build built it).
. "$top_srcdir/tests/lib/ptest.sh"
work=$(mktemp -d "${TMPDIR:-/tmp}/pave-found.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT INT TERM
command -v pkg-config > /dev/null || skip_all "no pkg-config"
printf 'Name: cairo\nDescription: a cairo that is not there\nVersion: 0.0.1\nLibs:\nCflags:\n' > "$work/cairo.pc"
if [ ! -f "$top_srcdir/Makefile" ] || [ ! -f "$top_srcdir/build-aux/found" ]; then
	ok "# SKIP the tree was not built by scripts/build"
	ok "# SKIP"
	done_testing
	exit 0
fi
out=$(PKG_CONFIG_PATH="$work" "$top_srcdir/scripts/build" --would-configure); st=$?
[ $st -eq 0 ] && [ "$out" = "configure: what configure found has changed" ] &&
	ok "another cairo: configure again" || not_ok "another cairo: $st '$out'"
out=$("$top_srcdir/scripts/build" --would-configure); st=$?
[ $st -eq 1 ] && [ "$out" = "configure: not needed" ] && ok "as built: no configure" ||
	not_ok "as built: $st '$out' (build-aux/found: $(tr '\n' ' ' < "$top_srcdir/build-aux/found"))"
done_testing

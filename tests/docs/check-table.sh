#!/bin/sh
# check-table.sh - the command table, `help CMD` and man/pave.1 agree for
# every command (tests/docs/check_table.c compares them, starting from the
# table, not from help's output); and the check can fail: it is run again
# on copies of the man page with a usage line changed and one removed.
. "$top_srcdir/tests/lib/ptest.sh"
prog="$top_builddir/tests/docs/check_table"
man="$top_srcdir/man/pave.1"
work=$(mktemp -d "${TMPDIR:-/tmp}/pave-table.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT INT TERM
if "$prog" "$man" > "$work/out"; then
	ok "table, help and man page agree ($(tail -1 "$work/out"))"
else
	sed 's/^/# /' "$work/out"
	not_ok "table, help and man page disagree"
fi
# plant: psd's usage line in the man page loses its last key
sed 's/^\(\.B psd P.*\) \[[a-z_]*=[^]]*\]$/\1/' "$man" > "$work/pave.1"
if cmp -s "$man" "$work/pave.1"; then
	not_ok "could not plant the mismatch (psd's usage line changed?)"
elif "$prog" "$work/pave.1" > "$work/out2"; then
	not_ok "a planted mismatch in the man page went unnoticed"
else
	grep -q "^psd: the man page's usage line differs" "$work/out2" &&
		ok "a planted mismatch is caught: $(head -1 "$work/out2")" ||
		not_ok "the planted mismatch was reported wrongly: $(head -1 "$work/out2")"
fi
# plant: a man entry for psd without its usage line
awk '/^\.SS psd$/ { print; skip = 1; next } skip && /^\.B / { skip = 0; next } { print }' "$man" > "$work/pave2.1"
if "$prog" "$work/pave2.1" > "$work/out3"; then
	not_ok "a missing man usage line went unnoticed"
else
	ok "a missing man usage line is caught"
fi
done_testing

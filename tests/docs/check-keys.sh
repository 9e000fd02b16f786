#!/bin/sh
# check-keys.sh - every action of the workbench's key table (ui/keys.c)
# is documented in man/pave.1 (Key bindings) and bound in the defaults
# (data/keys.pave; run, which takes a command line, is described there),
# and the defaults name no action the table lacks.  The check is run once
# on a copy of the man page without one action, to prove it can fail.
. "$top_srcdir/tests/lib/ptest.sh"
work=$(mktemp -d "${TMPDIR:-/tmp}/pave-keysdoc.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT INT TERM
# the table's names: the lines {"name", CONTEXTS, a_fn, ...} of actions[]
sed -n '/^} actions\[\] = {$/,/^};$/p' "$top_srcdir/ui/keys.c" |
	sed -n 's/^[[:space:]]*{"\([a-z-]*\)", .*/\1/p' > "$work/actions"
n=$(wc -l < "$work/actions")
[ "$n" -ge 30 ] && ok "the key table has $n actions" || not_ok "read $n actions from ui/keys.c"
# man/pave.1 writes a hyphen as \-
undocumented() {
	while read -r a; do
		m=$(printf '%s' "$a" | sed 's/-/\\\\-/g')
		grep -q "^\.BR\? $m\( ,\)\?\( (.*\)\?$\|^\.BR\? $m ,$" "$1" || echo "$a"
	done < "$work/actions"
}
undocumented "$top_srcdir/man/pave.1" > "$work/missing"
[ -s "$work/missing" ] && not_ok "actions not in man/pave.1: $(tr '\n' ' ' < "$work/missing")" \
	|| ok "every action is in man/pave.1"
grep -v '^\.BR\? form\\-cancel$' "$top_srcdir/man/pave.1" > "$work/man"
[ "$(undocumented "$work/man")" = "form-cancel" ] && ok "the check finds an action missing from the man page (so it can fail)" \
	|| not_ok "the check missed a planted omission: $(undocumented "$work/man")"
sed -n 's/^bind [a-z]* [^ ]* \([a-z-]*\).*/\1/p' "$top_srcdir/data/keys.pave" | sort -u > "$work/bound"
unbound=$(grep -vx run "$work/actions" | sort | comm -23 - "$work/bound")
[ -z "$unbound" ] && ok "every action has a default key in data/keys.pave" || not_ok "no default key: $unbound"
unknown=$(sort "$work/actions" | comm -13 - "$work/bound")
[ -z "$unknown" ] && ok "data/keys.pave binds only the table's actions" || not_ok "unknown actions: $unknown"
done_testing

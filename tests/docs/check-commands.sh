#!/bin/sh
# check-commands.sh - every command of the table is in `help`, in
# man/pave.1 with a usage line identical to `help COMMAND`'s, and used by
# at least one session test (tests/**/*.pave).
. "$top_srcdir/tests/lib/ptest.sh"
man="$top_srcdir/man/pave.1"
cmds=$("$PAVE" --list-commands) || { not_ok "pave --list-commands"; done_testing; exit 1; }
[ -n "$cmds" ] && ok "pave --list-commands lists commands" || not_ok "no commands listed"
help=$("$PAVE" -c help)
# usage lines of the man page: the .B line after ".SS NAME"
manusage() {
	awk -v c="$1" '
		$0 == ".SS " c { want = 1; next }
		want && /^\.B / { sub(/^\.B /, ""); gsub(/\\-/, "-"); gsub(/\\e/, "\\"); print; exit }
		/^\.SS / { want = 0 }' "$man"
}
tests=$(find "$top_srcdir/tests" -name '*.pave')
for c in $cmds; do
	usage=$("$PAVE" -c "help $c" | sed -n 's/^usage: //p' | head -1)
	echo "$help" | grep -q "^  $c " && ok "$c: in help" || not_ok "$c: missing from help"
	m=$(manusage "$c")
	if [ -z "$m" ]; then
		not_ok "$c: no '.SS $c' entry with a .B usage line in man/pave.1"
	elif [ "$m" = "$usage" ]; then
		ok "$c: man/pave.1 usage matches help"
	else
		not_ok "$c: man usage '$m' differs from help usage '$usage'"
	fi
	if grep -Eq "(^|;|=)[[:space:]]*$c([[:space:]]|;|\$)" $tests; then
		ok "$c: used by a session test"
	else
		not_ok "$c: used by no tests/**/*.pave"
	fi
done
# and the man page documents no command that does not exist
for s in $(sed -n 's/^\.SS \([a-z][a-z0-9_]*\)$/\1/p' "$man"); do
	echo "$cmds" | grep -qx "$s" && ok "man entry $s is a command" || not_ok "man/pave.1 documents '$s', which is not a command"
done
done_testing

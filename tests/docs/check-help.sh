#!/bin/sh
# check-help.sh - the man page is the one source of the prose `help CMD`
# prints (lang/helptext.h), and it documents each command once:
#   1. no .SS heading appears twice in man/pave.1, and every command of
#      the table has a .SS section;
#   2. every command's section has the marker '.\" help ends' that parts
#      what help prints from what only the man page says;
#   3. the help the build made (src/lang/helptext.c in the build tree)
#      is what man/man2help.awk makes of man/pave.1 now, so neither is
#      stale against the man parts, and `help CMD` prints that text,
#      paragraph by paragraph;
#   4. each check fails on a planted copy of the man page: a section
#      given twice, a command without one, a section without its marker,
#      a changed help part, roff that help cannot print.
. "$top_srcdir/tests/lib/ptest.sh"
man="$top_srcdir/man/pave.1"
gen="$top_srcdir/man/man2help.awk"
built="$top_builddir/src/lang/helptext.c"
work=$(mktemp -d "${TMPDIR:-/tmp}/pave-help.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT INT TERM
cmds=$("$PAVE" --list-commands) ||
	{ not_ok "pave --list-commands"; done_testing; exit 1; }
# the marker, as awk reads it in a program (-v would undo its \)
marker='".\\\" help ends"'

# twice FILE: the .SS headings FILE gives more than once
twice() { sed -n 's/^\.SS //p' "$1" | sort | uniq -d; }
# missing FILE: the commands FILE has no .SS section for
missing() { for c in $cmds; do grep -qx "\.SS $c" "$1" || echo "$c"; done; }
# unmarked FILE: the command sections of FILE without the help marker
unmarked() {
	awk -v cmds=" $(echo $cmds) " '
	function end() { if (cmd != "" && !seen) print cmd; cmd = "" }
	/^\.S[SH] / { end() }
	/^\.SS / && index(cmds, " " substr($0, 5) " ") {
		cmd = substr($0, 5); seen = 0
	}
	$0 == '"$marker"' { seen = 1 }
	END { end() }' "$1"
}
# verdict FILE: what the three finders find in FILE, a line each
verdict() {
	for f in twice missing unmarked; do
		$f "$1" | sed "s/^/$f: /"
	done
}
# gen_fails FILE MESSAGE: man2help.awk refuses FILE, saying MESSAGE
gen_fails() {
	! awk -f "$gen" "$1" > /dev/null 2> "$work/err" &&
		grep -q "$2" "$work/err"
}

verdict "$man" > "$work/found"
if [ -s "$work/found" ]; then
	not_ok "each command has one section with a help part:" \
		"$(tr '\n' ';' < "$work/found")"
else
	ok "each of $(echo $cmds | wc -w) commands has one .SS section with" \
		"a help part, and no heading is given twice"
fi

# the build's help text is the man page's
if ! awk -f "$gen" "$man" > "$work/helptext.c" 2> "$work/err"; then
	not_ok "man2help.awk refuses man/pave.1:" \
		"$(head -3 "$work/err" | tr '\n' ';')"
elif cmp -s "$work/helptext.c" "$built"; then
	ok "src/lang/helptext.c is what man2help.awk makes of man/pave.1"
else
	not_ok "src/lang/helptext.c is stale against man/pave.1" \
		"(make, and commit man/pave.1)"
fi
# and help prints it: each paragraph between the summary and the keys
awk -v text=1 -f "$gen" "$man" > "$work/text" 2>/dev/null
bad=
for c in $cmds; do
	"$PAVE" -c "help $c" | awk '
		NR <= 2 { next }
		/^keys:$/ { exit }
		/^$/ { if (p != "") print p; p = ""; next }
		{ p = p == "" ? $0 : p " " $0 }
		END { if (p != "") print p }' > "$work/got"
	sed -n "s/^$c	//p" "$work/text" > "$work/want"
	cmp -s "$work/got" "$work/want" || bad="$bad $c"
done
[ -z "$bad" ] && ok "help CMD prints its man section's help part" ||
	not_ok "help CMD differs from its man section's help part:$bad"

# plant: the stats section given twice (as road.am once did to road's)
{ cat "$man"; sed -n '/^\.SS stats$/,/^\.SS /p' "$man" | sed '$d'; } \
	> "$work/twice.1"
if [ "$(verdict "$work/twice.1")" = "twice: stats" ] &&
	gen_fails "$work/twice.1" "section 'stats' again"; then
	ok "a section given twice is caught, by the check and by man2help.awk"
else
	not_ok "a section given twice went unnoticed:" \
		"$(verdict "$work/twice.1" | tr '\n' ';')"
fi
# plant: psd without a section
sed 's/^\.SS psd$/.SS psd_gone/' "$man" > "$work/missing.1"
[ "$(verdict "$work/missing.1")" = "missing: psd" ] &&
	ok "a command without a section is caught" ||
	not_ok "a command without a section went unnoticed:" \
		"$(verdict "$work/missing.1" | tr '\n' ';')"
# plant: iri's section without its marker
awk '/^\.SS iri$/ { in_iri = 1 }
	in_iri && $0 == '"$marker"' { in_iri = 0; next } { print }' \
	"$man" > "$work/unmarked.1"
if [ "$(verdict "$work/unmarked.1")" = "unmarked: iri" ] &&
	gen_fails "$work/unmarked.1" "section 'iri' has no"; then
	ok "a section without the help marker is caught, by the check and" \
		"by man2help.awk"
else
	not_ok "a section without the help marker went unnoticed:" \
		"$(verdict "$work/unmarked.1" | tr '\n' ';')"
fi
# plant: a word of stats' help part changed, as an edit of the man part
# that the build has not seen
sed '/^\.SS stats$/,/help ends/s/^Fields are named$/Fields are called/' \
	"$man" > "$work/stale.1"
if cmp -s "$man" "$work/stale.1"; then
	not_ok "could not plant the change (stats' help part changed?)"
elif awk -f "$gen" "$work/stale.1" | cmp -s - "$built"; then
	not_ok "a changed help part went unnoticed"
else
	ok "a changed help part makes the built help stale (so the check can" \
		"fail)"
fi
# plant: roff that help cannot print, in stats' help part
sed '/^\.SS stats$/,/help ends/s/^Fields are named$/.nf\n&/' "$man" \
	> "$work/roff.1"
if gen_fails "$work/roff.1" "'.nf' in the help part of 'stats'"; then
	ok "roff help cannot print is refused:" \
		"$(head -1 "$work/err" | sed 's/^[^ ]* //')"
else
	not_ok "roff in a help part went unnoticed"
fi
done_testing

#!/bin/sh
# replay.sh - the fuzz harnesses (tests/fuzz/fuzz_*.c) over their corpora,
# through the plain driver (replay.c), in a scratch folder: no input may
# crash them (a sanitizer build, scripts/test, also catches memory errors
# and undefined behaviour), and every vehicle file that reads must save
# and read back to the same vehicle.
. "$top_srcdir/tests/lib/ptest.sh"
work=$(mktemp -d "${TMPDIR:-/tmp}/pave-fuzz.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT INT TERM
for l in data tests scripts; do ln -s "$top_srcdir/$l" "$work/$l"; done
c=$top_srcdir/tests/fuzz/corpus

# replay NAME INPUTS...: all inputs through the harness NAME
replay() {
	name=$1
	shift
	(cd "$work" && "$top_builddir/tests/fuzz/replay_$name" "$@") > "$work/$name.out" 2> "$work/$name.err"
	st=$?
	n=$(grep -c '^ok' "$work/$name.out")
	if [ $st -eq 0 ] && [ "$n" -gt 0 ]; then
		ok "$name: $n inputs"
	else
		not_ok "$name: exit $st after $n inputs; next: $(grep -v '^ok\|^1\.\.' "$work/$name.out" | head -3) $(tail -5 "$work/$name.err")"
	fi
}
replay vehicle "$c/vehicle" "$top_srcdir/data/vehicles"
replay survey "$c/survey" "$top_srcdir/tests/bad" "$top_srcdir/data/surveys"
replay statements "$c/statements" "$top_srcdir"/tests/sessions/*.pave
done_testing

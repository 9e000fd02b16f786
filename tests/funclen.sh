#!/bin/sh
# funclen.sh - no function of src/ or ui/ over 80 lines (DESIGN.md, "Thin
# handlers": a handler parses, calls one numerical job and builds the
# result; what grows past a screen is split by idea).  Tables are data,
# not functions, and are not counted.  Proven able to fail on a copy with
# a planted long function.
. "$top_srcdir/tests/lib/ptest.sh"
work=$(mktemp -d "${TMPDIR:-/tmp}/pave-funclen.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT INT TERM
awk -v LIMIT=80 -f "$top_srcdir/tests/lib/funclen.awk" \
	"$top_srcdir"/src/*.c "$top_srcdir"/src/*/*.c "$top_srcdir"/ui/*.c \
	> "$work/long"
if [ -s "$work/long" ]; then
	not_ok "no function over 80 lines: $(tr '\n' ';' < "$work/long")"
else
	ok "no function of src/ or ui/ over 80 lines"
fi
{
	printf 'static int planted(int a)\n{\n'
	i=0
	while [ $i -lt 80 ]; do printf '\ta++;\n'; i=$((i + 1)); done
	printf '\treturn a;\n}\n'
} > "$work/planted.c"
awk -v LIMIT=80 -f "$top_srcdir/tests/lib/funclen.awk" "$work/planted.c" > "$work/p"
grep -q 'planted.c:1 planted 84' "$work/p" &&
	ok "a planted function of 84 lines is found (so the check can fail)" ||
	not_ok "the planted long function was missed: $(cat "$work/p")"
done_testing

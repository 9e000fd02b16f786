#!/bin/sh
# iri-erd.sh - the IRI of a real profiler survey against the values its
# own ERD header records (IRILWP, IRIRWP in in/mi, whole numbers), for
# ../shared/data/external/basic.erd, which we may not redistribute;
# skipped when it is absent.
. "$top_srcdir/tests/lib/ptest.sh"
f="$top_srcdir/../shared/data/external/basic.erd"
[ -f "$f" ] || skip_all "no ../shared/data/external/basic.erd"
want_l=$(sed -n 's/^IRILWP *\([0-9.]*\).*/\1/p' "$f")
want_r=$(sed -n 's/^IRIRWP *\([0-9.]*\).*/\1/p' "$f")
[ -n "$want_l" ] && [ -n "$want_r" ] && ok "header: IRILWP $want_l, IRIRWP $want_r in/mi" \
	|| not_ok "no IRILWP/IRIRWP in the header"
out=$("$PAVE" -c "E = load $f; I = iri E units=in/mi segment=2mi
print I.left; print I.right; print I.segments") 2>&1
got_l=$(echo "$out" | sed -n 3p); got_r=$(echo "$out" | sed -n 4p)
[ "$(echo "$out" | sed -n 5p)" = 1 ] && ok "one segment over the mile" \
	|| not_ok "segments: $out"
# the header's precision: a whole number of in/mi
for side in l r; do
	eval got=\$got_$side want=\$want_$side
	awk -v g="$got" -v w="$want" 'BEGIN { d = g - w; if (d < 0) d = -d; exit !(d <= 0.5) }' \
		&& ok "$side wheel path: IRI $got in/mi rounds to the header's $want" \
		|| not_ok "$side wheel path: IRI '$got' in/mi, header $want"
done
done_testing

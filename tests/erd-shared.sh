#!/bin/sh
# erd-shared.sh - the ERD reader on the real files of ../shared/data (a
# profiler survey we may not redistribute); skipped when they are absent.
. "$top_srcdir/tests/lib/ptest.sh"
d="$top_srcdir/../shared/data"
[ -f "$d/external/basic.erd" ] || skip_all "no ../shared/data/external/basic.erd"
out=$("$PAVE" -c "E = load $d/external/basic.erd; st = stats E
print st.left.n; print E.dx; print st.right.n
echo \${E.length}") 2>&1
n=$(echo "$out" | sed -n 3p); dx=$(echo "$out" | sed -n 4p)
[ "$n" = "25544" ] && ok "basic.erd: 25544 samples" || not_ok "basic.erd: samples '$n'"
# 0.2069167 ft = 0.06306821016 m
awk -v d="$dx" 'BEGIN { exit !(d > 0.063068210 && d < 0.063068211) }' \
	&& ok "basic.erd: increment 0.2069167 ft in m ($dx)" || not_ok "basic.erd: dx '$dx'"
info=$("$PAVE" -c "E = load $d/external/basic.erd; info E")
echo "$info" | grep -q "IRILWP *183" && ok "ERD header key IRILWP kept" || not_ok "IRILWP missing"
echo "$info" | grep -q "TITLE *Track Run E1" && ok "ERD TITLE kept" || not_ok "TITLE missing"
# the first sample: -0.000037 ft left, -0.000050 ft right
first=$("$PAVE" -c "E = load $d/external/basic.erd; set digits 8; print E" | sed -n 3p)
echo "$first" | awk '{ exit !($2 == -1.12776e-05 && $3 == -1.524e-05) }' \
	&& ok "first sample converted from ft" || not_ok "first sample: $first"
if [ -f "$d/wtp46/triangle_bump_profile_dx0.25m.erd" ]; then
	a=$("$PAVE" -c "A = load $d/wtp46/triangle_bump_profile_dx0.25m.erd; print A" | tail -n +2)
	b=$("$PAVE" -c "B = load $d/wtp46/triangle_bump_profile_dx0.25m.csv; print B" | tail -n +2)
	[ "$a" = "$b" ] && ok "wtp46 ERD and CSV give the same profile" || not_ok "wtp46 ERD and CSV differ"
fi
done_testing

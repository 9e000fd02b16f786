#!/bin/sh
# plot-big.sh - the image of a 10^6-sample profile: its curve is a path of
# O(width) points (per pixel column the first, lowest, highest and last
# point), and a one-sample spike reaches the top of the plot, where the
# same profile without the spike does not.
. "$top_srcdir/tests/lib/ptest.sh"
work=$(mktemp -d "${TMPDIR:-/tmp}/pave-plotbig-t.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT INT TERM
cd "$work" || exit 1
awk -v s=1 'BEGIN { for (i = 0; i < 1000000; i++) { v = 0.001 * sin(i * 0.001); if (s && i == 654321) v = 0.05; printf "%.6g\n", v } }' > spike.txt
awk -v s=0 'BEGIN { for (i = 0; i < 1000000; i++) { v = 0.001 * sin(i * 0.001); if (s && i == 654321) v = 0.05; printf "%.6g\n", v } }' > flat.txt
"$PAVE" -q -c 'P = load spike.txt dx=0.025; plot P y=-0.01:0.06 output=spike.svg
Q = load flat.txt dx=0.025; plot Q y=-0.01:0.06 output=flat.svg' > out 2> err
if grep -q "cairo" err; then
	skip_all "pave was built without cairo"
fi
# the curve's points and its smallest y (svg y grows downwards): the
# curve is stroked in pieces of 512 points (plot_cairo.c, CP_STROKE), each
# a path of more than 20 points; an axis or tick is a path of a few
curve() {
	awk '{ while (match($0, /d="[^"]*"/)) { d = substr($0, RSTART + 3, RLENGTH - 4)
		$0 = substr($0, RSTART + RLENGTH); n = split(d, t, " "); pts = 0; my = 1e9
		for (i = 1; i <= n; i++) if (t[i] == "L" || t[i] == "M") { pts++; if (t[i + 2] + 0 < my) my = t[i + 2] + 0 }
		if (pts > 20) { best += pts; if (my < bmy || bmy == "") bmy = my } } }
		END { print best, bmy }' "$1"
}
set -- $(curve spike.svg); sp=$1; sy=$2
set -- $(curve flat.svg); fp=$1; fy=$2
echo "# curve points: spike $sp (top y $sy), flat $fp (top y $fy)"
[ "${sp:-0}" -gt 100 ] && [ "$sp" -le 3600 ] &&
	ok "the image's curve has $sp points for 10^6 samples (<= 4 per pixel column of 900)" ||
	not_ok "image curve points: $sp"
awk -v a="$sy" -v b="$fy" 'BEGIN { exit !(a + 100 < b) }' &&
	ok "the one-sample spike reaches y $sy, the flat profile only $fy" ||
	not_ok "spike top $sy vs flat $fy"
done_testing

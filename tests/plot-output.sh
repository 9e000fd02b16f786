#!/bin/sh
# plot-output.sh - plot output=FILE: the .txt file holds exactly what the
# script prints; images are PNG, SVG or PDF when pave has cairo, and a
# clear error otherwise; a bad file name changes nothing.
. "$top_srcdir/tests/lib/ptest.sh"
work=$(mktemp -d "${TMPDIR:-/tmp}/pave-plotout.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT INT TERM
cd "$work" || exit 1
csv="$top_srcdir/tests/sessions/plot_powerlaw.csv"
load="W = load $csv; set width 90; set height 30"

"$PAVE" -c "$load; plot W loglog title=t" | sed 1d > printed
"$PAVE" -c "$load; plot W loglog title=t output=plot.txt" > said 2> err
check "output=plot.txt says where it went" grep -qx "plot written to plot.txt" said
check "the file is what the script prints" cmp -s printed plot.txt
check "90 columns at most" awk 'length > 90 { exit 1 }' plot.txt
[ "$(wc -l < plot.txt)" -eq 30 ] && ok "30 lines" || not_ok "$(wc -l < plot.txt) lines"

if grep -q '^#define HAVE_CAIRO 1' "$top_builddir/config.h"; then
	for f in png svg pdf; do
		"$PAVE" -c "$load; plot W output=w.$f" > /dev/null 2> err
		check "output=w.$f written" test -s "w.$f"
	done
	check "PNG signature" sh -c "head -c 8 w.png | od -An -c | grep -q 'P   N   G'"
	check "SVG document" grep -q '<svg' w.svg
	check "PDF document" sh -c "head -c 5 w.pdf | grep -q '%PDF-'"
	check "no temporary file left" sh -c "! ls *.tmp 2>/dev/null | grep -q ."
else
	"$PAVE" -c "$load; plot W output=w.png" > /dev/null 2> err; st=$?
	[ $st -eq 1 ] && grep -q "built without cairo" err && ok "no cairo: a clear error" || not_ok "no cairo: $(cat err)"
	check "no file written" test ! -e w.png
fi
"$PAVE" -c "$load; plot W output=nodir/w.txt" > /dev/null 2> err; st=$?
[ $st -eq 1 ] && grep -q "nodir/w.txt" err && ok "an unwritable file is an error naming it" || not_ok "bad dir: $(cat err)"
done_testing

#!/bin/sh
# spectrum-erd.sh - spectra, coherency and the Parkhilovski checks on the
# real two-track survey ../shared/data/external/basic.erd (which may not be
# redistributed; skipped when absent).  A golden test of the numbers: the
# output is compared with tests/ref/spectrum_basic_erd.out (PAVE_UPDATE=1
# rewrites it).  The Welch rows and the coherency were checked once against
# scipy.signal.welch/csd on the same file (agreement to ~1e-15; see the
# commit message), the rest follows from them.
. "$top_srcdir/tests/lib/ptest.sh"
f="$top_srcdir/../shared/data/external/basic.erd"
want="$top_srcdir/tests/ref/spectrum_basic_erd.out"
[ -f "$f" ] || skip_all "no ../shared/data/external/basic.erd"
got=$("$PAVE" -c "E = load $f
S = psd E method=welch segment=2048 prewhiten=no
print S.dof; print S.ms; print S.var
B = psd E lags=1000 prewhiten=no lagwindow=hamming
print B.dof; print B.ms
G = coherency E method=welch segment=2048 prewhiten=no
print G.threshold
X = csd E method=welch segment=2048 prewhiten=no
print X.quad_db
D = detrend E
M = decompose D track_width=1.7m
print M.rho_max; print M.rho_lag; print M.evenness
H = histogram D
print H.chi2; print H.dof
K = peaks D level=3
print K.left.crossings; print K.left.expected
set digits 10
T = psd E method=welch segment=128 prewhiten=no
print T
U = coherency E method=welch segment=128 prewhiten=no
print U" 2>&1 | sed "s|$f|basic.erd|")
if [ -n "$PAVE_UPDATE" ]; then
	printf '%s\n' "$got" > "$want"
	ok "updated $want"
elif [ "$got" = "$(cat "$want")" ]; then
	ok "basic.erd: psd, csd, coherency, decompose, histogram, peaks as before"
else
	printf '%s\n' "$got" | diff -u "$want" - | head -40 | sed 's/^/# /'
	not_ok "basic.erd: output differs from tests/ref/spectrum_basic_erd.out"
fi
done_testing

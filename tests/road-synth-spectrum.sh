#!/bin/sh
# road-synth-spectrum.sh - synth checked with the spectrum commands (psd,
# coherency): the estimate of a synthesised profile lies inside its
# chi-square band of the target spectrum, evaluated here from eq 4.2.3 by
# awk, in >= 90 % of rows; the coherency of a two-track synthesis lies
# inside its error band of the isotropic g in >= 90 % of rows, for w = 1
# where g = exp(-2 pi n 2b) (tech-refs 9; evaluated by awk); and on the
# real survey ../shared/data/external/basic.erd (skipped when absent) psd,
# coherency, fit and classify run.
. "$top_srcdir/tests/lib/ptest.sh"
tmp=${TMPDIR:-/tmp}/pave-road-$$
mkdir -p "$tmp" || exit 1
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1

# fraction of rows of FILE (n,J,lower,upper) in [lo, hi] c/m whose band
# holds J0 (n/n0)^-w1 below n0 = 1/(2 pi), ^-w2 above
inside() { # FILE J0 W1 W2 LO HI
	awk -F, -v J0="$2" -v w1="$3" -v w2="$4" -v lo="$5" -v hi="$6" '
		NR == 1 { next }
		$1 >= lo && $1 <= hi {
			n0 = 1 / (2 * 3.141592653589793)
			t = J0 * ($1 / n0) ^ ($1 <= n0 ? -w1 : -w2)
			tot++; if ($3 <= t && t <= $4) in_++
		}
		END { printf "%.4f %d\n", in_ / tot, tot }' "$1"
}

for r in "A 13e-6 2.10 1.42" "B 28.4e-6 3.30 1.48" "C 870e-6 1.80 0.57"; do
	set -- $r
	for amp in fixed random; do
		"$PAVE" -c "R = road route=$1 band=0.002:10
P = synth R length=26214.4m dx=0.05m amplitudes=$amp seed=31
S = psd P method=welch segment=4096
save S s.csv" > /dev/null 2>&1 || { not_ok "route $1 $amp: pave failed"; continue; }
		# from 8 bins (past the window's bias at the lowest n) to 0.9 Nyquist
		res=$(inside s.csv "$2" "$3" "$4" 0.039 9)
		frac=${res% *}
		if awk -v f="$frac" 'BEGIN { exit !(f >= 0.90) }'; then
			ok "route $1, $amp amplitudes: psd inside its 95% band of eq 4.2.3 in $frac of ${res#* } rows"
		else
			not_ok "route $1, $amp amplitudes: psd inside its band in only $frac of ${res#* } rows"
		fi
	done
done

# two tracks, w = 1: g = exp(-2 pi n d), d = 1.2 m
"$PAVE" -c "R = road single J0=20cm3 w=1 band=0.002:10
P = synth R length=26214.4m dx=0.05m tracks=2 track=1.2m amplitudes=random seed=5
C = coherency P method=welch segment=4096
save C c.csv" > /dev/null 2>&1 || not_ok "two-track synth and coherency failed"
res=$(awk -F, 'NR == 1 { next } $1 >= 0.039 && $1 <= 2 {
		t = exp(-2 * 3.141592653589793 * $1 * 1.2)
		tot++; if ($4 <= t && t <= $5) in_++
	} END { printf "%.4f %d\n", in_ / tot, tot }' c.csv)
frac=${res% *}
if awk -v f="$frac" 'BEGIN { exit !(f >= 0.90) }'; then
	ok "two tracks 1.2 m apart: coherency inside its band of exp(-2 pi n 2b) in $frac of ${res#* } rows"
else
	not_ok "two tracks: coherency inside its band in only $frac of ${res#* } rows"
fi

d="$top_srcdir/../shared/data/external/basic.erd"
if [ -f "$d" ]; then
	out=$("$PAVE" -c "E = load $d
D = detrend E method=linear
S = psd D method=welch
C = coherency D method=welch
F = classify S
print F.iso" 2>&1)
	if [ $? -eq 0 ]; then
		ok "basic.erd: psd, coherency and classify run"
		echo "$out" | sed -n '/^fit over/,/^F:/p' | sed 's/^/# /'
	else
		not_ok "basic.erd: $out"
	fi
else
	ok "# SKIP no ../shared/data/external/basic.erd"
fi
done_testing

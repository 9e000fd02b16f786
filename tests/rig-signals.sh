#!/bin/sh
# rig-signals.sh - wheels, simulate and rig through the command language,
# checked with pave's own spectrum commands and awk:
#  - the psd of each wheel signal of route B (method fft) lies inside its
#    chi-square band of J(f/v)/v (eq 5.4.7-5.4.8, J from eq 4.2.3
#    evaluated by awk) in >= 90 % of rows; method cosines: the rms;
#  - csd of z1, z2: the phase is -2 pi f a/v within 3 sd in >= 90 % of rows;
#  - coherency of z1, z3 for w = 1: g = exp(-2 pi n 2b) at n = f/v;
#  - from a measured profile: z2 is z1 a/dx samples later, exactly;
#  - save writes the rig controller's CSV header and an ERD in time;
#  - end to end (the rig test of chapter 5): route B -> wheels -> simulate
#    the quarter car of vehicle B at 48 km/h -> psd of the front spring
#    force inside its band of response's prediction (fig 62) in >= 90 %.
. "$top_srcdir/tests/lib/ptest.sh"
tmp=${TMPDIR:-/tmp}/pave-rig-$$
mkdir -p "$tmp" || exit 1
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
cp "$top_srcdir/data/vehicles/vehicle_b.veh" vb.veh

# fraction of rows of FILE (f,S,lower,upper) in [lo, hi] Hz whose band holds
# J(f/v)/v of route B
inside_b() { # FILE V LO HI
	awk -F, -v v="$2" -v lo="$3" -v hi="$4" '
		NR == 1 { next }
		$1 >= lo && $1 <= hi {
			n0 = 1 / (2 * 3.141592653589793); n = $1 / v
			t = 28.4e-6 * (n / n0) ^ (n <= n0 ? -3.30 : -1.48) / v
			tot++; if ($3 <= t && t <= $4) in_++
		}
		END { printf "%.4f %d\n", in_ / tot, tot }' "$1"
}
atleast() { awk -v f="$1" -v m="$2" 'BEGIN { exit !(f >= m) }'; }

"$PAVE" -c "R = road route=B
W = wheels R speed=20 wheelbase=2.5 duration=400 dt=0.01 amplitudes=random seed=3
S1 = psd W channel=z1 method=welch segment=1024
S2 = psd W channel=z2 method=welch segment=1024
S3 = psd W channel=z3 method=welch segment=1024
S4 = psd W channel=z4 method=welch segment=1024
save S1 s1.csv
save S2 s2.csv
save S3 s3.csv
save S4 s4.csv" > /dev/null 2>&1 || not_ok "wheels and psd failed"
for c in 1 2 3 4; do
	res=$(inside_b s$c.csv 20 0.8 45)
	if atleast "${res% *}" 0.9; then
		ok "fft: psd of z$c inside its band of J(f/v)/v in ${res% *} of ${res#* } rows"
	else
		not_ok "fft: psd of z$c inside its band in only ${res% *} of ${res#* } rows"
	fi
done
# method=cosines: a finite sum of random frequencies has no chi-square
# scatter per band (test_rig checks its octave shares); here its mean
# square against the spectrum's, within 10 % (the record's mean square
# scatters: terms closer than 1/T in frequency do not average out)
out=$("$PAVE" -c "R = road route=B band=0.01:2.5
W = wheels R speed=20 wheelbase=2.5 duration=400 dt=0.01 method=cosines terms=1000 seed=3
T = stats W
echo \${T.z1.rms} \${T.z4.rms} \${R.rms}" 2>&1 | tail -1)
if echo "$out" | awk '{ for (i = 1; i <= 2; i++) if ($i / $3 < 0.9 || $i / $3 > 1.1) exit 1 }'; then
	ok "cosines: rms of z1, z4 near the spectrum's (z1 z4 R: $out)"
else
	not_ok "cosines: rms of z1, z4 far from the spectrum's (z1 z4 R: $out)"
fi

# the rear delay in the phase of the cross spectrum
"$PAVE" -c "R = road route=B
W = wheels R speed=20 wheelbase=2.5 duration=200 dt=0.01 seed=4
C = csd W channel=z1,z2 method=welch segment=1024
save C c.csv" > /dev/null 2>&1 || not_ok "csd failed"
# columns f,co,quad,phase,S1,S2; sd of the phase sqrt(1 - g2)/(|g| sqrt(dof))
dof=$("$PAVE" -c "R = road route=B
W = wheels R speed=20 wheelbase=2.5 duration=200 dt=0.01 seed=4
C = csd W channel=z1,z2 method=welch segment=1024
print C.dof" 2>/dev/null | tail -1)
res=$(awk -F, -v dof="$dof" 'NR == 1 { next } $1 <= 40 {
		pi = 3.141592653589793
		d = $4 + 2 * pi * $1 * 2.5 / 20
		d = d - 2 * pi * int((d + (d > 0 ? pi : -pi)) / (2 * pi))
		g2 = ($2 * $2 + $3 * $3) / ($5 * $6); if (g2 > 1) g2 = 1
		sd = sqrt(1 - g2) / (sqrt(g2) * sqrt(dof))
		tot++; if (d <= 3 * sd + 1e-9 && -d <= 3 * sd + 1e-9) in_++
	} END { printf "%.4f %d\n", in_ / tot, tot }' c.csv)
if atleast "${res% *}" 0.9; then
	ok "phase of S_12 = -2 pi f a/v within 3 sd in ${res% *} of ${res#* } rows (dof $dof)"
else
	not_ok "phase of S_12 off in $(awk -v f="${res% *}" 'BEGIN{print 1-f}') of ${res#* } rows"
fi

# coherency of the two sides: w = 1 gives g = exp(-2 pi n d), d = 1.2 m
"$PAVE" -c "R = road single J0=20cm3 w=1 band=0.002:10
W = wheels R speed=10 wheelbase=2.5 track=1.2 duration=2000 dt=0.02 amplitudes=random seed=5
C = coherency W channel=z1,z3 method=welch segment=2048
save C g.csv" > /dev/null 2>&1 || not_ok "coherency failed"
res=$(awk -F, 'NR == 1 { next } $1 >= 0.2 && $1 <= 15 {
		t = exp(-2 * 3.141592653589793 * $1 / 10 * 1.2)
		tot++; if ($4 <= t && t <= $5) in_++
	} END { printf "%.4f %d\n", in_ / tot, tot }' g.csv)
if atleast "${res% *}" 0.9; then
	ok "coherency of z1, z3 inside its band of exp(-2 pi (f/v) 2b) in ${res% *} of ${res#* } rows"
else
	not_ok "coherency of z1, z3 inside its band in only ${res% *} of ${res#* } rows"
fi

# a measured two-track profile: dt = dx/v, a = 12 dx: z2 = z1 12 samples on
"$PAVE" -c "R = road route=B
P = synth R length=1000m dx=0.1m tracks=2 seed=8
W = wheels P speed=10 wheelbase=1.2
save W w.csv
save W w.erd" > out.txt 2>&1 || not_ok "wheels from a profile failed: $(cat out.txt)"
head -1 w.csv > head.txt
if [ "$(cat head.txt)" = "t[s],z1[m],z2[m],z3[m],z4[m]" ]; then
	ok "save W w.csv: header t[s],z1[m],z2[m],z3[m],z4[m]"
else
	not_ok "save W w.csv: header $(cat head.txt)"
fi
res=$(awk -F, 'NR > 1 { z1[NR] = $2; z2[NR] = $3; z3[NR] = $4; z4[NR] = $5; n = NR }
	END { for (i = 2; i + 12 <= n; i++) {
		d = z2[i + 12] - z1[i]; if (d < 0) d = -d; if (d > w) w = d
		d = z4[i + 12] - z3[i]; if (d < 0) d = -d; if (d > w) w = d }
		print w, n - 1 }' w.csv)
if awk -v w="${res% *}" 'BEGIN { exit !(w <= 1e-9) }'; then
	ok "measured profile: z2, z4 are z1, z3 12 samples later (max diff ${res% *} m over ${res#* } samples)"
else
	not_ok "measured profile: rear differs from the delayed front by ${res% *} m"
fi
if sed -n 2p w.erd | grep -q '^ *4, *9987, *-1, *1, *5, *0.01, *-1,$' &&
	grep -q '^XUNITS  s$' w.erd && grep -q '^UNITSNAMmm      mm      mm      mm      $' w.erd; then
	ok "save W w.erd: 4 channels of 9987 samples at 0.01 s, in mm"
else
	not_ok "save W w.erd: header $(sed -n 2,6p w.erd | tr '\n' '|')"
fi

# the rig test end to end: route B, vehicle B (quarter car, fig 62)
"$PAVE" -c "B = vehicle vb.veh
RB = road route=B
Q = edit B model=quarter
W = wheels RB speed=48km/h vehicle=Q duration=800 dt=0.005 amplitudes=random seed=62
F = simulate Q W output=spring.force
S = psd F method=welch segment=4096
R = response Q road=RB speed=48km/h output=spring.force f=0.2:40Hz:4000
save S s.csv
save R r.csv" > e2e.txt 2>&1 || not_ok "end to end failed: $(cat e2e.txt)"
# R: f,alpha... find the S column by name
res=$(awk -F, 'FNR == 1 { if (NR == 1) { for (i = 1; i <= NF; i++) if ($i ~ /^S\[/) sc = i }; next }
	NR == FNR { n++; rf[n] = $1; rs[n] = $sc; next }
	$1 >= 0.3 && $1 <= 30 {
		while (j < n && rf[j + 1] < $1) j++
		t = rs[j] + ($1 - rf[j]) / (rf[j + 1] - rf[j]) * (rs[j + 1] - rs[j])
		tot++; if ($3 <= t && t <= $4) in_++
	} END { printf "%.4f %d\n", in_ / tot, tot }' r.csv s.csv)
if atleast "${res% *}" 0.9; then
	ok "rig test: psd of the simulated front spring force inside its band of response's prediction (fig 62) in ${res% *} of ${res#* } rows"
else
	not_ok "rig test: psd of the front spring force inside its band in only ${res% *} of ${res#* } rows"
fi
done_testing

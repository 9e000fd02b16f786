#!/bin/sh
# road-fit-defaults.sh - the fit after every default (issue 9): profiles
# synthesised from the thesis' routes A, B, C (table 6) and an ISO 8608
# class mean, detrended, estimated and fitted with the defaults, must give
# back the law they were made from within 3 of the fit's own standard
# errors (J0.se, w1.se, w2.se; Gd.se for the ISO model).  Before issue 9
# the default fit started below the detrend's pass frequency: route A
# gave w1 1.48 for 2.10.
. "$top_srcdir/tests/lib/ptest.sh"
# law MODEL-KEYS TRUTH...: "name truth fieldse" triples follow the model
fit_check() {
	label=$1 model=$2 fitargs=$3; shift 3
	out=$("$PAVE" -c "set seed 1972
A = road $model
P = synth A length=4000m dx=0.1m
D = detrend P
S = psd D
F = fit S $fitargs
set digits 12
echo J0=\${F.J0} J0se=\${F.J0.se} w1=\${F.w1} w1se=\${F.w1.se} w2=\${F.w2} w2se=\${F.w2.se} Gd=\${F.Gd} Gdse=\${F.Gd.se} n1=\${F.n1} pass=\${D.n_pass}" 2>&1 | tail -1)
	while [ $# -gt 0 ]; do
		name=$1 truth=$2; shift 2
		got=$(printf '%s\n' "$out" | tr ' ' '\n' | sed -n "s/^$name=//p")
		se=$(printf '%s\n' "$out" | tr ' ' '\n' | sed -n "s/^${name}se=//p")
		check "$label: $name = $got within 3 standard errors ($se) of $truth" \
			awk -v g="$got" -v t="$truth" -v s="$se" 'BEGIN { d = g - t; if (d < 0) d = -d; exit !(g != "" && s > 0 && d <= 3 * s) }'
	done
	n1=$(printf '%s\n' "$out" | tr ' ' '\n' | sed -n 's/^n1=//p')
	pass=$(printf '%s\n' "$out" | tr ' ' '\n' | sed -n 's/^pass=//p')
	check "$label: the fit starts at $n1 c/m, above the detrend's pass frequency $pass" \
		awk -v a="$n1" -v p="$pass" 'BEGIN { exit !(a + 0 >= p + 0 && p + 0 > 0) }'
}
fit_check "route A" "route=A band=0.002:10" "" J0 13e-6 w1 2.10 w2 1.42
fit_check "route B" "route=B band=0.002:10" "" J0 28.4e-6 w1 3.30 w2 1.48
fit_check "route C" "route=C band=0.002:10" "" J0 870e-6 w1 1.80 w2 0.57
fit_check "ISO class D" "iso8608 class=D band=0.002:10" "model=iso" Gd 1024e-6
done_testing

#!/bin/sh
# budget.sh - typos that used to take the machine (issue 10): each ends at
# once with an error naming the key and the size, using little memory.
# Peak memory is measured by /usr/bin/time (getrusage's ru_maxrss); the
# bound is 200 MB and the time bound a generous 5 s (timing is not what is
# tested; a run that builds the filter first takes minutes).
. "$top_srcdir/tests/lib/ptest.sh"
[ -x /usr/bin/time ] || skip_all "/usr/bin/time not installed (Debian package time)"
work=$(mktemp -d "${TMPDIR:-/tmp}/pave-budget.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT INT TERM
cd "$work" || exit 1
ln -s "$top_srcdir/data" data
P='P = load data/surveys/demo_two_track.csv'
V='B = vehicle data/vehicles/vehicle_b.veh; S = road route=B'

# case DESCRIPTION MESSAGE SETUP STATEMENT
case_() {
	/usr/bin/time -f '%e %M' -o rusage "$PAVE" -c "$3" -c "$4" > out 2> err; st=$?
	msg=$(grep '^-c:1: error: ' err | head -1 | sed 's/^-c:1: error: //')
	set -- "$1" "$2" $(tail -n 1 rusage)
	if [ $st -eq 1 ] && [ "$msg" = "$2" ]; then ok "$1: the message"
	else not_ok "$1 ($st): '$msg'"; fi
	awk -v s="$3" -v kb="$4" 'BEGIN { exit !(s < 5 && kb < 200000) }' \
		&& ok "$1: $3 s, peak $4 kB" || not_ok "$1: $3 s, peak $4 kB"
}

case_ "detrend half=1e8" \
	"'P' has 20001 samples, too few for a filter of 200000001 weights (2e+07 m) when ends are dropped" \
	"$P" "D = detrend P half=100000000"
case_ "detrend wavelength=1e6m" \
	"'P' has 20001 samples, too few for a filter of 60000001 weights (6e+06 m) when ends are dropped" \
	"$P" "D = detrend P wavelength=1e6m"
case_ "detrend method=average length=1e9m" \
	"'P' has 20001 samples, too few for a filter of 10000000001 weights (1e+09 m) when ends are dropped" \
	"$P" "D = detrend P method=average length=1e9m"
case_ "filter dx=1e-9m" \
	"dx=1e-09 m: a filter of 300000000001 weights needs 36 TiB, more than the memory budget of 1 GiB (set memory to change it)" \
	"set memory 1GiB" "F = filter dx=1e-9m"
case_ "synth length=1e7m dx=0.1m" \
	"length=1e7m: a synthesis of that many samples needs 5.96 GiB, more than the memory budget of 1 GiB (set memory to change it)" \
	"set memory 1GiB; RB = road route=B" "S = synth RB length=1e7m dx=0.1m"
case_ "sweep of 10 million speeds" \
	"values=1:40m/s:10000000: 10000000 values, more than the 100000 a sweep takes" \
	"$V" "W = sweep B param=speed values=1:40m/s:10000000 road=S output=body.acc"

# the budget itself
out=$("$PAVE" -c 'set memory 512MB; show memory'); st=$?
[ $st -eq 0 ] && [ "$out" = "memory   488 MiB  # memory budget of one statement (512MB, 2GiB)" ] \
	&& ok "set memory 512MB; show memory" || not_ok "show memory ($st): '$out'"
"$PAVE" -c 'show' | grep -qx 'memory   default  # memory budget of one statement (512MB, 2GiB)' \
	&& ok "show lists the unset budget as default" || not_ok "show: $("$PAVE" -c show)"
"$PAVE" -c 'set memory 3parsecs' 2> err; st=$?
[ $st -eq 1 ] && grep -q "^-c:1: error: '3parsecs': unknown size unit 'parsecs' (expected one of: B, kB, MB, GB, TB, KiB, MiB, GiB, TiB)$" err \
	&& ok "a bad size unit" || not_ok "bad unit ($st): $(cat err)"
"$PAVE" -c 'set memory 1kB' 2> err; st=$?
[ $st -eq 1 ] && grep -q "^-c:1: error: set memory: '1kB' is out of range (16 MiB to 1 TiB)$" err \
	&& ok "a budget too small" || not_ok "small ($st): $(cat err)"
# a budget of 16 MiB refuses what the default allows, and says so
out=$("$PAVE" -c 'RB = road route=B' -c 'S = synth RB length=10000m dx=0.1m' 2>&1); st=$?
[ $st -eq 0 ] && ok "100000 samples fit the default budget" || not_ok "default: $out"
"$PAVE" -c 'set memory 16MiB; RB = road route=B' -c 'S = synth RB length=100000m dx=0.1m' > /dev/null 2> err; st=$?
[ $st -eq 1 ] && grep -qx -- "-c:1: error: length=100000m: a synthesis of that many samples needs 61 MiB, more than the memory budget of 16 MiB (set memory to change it)" err \
	&& ok "1 million samples do not fit 16 MiB" || not_ok "16 MiB ($st): $(cat err)"
done_testing

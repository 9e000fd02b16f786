#!/bin/sh
# sigint.sh - Ctrl-C (a real SIGINT) stops a long statement in the loops
# that poll the flag (base/interrupt.h): the 7-DOF response over 5 million
# frequencies (pv_response_eval, ~3 s) and agree of two million-sample runs
# over +-100 m of lags (pv_agree_best, ~2 s), each sent SIGINT 0.5 s after
# it started, end "interrupted" with status 130 within 1 s of the signal,
# without running the statements after it.  tests/unit/test_interrupt.c
# checks each polling command with the flag raised in-process.
. "$top_srcdir/tests/lib/ptest.sh"
work=$(mktemp -d "${TMPDIR:-/tmp}/pave-intr.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT INT TERM

env --default-signal=INT true 2> /dev/null ||
	skip_all "env --default-signal (coreutils 8.31) not available"

now_ms() { echo $(($(date +%s%N) / 1000000)); }

# stopped NAME STATEMENT...: the statements run after a marker file is
# saved; a background job starts with SIGINT ignored (POSIX), so env gives
# it back its default
stopped() {
	name=$1
	shift
	rm -f "$work/started.csv"
	env --default-signal=INT "$PAVE" "$@" -c 'LAST = road route=B' \
		> "$work/int.out" 2> "$work/int.err" &
	pid=$!
	i=0
	while [ $i -lt 600 ] && [ ! -s "$work/started.csv" ]; do sleep 0.05; i=$((i + 1)); done
	sleep 0.5
	kill -INT $pid
	t0=$(now_ms)
	i=0
	while [ $i -lt 600 ] && kill -0 $pid 2> /dev/null; do sleep 0.02; i=$((i + 1)); done
	t1=$(now_ms)
	if kill -0 $pid 2> /dev/null; then
		kill -9 $pid
		not_ok "$name: pave still ran 12 s after SIGINT"
		return
	fi
	wait $pid
	st=$?
	if [ $st -eq 130 ] && grep -q 'error: interrupted' "$work/int.err" &&
	   ! grep -q '^LAST:' "$work/int.out"; then
		ok "$name: SIGINT 0.5 s in: 'interrupted', status 130, the rest not run"
	else
		not_ok "$name: status $st, $(cat "$work/int.err")"
	fi
	if [ $((t1 - t0)) -le 1000 ]; then
		ok "$name: ended $((t1 - t0)) ms after the signal (within 1 s)"
	else
		not_ok "$name: ended $((t1 - t0)) ms after the signal (more than 1 s)"
	fi
}

stopped "response of the 7-DOF car, 5e6 frequencies" \
	-c 'V = vehicle new full' -c 'RB = road route=B' \
	-c "save RB $work/started.csv" \
	-c 'R = response V road=RB speed=20 output=body.acc f=0.1:100Hz:5000000'
stopped "agree over 2001 lags of 10^6 samples" \
	-c 'RB = road route=B' -c 'P = synth RB length=100000m dx=0.1m seed=1' \
	-c 'Q = synth RB length=100000m dx=0.1m seed=2' \
	-c "save RB $work/started.csv" -c 'A = agree P Q maxlag=100m'
done_testing

#!/bin/sh
# sigint.sh - Ctrl-C (a real SIGINT) stops a long statement in the loops
# that poll the flag (base/interrupt.h): the 7-DOF response over 5 million
# frequencies (pv_response_eval, ~3 s) and agree of two million-sample runs
# over +-100 m of lags (pv_agree_best, ~2 s), each sent SIGINT 0.5 s after
# it started, end "interrupted" with status 130 promptly (in processor
# time: see stopped), without running the statements after it.
# tests/unit/test_interrupt.c checks each polling command with the flag
# raised in-process.
. "$top_srcdir/tests/lib/ptest.sh"
work=$(mktemp -d "${TMPDIR:-/tmp}/pave-intr.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT INT TERM

env --default-signal=INT true 2> /dev/null ||
	skip_all "env --default-signal (coreutils 8.31) not available"

# stopped NAME STATEMENT...: the statements run after a marker file is
# saved; a background job starts with SIGINT ignored (POSIX), so env gives
# it back its default.  SIGINT goes when pave has worked 0.5 s of
# processor time past the marker (inside the long statement, however
# loaded the machine); "promptly" is in processor time too: at most
# 1 s of it from the signal to the error message (the statement's rest
# would take seconds; what exit takes after it is left out: under ASan
# its leak check scans the whole heap), and the clock only for a hang
# (60 s).
stopped() {
	name=$1
	shift
	rm -f "$work/started.csv"
	env --default-signal=INT "$PAVE" "$@" -c 'LAST = road route=B' \
		> "$work/int.out" 2> "$work/int.err" &
	pid=$!
	i=0
	while [ $i -lt 1200 ] && [ ! -s "$work/started.csv" ] && alive $pid; do
		sleep 0.05; i=$((i + 1))
	done
	wait_cpu $pid 500 || { not_ok "$name: pave ended before it had worked 0.5 s past the marker"; wait $pid; return; }
	c0=$(cpu_ms $pid) c1=
	kill -INT $pid
	t0=$(now_ms)
	i=0
	while [ $i -lt 3000 ] && alive $pid; do
		c=$(cpu_ms $pid) && c1=$c
		grep -q 'error: interrupted' "$work/int.err" && break
		sleep 0.02; i=$((i + 1))
	done
	while [ $i -lt 3000 ] && alive $pid; do sleep 0.02; i=$((i + 1)); done
	t1=$(now_ms)
	if alive $pid; then
		kill -9 $pid
		not_ok "$name: pave still ran 60 s after SIGINT"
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
	used=$((${c1:-$c0} - c0))
	if [ $used -le 1000 ]; then
		ok "$name: stopped after $used ms of processor time (ended $((t1 - t0)) ms after on the clock)"
	else
		not_ok "$name: went on for $used ms of processor time after the signal (ended $((t1 - t0)) ms after on the clock)"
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

#!/bin/sh
# threads.sh - `set threads` (base/threads.h) changes nothing but the
# speed: tests/threads-psd.pave (Welch and BT psd, csd, coherency of a
# 1.2 million-sample two-track profile; Welch also streamed from a file
# in pieces) run with threads 1, 2 and 4 prints
# the same bytes (at 17 digits) and saves the same CSV files (shortest
# round-trip decimals, so the same doubles); Ctrl-C (SIGINT) during a
# threaded BT psd of 10^7 samples ends the statement "interrupted" and
# the script with status 130; the setting's own errors and show.
. "$top_srcdir/tests/lib/ptest.sh"
work=$(mktemp -d "${TMPDIR:-/tmp}/pave-threads.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT INT TERM

for t in 1 2 4; do
	mkdir "$work/$t"
	(cd "$work/$t" && PAVE_STREAM_CHUNK=100000 "$PAVE" -D T=$t -D DIR=. "$top_srcdir/tests/threads-psd.pave" > out 2>&1)
	[ $? -eq 0 ] && ok "threads $t: the script runs" || not_ok "threads $t: $(tail -2 "$work/$t/out")"
done
for t in 2 4; do
	if cmp -s "$work/1/out" "$work/$t/out"; then ok "threads $t: printed output = threads 1 ($(wc -l < "$work/1/out") lines)"
	else not_ok "threads $t: printed output differs from threads 1"; fi
	for f in W B X Y H F; do
		if [ -s "$work/1/$f.csv" ] && cmp -s "$work/1/$f.csv" "$work/$t/$f.csv"; then
			ok "threads $t: $f.csv = threads 1 ($(wc -l < "$work/1/$f.csv") rows)"
		else
			not_ok "threads $t: $f.csv differs from threads 1"
		fi
	done
done

if [ -s "$work/1/F.csv" ] && cmp -s "$work/1/W.csv" "$work/1/F.csv"; then
	ok "psd file= streamed in pieces of 100000 rows = psd in memory (same bytes)"
else
	not_ok "psd file= streamed differs from psd in memory"
fi

# Ctrl-C: the statement running on two threads stops, the script ends.
# A background job starts with SIGINT ignored (POSIX), so env gives it
# back its default; the marker file says the synthesis is done (stdout
# to a file is buffered to the end).
if env --default-signal=INT true 2> /dev/null; then
	env --default-signal=INT "$PAVE" -c 'set threads 2' -c 'RB = road route=B' \
		-c 'P = synth RB length=500000m dx=0.05m' -c "save RB $work/started.csv" \
		-c 'S1 = psd P method=bt lags=20000' -c 'S2 = psd P method=bt lags=20000' \
		-c 'S3 = psd P method=bt lags=20000' -c 'S4 = psd P method=bt lags=20000' \
		-c 'S5 = psd P method=bt lags=20000' -c 'S6 = psd P method=bt lags=20000' \
		-c 'S7 = psd P method=bt lags=20000' -c 'S8 = psd P method=bt lags=20000' \
		> "$work/int.out" 2> "$work/int.err" &
	pid=$!
	i=0
	while [ $i -lt 600 ] && [ ! -s "$work/started.csv" ]; do sleep 0.1; i=$((i + 1)); done
	# in the first psd (0.2 s of processor time past the marker), however
	# loaded the machine
	wait_cpu $pid 200
	kill -INT $pid
	i=0
	while [ $i -lt 300 ] && kill -0 $pid 2> /dev/null; do sleep 0.1; i=$((i + 1)); done
	if kill -0 $pid 2> /dev/null; then
		kill -9 $pid
		not_ok "SIGINT: pave still ran 30 s after it"
	else
		wait $pid; st=$?
		if [ $st -eq 130 ] && grep -q 'error: interrupted' "$work/int.err" && ! grep -q '^S8:' "$work/int.out"; then
			ok "SIGINT during a threaded psd: 'interrupted', status 130, the rest not run"
		else
			not_ok "SIGINT: status $st, $(cat "$work/int.err")"
		fi
	fi
else
	ok "# SKIP env --default-signal (coreutils 8.31) not available"
fi

out=$("$PAVE" -c 'set threads 2' -c 'show threads'); st=$?
[ $st -eq 0 ] && [ "$out" = "threads  2  # threads of one spectrum (welch, bt; 1, 2, auto: the cores)" ] \
	&& ok "set threads 2; show threads" || not_ok "show threads ($st): '$out'"
out=$("$PAVE" -c 'set threads auto' -c 'show threads')
case $out in
"threads  auto ("[0-9]*")  #"*) ok "set threads auto: show gives the cores ($out)" ;;
*) not_ok "set threads auto: '$out'" ;;
esac
"$PAVE" -c 'show' | grep -qx 'threads  1  # threads of one spectrum (welch, bt; 1, 2, auto: the cores)' \
	&& ok "show: threads 1 by default" || not_ok "show: no default threads line"
for v in 0 65 2.5 many; do
	"$PAVE" -c "set threads $v" > /dev/null 2> "$work/err"; st=$?
	if [ $st -eq 1 ] && grep -q "^-c:1: error: set threads: '$v': expected a count from 1 to 64, or auto" "$work/err"; then
		ok "set threads $v: refused"
	else
		not_ok "set threads $v ($st): $(cat "$work/err")"
	fi
done
done_testing

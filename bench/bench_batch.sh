#!/bin/sh
# bench_batch.sh - batch throughput: scripts/batch over a dozen synthesised
# surveys (PAVE_BENCH_BATCH_ROWS rows each, default 400000, two tracks)
# with -j 1 and with -j 2 in the same run, in surveys per second; checks the
# two merged tables are equal.  Needs GNU parallel.
: "${PAVE:=./src/pave}"
: "${top_srcdir:=.}"
export PAVE
rows=${PAVE_BENCH_BATCH_ROWS:-400000}
command -v parallel > /dev/null || { echo "batch: GNU parallel not installed; skipped"; exit 0; }
work=$(mktemp -d "${TMPDIR:-/tmp}/pave-bench-batch.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT INT TERM
i=1
while [ $i -le 12 ]; do
	awk -v n="$rows" -v seed="$i" 'BEGIN { s = seed; l = 0; r = 0; print "x,left,right"
		for (k = 0; k < n; k++) {
			s = (s * 1103515245 + 12345) % 2147483648; l += (s / 2147483648 - 0.5) * 2e-3
			s = (s * 1103515245 + 12345) % 2147483648; r += (s / 2147483648 - 0.5) * 2e-3
			printf "%.6f,%.17g,%.17g\n", k * 0.025, l, r } }' > "$work/s$i.csv"
	i=$((i + 1))
done
cat > "$work/job.pave" <<'J'
P = load ${FILE}
I = iri P segment=100m
S = psd P method=welch
row FILE=${FILE} I.mri I.hri S.ms
J
cat "$work"/s*.csv > /dev/null
now() { date +%s.%N; }
t0=$(now)
"$top_srcdir/scripts/batch" -j 1 -o "$work/j1.csv" "$work/job.pave" "$work"/s*.csv || exit 1
t1=$(now)
"$top_srcdir/scripts/batch" -j 2 -o "$work/j2.csv" "$work/job.pave" "$work"/s*.csv || exit 1
t2=$(now)
same=$(cmp -s "$work/j1.csv" "$work/j2.csv" && echo "equal tables" || echo "TABLES DIFFER")
awk -v t0="$t0" -v t1="$t1" -v t2="$t2" -v rows="$rows" -v same="$same" 'BEGIN {
	a = t1 - t0; b = t2 - t1
	printf "batch: 12 surveys of %d rows: -j1 %.2f s (%.2f surveys/s), -j2 %.2f s (%.2f surveys/s): %.2fx on 2 cores; %s\n", rows, a, 12 / a, b, 12 / b, a / b, same }'

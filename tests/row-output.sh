#!/bin/sh
# row-output.sh - row output=FILE through the safe writer's appending
# (base/filewrite.h, pv_filea; issue 19 item 7): whole lines only (a
# file without a final line end is repaired first, never merged into),
# under a lock (many runs appending at once give one header and every
# row), only regular files (a FIFO, a device refused; standard output in
# place), read-only files refused; and formula-like text cells (= + - @)
# quoted with a ' as OWASP's CSV-injection advice says, raw=yes writing
# them as they are, numbers never touched.
. "$top_srcdir/tests/lib/ptest.sh"
work=$(mktemp -d "${TMPDIR:-/tmp}/pave-row.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT INT TERM
cd "$work" || exit 1

# a file without a final line end: the next row starts a line of its own
printf 'a\n1' > r.csv
"$PAVE" -q -c 'row a=2 output=r.csv' > /dev/null 2> err; st=$?
[ $st -eq 0 ] && [ "$(cat r.csv)" = "$(printf 'a\n1\n2')" ] &&
	ok "a\\\\n1 plus row a=2: a\\\\n1\\\\n2, not a\\\\n12" ||
	not_ok "no final line end ($st): $(od -c r.csv | head -2) $(cat err)"
printf 'a' > h.csv
"$PAVE" -q -c 'row a=2 output=h.csv' > /dev/null 2> err; st=$?
[ $st -eq 0 ] && [ "$(cat h.csv)" = "$(printf 'a\n2')" ] &&
	ok "a header without its line end is the header" ||
	not_ok "header alone ($st): $(od -c h.csv | head -2) $(cat err)"
printf 'b\n1\n' > o.csv
"$PAVE" -q -c 'row a=2 output=o.csv' > /dev/null 2> err; st=$?
[ $st -eq 1 ] && grep -q "'o.csv' has other columns than a" err &&
	[ "$(cat o.csv)" = "$(printf 'b\n1')" ] &&
	ok "other columns: refused, the file as it was" || not_ok "other columns ($st): $(cat err)"

# formula-like cells
"$PAVE" -q -c 'row f="=1+1" p=+x m=-x at=@x n=-1.5 e=-2e-3 q=+3 s="a b" output=f.csv' \
	> /dev/null 2> err; st=$?
[ $st -eq 0 ] && [ "$(sed -n 2p f.csv)" = "\"'=1+1\",\"'+x\",\"'-x\",\"'@x\",-1.5,-2e-3,+3,a b" ] &&
	ok "=1+1, +x, -x, @x quoted with a '; numbers as written" ||
	not_ok "formula cells ($st): $(cat f.csv) $(cat err)"
"$PAVE" -q -c 'row f="=1+1" p=+x m=-x at=@x raw=yes' > out 2> err; st=$?
[ $st -eq 0 ] && [ "$(sed -n 2p out)" = "=1+1,+x,-x,@x" ] && [ "$(sed -n 1p out)" = "f,p,m,at" ] &&
	ok "raw=yes writes them raw (and is no column)" || not_ok "raw=yes ($st): $(cat out) $(cat err)"
"$PAVE" -q -c 'row f="=1+1"' > out 2> err
[ "$(sed -n 2p out)" = "\"'=1+1\"" ] && ok "to standard output too" || not_ok "stdout: $(cat out)"
"$PAVE" -q -c 'row f=x raw=maybe' > out 2> err; st=$?
[ $st -eq 1 ] && grep -q "raw=maybe: expected one of: no, yes" err &&
	ok "raw= takes yes or no" || not_ok "raw=maybe ($st): $(cat err)"
"$PAVE" -q -c 'R = road route=B; F = fit R; row F.class output=c.csv' > /dev/null 2> err
[ "$(sed -n 2p c.csv)" = "Good" ] && ok "a text field without a formula sign: as it is" ||
	not_ok "text field: $(cat c.csv) $(cat err)"

# many runs appending at once: one header, every row, whole lines
i=0
while [ $i -lt 6 ]; do
	"$PAVE" -q -c "$(j=0; while [ $j -lt 20 ]; do echo "row run=$i k=$j output=m.csv"; j=$((j + 1)); done)" \
		> /dev/null 2>> merr &
	i=$((i + 1))
done
wait
[ "$(grep -c '^run,k$' m.csv)" = 1 ] && [ "$(head -1 m.csv)" = "run,k" ] &&
	[ "$(grep -c '^[0-5],[0-9]*$' m.csv)" = 120 ] && [ "$(wc -l < m.csv)" = 121 ] &&
	ok "6 runs of 20 rows at once: one header and 120 whole rows" ||
	not_ok "concurrent rows: $(grep -c . m.csv) lines, $(grep -c run m.csv) headers $(cat merr)"

# what is at the path
mkfifo fifo.csv
"$PAVE" -q -c 'row a=1 output=fifo.csv' > /dev/null 2> err; st=$?
[ $st -eq 1 ] && [ -p fifo.csv ] && grep -q "cannot write 'fifo.csv': it is a FIFO, expected a regular file" err &&
	ok "a FIFO: refused at once, still a FIFO" || not_ok "fifo ($st): $(cat err)"
"$PAVE" -q -c 'row a=1 output=/dev/null' > /dev/null 2> err; st=$?
[ $st -eq 1 ] && grep -q "it is a character device, expected a regular file" err &&
	ok "/dev/null: refused" || not_ok "/dev/null ($st): $(cat err)"
printf 'a\n1\n' > ro.csv
chmod 444 ro.csv
"$PAVE" -q -c 'row a=2 output=ro.csv' > /dev/null 2> err; st=$?
[ $st -eq 1 ] && grep -q "cannot write 'ro.csv': it is read-only" err && ! grep -q force err &&
	[ "$(cat ro.csv)" = "$(printf 'a\n1')" ] &&
	ok "a read-only file: refused (no force= advised), kept" || not_ok "read-only ($st): $(cat err)"
printf 'a\n1\n' > t.csv
ln -s t.csv l.csv
"$PAVE" -q -c 'row a=2 output=l.csv' > /dev/null 2> err; st=$?
[ $st -eq 0 ] && [ -L l.csv ] && [ "$(cat t.csv)" = "$(printf 'a\n1\n2')" ] &&
	ok "a link: its target appended to, the link kept" || not_ok "link ($st): $(cat err)"
printf 'a\n1\n' > log
"$PAVE" -q -c 'row a=2 output=/dev/stdout' >> log 2> err; st=$?
[ $st -eq 0 ] && [ "$(cat log)" = "$(printf 'a\n1\n2')" ] &&
	ok "output=/dev/stdout >> log: the row appended to the log" || not_ok "stdout >> log ($st): $(cat log) $(cat err)"
"$PAVE" -q -c 'row a=1 output=/dev/stdout
row a=2 output=/dev/stdout' | cat > piped
[ "$(cat piped)" = "$(printf 'a\n1\n2')" ] && ok "into a pipe: the header once" || not_ok "pipe: $(cat piped)"
done_testing

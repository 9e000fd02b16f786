#!/bin/sh
# size-limit.sh - issue 19 item 9: under a file-size limit (ulimit -f)
# every writer fails with EFBIG ("File too large") instead of pave being
# killed by SIGXFSZ (status 153) with a temporary left behind: main.c
# ignores SIGXFSZ, and the safe writer (base/filewrite.h) removes its
# temporary, or cuts an append back to whole lines.  save, detrend
# output=, row output= and the history of --line, each with the limit
# set in a shell that does not ignore SIGXFSZ itself (checked first, so
# the test can fail).
. "$top_srcdir/tests/lib/ptest.sh"
work=$(mktemp -d "${TMPDIR:-/tmp}/pave-fsize.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT INT TERM
cd "$work" || exit 1

# the bytes of one block of ulimit -f here, and a shell that dies of
# SIGXFSZ (so a pave that does not ignore it dies too)
(trap '' XFSZ; ulimit -f 1; head -c 5000 /dev/zero > probe) 2> /dev/null
B=$(wc -c < probe)
sh -c 'ulimit -f 1; head -c 5000 /dev/zero > probe2' 2> /dev/null; st=$?
[ "$st" -gt 128 ] && [ "$B" -ge 512 ] &&
	ok "a shell here dies of SIGXFSZ ($st; a block is $B bytes)" ||
	{ not_ok "SIGXFSZ is ignored here already ($st, $B): the test cannot fail"; done_testing; exit 1; }
lim=4
max=$((lim * B))
no_tmp() { ! ls -A | grep -q pave-tmp; }
# limited CMD...: CMD under the limit, its status in $st
limited() { (ulimit -f $lim; "$@"); st=$?; }

# save: a new file, and an old one replaced
limited "$PAVE" -q -c 'R = road route=B; S = synth R length=2000m dx=0.1m seed=1; save S big.csv' > out 2> err
[ $st -eq 1 ] && grep -q "cannot write 'big.csv': File too large" err && [ ! -e big.csv ] && no_tmp &&
	ok "save beyond the limit: EFBIG, no file, no temporary" || not_ok "save ($st): $(cat err) $(ls -A)"
echo old > big.csv
limited "$PAVE" -q -c 'R = road route=B; S = synth R length=2000m dx=0.1m seed=1; save S big.csv' > out 2> err
[ $st -eq 1 ] && [ "$(cat big.csv)" = old ] && no_tmp &&
	ok "over an old file: the old file kept" || not_ok "save over ($st): $(cat err)"

# detrend file= output=: a survey larger than the limit
awk 'BEGIN { print "x,z"; for (i = 0; i < 4000; i++) printf "%g,%.17g\n", i * 0.1, sin(i / 7) * 1e-3 }' > s.csv
limited "$PAVE" -q -c 'D = detrend file=s.csv method=average length=5m output=d.csv' > out 2> err
[ $st -eq 1 ] && grep -q "cannot write 'd.csv': File too large" err && [ ! -e d.csv ] && no_tmp &&
	ok "detrend output= beyond the limit: EFBIG, no file, no temporary" || not_ok "detrend ($st): $(cat err) $(ls -A)"

# row output=: a file at the limit, and one two bytes short of it (the
# row's line would be cut: it is taken back whole)
{ echo a; yes 1 | head -n $(((max - 2) / 2)); } > at.csv
[ "$(wc -c < at.csv)" -eq "$max" ] || not_ok "at.csv is $(wc -c < at.csv) bytes, not $max"
cp at.csv at.keep
limited "$PAVE" -q -c 'row a=222 output=at.csv' > out 2> err
[ $st -eq 1 ] && grep -q "cannot write 'at.csv': File too large" err && cmp -s at.csv at.keep &&
	ok "row output= to a file at the limit: EFBIG, the file as it was" || not_ok "row at ($st): $(cat err)"
head -c $((max - 2)) at.keep > near.csv
cp near.csv near.keep
limited "$PAVE" -q -c 'row a=222 output=near.csv' > out 2> err
[ $st -eq 1 ] && grep -q "cannot write 'near.csv': File too large" err && cmp -s near.csv near.keep &&
	ok "row output= two bytes short: the cut line taken back, whole lines only" ||
	not_ok "row near ($st): $(cat err); ends $(tail -c 8 near.csv | od -c | head -1)"

# the history of --line: the old history kept, said once, pave goes on
mkdir -p st/pave
yes 'print old_line' | head -n 300 > st/pave/history
cp st/pave/history hist.keep
printf 'echo one\necho two\n' > lines
(ulimit -f 1; XDG_STATE_HOME="$work/st" HOME="$work" "$PAVE" --line < lines > out 2> err); st=$?
[ $st -eq 0 ] && grep -q two out && cmp -s st/pave/history hist.keep &&
	[ "$(grep -c 'history not saved: cannot write .*File too large' err)" = 1 ] &&
	! ls -A st/pave | grep -q pave-tmp &&
	ok "--line's history beyond the limit: kept, warned once, the session ran" ||
	not_ok "history ($st): $(cat err) $(ls -A st/pave)"
done_testing

#!/bin/sh
# save-safe.sh - what save does to what is at the path (textfile.h):
# refuses devices, FIFOs and directories, writes through symbolic links,
# keeps permissions, refuses read-only files without force=yes, and never
# leaves a half-written file or (after the next save) a temporary behind,
# even when killed with SIGKILL in the middle (PAVE_SAVE_KILLS times, 30
# by default in make check; 200 were run by hand, see the commit log).
. "$top_srcdir/tests/lib/ptest.sh"
work=$(mktemp -d "${TMPDIR:-/tmp}/pave-save.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT INT TERM
cd "$work" || exit 1
ln -s "$top_srcdir/data" data
mk='RB = road route=B'

# expect_err DESCRIPTION MESSAGE PAVE-COMMANDS: fails with exactly MESSAGE
expect_err() {
	"$PAVE" -c "$mk" -c "$3" > out 2> err; st=$?
	if [ $st -eq 1 ] && [ "$(head -1 err)" = "-c:1: error: $2" ]; then ok "$1"
	else not_ok "$1 ($st): $(cat err)"; fi
}

expect_err "/dev/null stays a device" \
	"cannot write '/dev/null': it is a character device, expected a regular file" \
	"save RB /dev/null"
[ -c /dev/null ] && ok "and is still one" || not_ok "/dev/null is no device now"
mkfifo fifo
expect_err "a FIFO is refused" "cannot write 'fifo': it is a FIFO, expected a regular file" "save RB fifo"
[ -p fifo ] && ok "and is still a FIFO" || not_ok "fifo replaced"
mkdir folder
expect_err "a directory is refused" "cannot write 'folder': it is a directory, expected a regular file" "save RB folder"

echo old > target.csv
chmod 600 target.csv
ln -s target.csv link.csv
"$PAVE" -c "$mk" -c "save RB link.csv" > out 2> err
[ -L link.csv ] && [ "$(readlink link.csv)" = target.csv ] && ok "a symbolic link is kept" || not_ok "link replaced"
grep -q '^n\[c/m\],J\[m3\]' target.csv && ok "and its target written" || not_ok "target: $(head -2 target.csv)"
[ "$(stat -c %a target.csv)" = 600 ] && ok "a 0600 file stays 0600" || not_ok "mode $(stat -c %a target.csv)"
ln -s nowhere/x.csv dangling.csv
expect_err "a dangling link names the link" "cannot write 'dangling.csv': No such file or directory" "save RB dangling.csv"

echo keep > ro.csv
chmod 444 ro.csv
expect_err "a read-only file is refused (also for root)" \
	"cannot write 'ro.csv': it is read-only (save NAME FILE force=yes replaces it)" "save RB ro.csv"
[ "$(cat ro.csv)" = keep ] && ok "and kept" || not_ok "ro.csv changed"
"$PAVE" -c "$mk" -c "save RB ro.csv force=yes" > out 2> err; st=$?
[ $st -eq 0 ] && grep -q '^n\[c/m\]' ro.csv && [ "$(stat -c %a ro.csv)" = 444 ] \
	&& ok "force=yes replaces it, still 0444" || not_ok "force ($st): $(cat err) $(stat -c %a ro.csv)"
expect_err "force= takes yes or no" "force=maybe: expected one of: no, yes" "save RB x.csv force=maybe"

# a stale temporary of ours (a writer that is gone) is removed by the next
# save; one of a live writer, and files of other names, are not
sleep 30 & live=$!
sh -c 'exit 0' & dead=$!; wait $dead
touch ".x.csv.pave-tmp-$dead-AbCdEf" ".x.csv.pave-tmp-$live-GhIjKl" ".y.csv.pave-tmp-$dead-MnOpQr" ".x.csv.pave-tmp-$dead-short"
"$PAVE" -c "$mk" -c "save RB x.csv" > out 2> err
[ ! -e ".x.csv.pave-tmp-$dead-AbCdEf" ] && ok "a dead writer's temporary removed" || not_ok "stale temporary kept"
[ -e ".x.csv.pave-tmp-$live-GhIjKl" ] && [ -e ".y.csv.pave-tmp-$dead-MnOpQr" ] && [ -e ".x.csv.pave-tmp-$dead-short" ] \
	&& ok "a live writer's, another file's and a foreign name kept" || not_ok "removed too much: $(ls -a)"
kill $live 2> /dev/null
rm -f .x.csv.pave-tmp-* .y.csv.pave-tmp-*

# SIGKILL during the save of a 10 MB file: old or new, whole
cat > a.pave <<'PAVE'
RB = road route=B
S = synth RB length=40000m dx=0.1m seed=1
PAVE
sed 's/seed=1/seed=2/' a.pave > b.pave
"$PAVE" -c 'source a.pave' -c 'save S big.csv' > /dev/null && cp big.csv A.csv
"$PAVE" -c 'source b.pave' -c 'save S big.csv' > /dev/null && cp big.csv B.csv
sa=$(cksum < A.csv) sb=$(cksum < B.csv)
[ "$sa" != "$sb" ] && [ "$(wc -c < A.csv)" -gt 5000000 ] && ok "two versions of a big file" || not_ok "versions"
# The kills: the even ones at a random moment in [0.7 T, 1.05 T] of a
# run of length T (ms; the file is written in its last part), so they land
# before, in and after the write; the odd ones wait for the temporary to
# appear (the write has begun) and land a random part of the write's
# length W later, so they land in the write whatever the load of the
# machine (a load that stretches the write only brings them earlier in
# it).  Until 3 landed in the write, at most 3x the kills.
# wait_tmp PID: until PID's temporary of big.csv exists (status 0), or
# PID has ended (a zombie, until waited for) or 60 s passed (1)
wait_tmp() {
	n=0
	while [ $n -lt 6000 ]; do
		for f in .big.csv.pave-tmp-"$1"-*; do [ -e "$f" ] && return 0; done
		st=; read -r st < "/proc/$1/stat" 2> /dev/null
		st=${st#*) }
		case $st in Z*|"") return 1 ;; esac
		sleep 0.01
		n=$((n + 1))
	done
	return 1
}
t0=$(now_ms)
"$PAVE" -c 'source a.pave' -c 'save S big.csv' > /dev/null &
p=$!
wait_tmp $p; ta=$(now_ms)
wait $p
T=$(($(now_ms) - t0)) W=$(($(now_ms) - ta))
kills=${PAVE_SAVE_KILLS:-30} i=0 bad=0 hit=0
while [ $i -lt $kills ] || { [ $hit -lt 3 ] && [ $i -lt $((3 * kills)) ]; }; do
	v=a; [ $((i % 2)) -eq 1 ] && v=b
	"$PAVE" -c "source $v.pave" -c 'save S big.csv' > /dev/null 2>&1 &
	p=$!
	if [ $((i % 2)) -eq 0 ]; then
		sleep "$(awk -v s=$i -v T=$T 'BEGIN { srand(s); printf "%.3f", T * (0.7 + rand() * 0.35) / 1000 }')"
	else
		wait_tmp $p
		sleep "$(awk -v s=$i -v W=$W 'BEGIN { srand(s); printf "%.3f", W * rand() / 1000 }')"
	fi
	kill -9 $p 2> /dev/null
	wait $p 2> /dev/null
	# its temporary left behind: this kill came while the file was written
	for f in .big.csv.pave-tmp-"$p"-*; do [ -e "$f" ] && hit=$((hit + 1)); done
	s=$(cksum < big.csv)
	[ "$s" = "$sa" ] || [ "$s" = "$sb" ] || bad=$((bad + 1))
	i=$((i + 1))
done
[ $bad -eq 0 ] && ok "$i SIGKILLs: the file always old or new, whole" || not_ok "$bad of $i left a broken file"
[ $hit -gt 0 ] && ok "$hit of the kills landed while the file was written" || not_ok "no kill landed while the file was written (T=$T ms, W=$W ms)"
"$PAVE" -c "$mk" -c "save RB big.csv" > /dev/null
[ -z "$(ls -a | grep 'pave-tmp')" ] && ok "after the next save no temporary is left" || not_ok "left: $(ls -a | grep pave-tmp)"
# issue 19 item 6: standard output and error are written in place,
# appending as the shell redirected them (>>), never replaced by a file
"$PAVE" -q -c "$mk" -c "save RB ref.csv" > /dev/null 2>&1
{ echo 'an earlier line'; cat ref.csv; echo 'saved RB to /dev/stdout'; } > want
echo 'an earlier line' > log
ino=$(stat -c %i log)
"$PAVE" -q -c "$mk" -c "save RB /dev/stdout" >> log 2> err; st=$?
[ $st -eq 0 ] && cmp -s log want && [ "$(stat -c %i log)" = "$ino" ] &&
	ok "save RB /dev/stdout >> log: appended to the log, the same file" ||
	not_ok "stdout >> log ($st): $(head -3 log) $(cat err)"
echo 'an earlier line' > elog
"$PAVE" -q -c "$mk" -c "save RB /dev/stderr" 2>> elog > /dev/null; st=$?
{ echo 'an earlier line'; cat ref.csv; } > want
[ $st -eq 0 ] && cmp -s elog want && ok "save RB /dev/stderr 2>> elog: appended" ||
	not_ok "stderr >> elog ($st): $(head -3 elog)"
ln -s /dev/stdout out.lnk
echo 'an earlier line' > log
"$PAVE" -q -c "$mk" -c "save RB out.lnk" >> log 2> err; st=$?
[ $st -eq 0 ] && [ "$(head -1 log)" = 'an earlier line' ] && [ -L out.lnk ] &&
	ok "a link to /dev/stdout: in place too, the link kept" ||
	not_ok "link to stdout ($st): $(head -2 log) $(cat err)"
"$PAVE" -q -c "$mk" -c "save RB /dev/fd/1" | sed '$d' > piped; st=$?
cmp -s piped ref.csv && ok "save RB /dev/fd/1 into a pipe: the text" ||
	not_ok "pipe: $(head -2 piped)"
done_testing

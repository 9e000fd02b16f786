#!/bin/sh
# history.sh - the workbench's side of issue 10 item 5 (tests/history-
# full.sh has --line): with every write beyond 512 bytes failing (pave
# run under ulimit -f 1, SIGXFSZ ignored, so writes fail with EFBIG as on
# a full disk), the log says once that the history is not saved, the old
# history file stays byte for byte, and the session goes on.
. "$top_srcdir/tests/tmux/lib.sh"
mkdir -p "$work/state/pave"
i=1
while [ $i -le 80 ]; do echo "print old_line_$i"; i=$((i + 1)); done > "$work/state/pave/history"
cp "$work/state/pave/history" "$work/history.before"
cat > "$work/limited" <<EOS
#!/bin/sh
trap '' XFSZ
ulimit -f 1
exec '$PAVE' "\$@"
EOS
chmod +x "$work/limited"
PAVE="$work/limited"
start h 100 60
ready h
type_line h "echo first"
wait_for h "history not saved" 5 && ok "the log says the history is not saved" || not_ok "no warning"
type_line h "echo second"
type_line h "echo third"
wait_for h "third" 5 > /dev/null
n=$(screen h | grep -c "history not saved")
[ "$n" = 1 ] && ok "said once for three lines" || not_ok "said $n times"
screen h | grep -q "history not saved: cannot write .*File too large" && ok "with the reason: File too large" || not_ok "message: $(screen h | grep -A1 "not saved")"
keys h Up
wait_for h "pave> echo third" 3 && ok "the history still works in memory (Up)" || not_ok "Up: $(cmdline h)"
keys h C-c
keys h F10
wait_status h
cmp -s "$work/state/pave/history" "$work/history.before" && ok "the old history byte for byte" ||
	not_ok "history changed: $(wc -c < "$work/state/pave/history") bytes"
ls -A "$work/state/pave" | grep -q "^\.history\.pave-tmp" && not_ok "a temporary left" ||
	ok "no temporary left"
done_testing

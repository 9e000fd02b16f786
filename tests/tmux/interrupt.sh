#!/bin/sh
# interrupt.sh - Ctrl-C stops the running command, in the workbench and in
# --line, on a real terminal (tmux, lib.sh): a sweep of 100000 speeds
# (a minute of work) is stopped within a second, the prompt is back, the
# workspace holds what it held before, and the journal marks the
# statement interrupted.  BT on a large profile is too fast to be caught
# by a terminal test (0.2 s for 4 million samples); its polls are tested
# by tests/unit/test_interrupt.
. "$top_srcdir/tests/tmux/lib.sh"

# now_ms: milliseconds since the epoch
now_ms() { date +%s%3N; }

# one front end: NAME, then pave's options
run_case() {
	name=$1
	shift
	rm -rf "$work/state"
	mkdir -p "$work/state"
	start "$name" 110 30 TERM=xterm -- "$@"
	wait_for "$name" "pave>" || { not_ok "$name: no prompt"; return; }
	type_line "$name" "B = vehicle data/vehicles/vehicle_b.veh"
	type_line "$name" "S = road route=B"
	wait_for "$name" "S: road spectrum" > /dev/null || not_ok "$name: setup"
	type_line "$name" "W = sweep B param=speed values=1:40m/s:100000 road=S output=body.acc"
	sleep 1.5
	screen "$name" | grep -q "^W: sweep\|W  *table" && { not_ok "$name: the sweep ended before Ctrl-C"; return; }
	t0=$(now_ms)
	keys "$name" C-c
	wait_for "$name" "interrupted" 5 > /dev/null
	t1=$(now_ms)
	[ $((t1 - t0)) -lt 1000 ] && ok "$name: Ctrl-C stops the sweep within 1 s ($((t1 - t0)) ms)" \
		|| not_ok "$name: interrupted after $((t1 - t0)) ms"
	type_line "$name" "echo back-at-the-prompt"
	wait_for "$name" "back-at-the-prompt" 5 > /dev/null && ok "$name: the prompt is back" || not_ok "$name: no prompt after Ctrl-C"
	type_line "$name" "info W"
	wait_for "$name" "no object named 'W'" 5 > /dev/null && ok "$name: nothing stored" || not_ok "$name: W exists"
	type_line "$name" "info S"
	wait_for "$name" "J(n0)" 5 > /dev/null && ok "$name: what was there is still there" || not_ok "$name: S lost"
	j=$(ls "$work/state/pave"/session-*.pave | head -1)
	grep -A1 "^W = sweep" "$j" | grep -qx "#! interrupted" && ok "$name: the journal marks it interrupted" \
		|| not_ok "$name: journal: $(cat "$j")"
	type_line "$name" "quit"
	tm kill-session -t "$name" 2> /dev/null
}

run_case ln --line
run_case wb
done_testing

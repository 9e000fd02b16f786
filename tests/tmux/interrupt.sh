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

# SIGTERM (and SIGHUP) stop the statement and end pave, the journal settled
rm -rf "$work/state"; mkdir -p "$work/state"
start tm 110 30 TERM=xterm -- --line
wait_for tm "pave>" > /dev/null
type_line tm "B = vehicle data/vehicles/vehicle_b.veh; S = road route=B"
type_line tm "W = sweep B param=speed values=1:40m/s:100000 road=S output=body.acc"
sleep 1.5
j=$(ls "$work/state/pave"/session-*.pave | head -1)
pid=$(basename "$j" .pave | sed 's/^session-[0-9]*-[0-9]*-\([0-9]*\).*/\1/')
t0=$(now_ms)
kill -TERM "$pid"
n=0; while [ ! -f "$work/tm.status" ] && [ $n -lt 50 ]; do sleep 0.1; n=$((n + 1)); done
t1=$(now_ms)
[ "$(cat "$work/tm.status" 2>/dev/null)" = 143 ] && [ $((t1 - t0)) -lt 1500 ] \
	&& ok "SIGTERM during the sweep: pave ends in $((t1 - t0)) ms, status 143" \
	|| not_ok "SIGTERM: status '$(cat "$work/tm.status" 2>/dev/null)' after $((t1 - t0)) ms"
grep -A1 "^W = sweep" "$j" | grep -qx "#! interrupted" && ok "and the journal marks the sweep interrupted" \
	|| not_ok "journal after SIGTERM: $(cat "$j")"

# a script: Ctrl-C stops it (exit 130) with the statement reported
cat > "$work/run/long.pave" <<'PAVE'
B = vehicle data/vehicles/vehicle_b.veh
S = road route=B
W = sweep B param=speed values=1:40m/s:100000 road=S output=body.acc
echo not-reached
PAVE
start sc 110 30 TERM=xterm -- long.pave
wait_for sc "S: road spectrum" > /dev/null
sleep 1
keys sc C-c
n=0; while [ ! -f "$work/sc.status" ] && [ $n -lt 20 ]; do sleep 0.1; n=$((n + 1)); done
[ "$(cat "$work/sc.status" 2>/dev/null)" = 130 ] && screen sc | grep -q "long.pave:3: error: interrupted" \
	&& ! screen sc | grep -q not-reached && ok "a script: Ctrl-C stops it at line 3, exit 130" \
	|| not_ok "script Ctrl-C: status '$(cat "$work/sc.status" 2>/dev/null)': $(screen sc)"
done_testing

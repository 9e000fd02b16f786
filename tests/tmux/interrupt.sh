#!/bin/sh
# interrupt.sh - Ctrl-C stops the running command, in the workbench and in
# --line, on a real terminal (tmux, lib.sh): a sweep of 100000 speeds
# (a minute of work) is stopped promptly, the prompt is back, the
# workspace holds what it held before, and the journal marks the
# statement interrupted.  BT on a large profile is too fast to be caught
# by a terminal test (0.2 s for 4 million samples); its polls are tested
# by tests/unit/test_interrupt.  Ctrl-C (or the signal) goes when pave has
# worked 0.5 s of processor time into the sweep, and "promptly" is at
# most 1 s of processor time more (as tests/sigint.sh): a loaded machine
# stretches the clock, not the work.
. "$top_srcdir/tests/tmux/lib.sh"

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
	pid=$(pave_pid "$name")
	type_line "$name" "W = sweep B param=speed values=1:40m/s:100000 road=S output=body.acc"
	wait_cpu "$pid" 500
	screen "$name" | grep -q "^W: sweep\|W  *table" && { not_ok "$name: the sweep ended before Ctrl-C"; return; }
	t0=$(now_ms) c0=$(cpu_ms "$pid")
	keys "$name" C-c
	wait_for "$name" "interrupted" > /dev/null
	t1=$(now_ms) c1=$(cpu_ms "$pid")
	[ $((c1 - c0)) -le 1000 ] && ok "$name: Ctrl-C stops the sweep in $((c1 - c0)) ms of processor time ($((t1 - t0)) ms on the clock)" \
		|| not_ok "$name: interrupted after $((c1 - c0)) ms of processor time ($((t1 - t0)) ms on the clock)"
	type_line "$name" "echo back-at-the-prompt"
	wait_for "$name" "back-at-the-prompt" > /dev/null && ok "$name: the prompt is back" || not_ok "$name: no prompt after Ctrl-C"
	type_line "$name" "info W"
	wait_for "$name" "no object named 'W'" > /dev/null && ok "$name: nothing stored" || not_ok "$name: W exists"
	type_line "$name" "info S"
	wait_for "$name" "J(n0)" > /dev/null && ok "$name: what was there is still there" || not_ok "$name: S lost"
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
pid=$(pave_pid tm)
type_line tm "W = sweep B param=speed values=1:40m/s:100000 road=S output=body.acc"
wait_cpu "$pid" 500
j=$(ls "$work/state/pave"/session-*.pave | head -1)
t0=$(now_ms) c0=$(cpu_ms "$pid") c1=$c0
kill -TERM "$pid"
n=0
while [ ! -f "$work/tm.status" ] && [ $n -lt 1500 ]; do
	c=$(cpu_ms "$pid") && c1=$c
	sleep 0.02; n=$((n + 1))
done
t1=$(now_ms)
[ "$(cat "$work/tm.status" 2>/dev/null)" = 143 ] && [ $((c1 - c0)) -le 1000 ] \
	&& ok "SIGTERM during the sweep: pave ends in $((c1 - c0)) ms of processor time ($((t1 - t0)) ms on the clock), status 143" \
	|| not_ok "SIGTERM: status '$(cat "$work/tm.status" 2>/dev/null)' after $((c1 - c0)) ms of processor time ($((t1 - t0)) ms on the clock)"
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
wait_cpu "$(pave_pid sc)" 500
keys sc C-c
wait_status sc
[ "$(cat "$work/sc.status" 2>/dev/null)" = 130 ] && screen sc | grep -q "long.pave:3: error: interrupted" \
	&& ! screen sc | grep -q not-reached && ok "a script: Ctrl-C stops it at line 3, exit 130" \
	|| not_ok "script Ctrl-C: status '$(cat "$work/sc.status" 2>/dev/null)': $(screen sc)"
done_testing

#!/bin/sh
# kill-recover.sh - pave killed (SIGKILL) while a statement runs, then
# pave --recover (tmux, lib.sh): everything before it is back, including
# what a script sourced before the session opened (the way scripts/demo
# starts the workbench); the statement that was running is shown and not
# run unless the user says so (Enter: no); the report says what was not
# rebuilt.
. "$top_srcdir/tests/tmux/lib.sh"
cat > "$work/run/setup.pave" <<'PAVE'
B = vehicle data/vehicles/vehicle_b.veh
S = road route=B
PAVE
for mode in line wb; do
	rm -rf "$work/state"; mkdir -p "$work/state"
	opt=-i; [ $mode = line ] && opt=--line
	start k$mode 110 30 TERM=xterm -- -c "'source setup.pave'" $opt
	wait_for k$mode "pave>" || { not_ok "$mode: no prompt"; continue; }
	type_line k$mode "P = load data/surveys/triangle_bump_profile_dx0.25m.csv"
	wait_for k$mode "P: profile" > /dev/null
	type_line k$mode "W = sweep B param=speed values=1:40m/s:100000 road=S output=body.acc"
	j=$(ls "$work/state/pave"/session-*.pave | head -1)
	pid=$(basename "$j" .pave | sed 's/^session-[0-9]*-[0-9]*-\([0-9]*\).*/\1/')
	# journaled as it starts; it runs a minute
	wait_file "$j" "W = sweep"
	grep -q "^W = sweep" "$j" && ! grep -A1 "^W = sweep" "$j" | grep -q "^#!" \
		&& ok "$mode: the running statement is journaled with no outcome yet" || not_ok "$mode: journal $(cat "$j")"
	kill -9 "$pid"
	wait_exit "$pid"
	tm kill-session -t k$mode
	ropt=; [ $mode = line ] && ropt=--line
	start r$mode 110 30 TERM=xterm -- --recover $ropt
	if [ $mode = line ]; then
		wait_for r$mode "run this unfinished statement again? [y/N]" > /dev/null \
			&& ok "$mode: asks about the unfinished statement" || not_ok "$mode: no question"
	else
		wait_for r$mode "run the unfinished statement 'W = sweep" > /dev/null \
			&& ok "$mode: asks about the unfinished statement" || not_ok "$mode: no question"
	fi
	keys r$mode Enter
	type_line r$mode "list"
	if [ $mode = line ]; then
		wait_for r$mode "recovered 3 statements" > /dev/null && screen r$mode | grep -q "not run: 'W = sweep" \
			&& ok "$mode: says 3 rebuilt, the sweep not run" || not_ok "$mode: report"
	fi
	type_line r$mode "info W"
	wait_for r$mode "no object named 'W'" > /dev/null && ok "$mode: the unfinished statement was not run" || not_ok "$mode: W exists"
	if [ $mode = line ]; then
		type_line r$mode "list"
		wait_for r$mode "P          profile" > /dev/null
		screen r$mode | grep -q "^B  *half car" && screen r$mode | grep -q "^S  *road spectrum" \
			&& screen r$mode | grep -q "^P  *profile" && ok "$mode: the sourced B and S and the typed P are back" \
			|| not_ok "$mode: objects: $(screen r$mode)"
	else
		screen r$mode | grep -q "[ >]B  *vehicle" && screen r$mode | grep -q "[ >]S  *spectrum" \
			&& screen r$mode | grep -q "[ >]P  *profile" && ok "$mode: the sourced B and S and the typed P are back" \
			|| not_ok "$mode: objects: $(screen r$mode)"
	fi
	j2=$(ls -t "$work/state/pave"/session-*.pave | head -1)
	grep -q "^W = sweep" "$j2" && not_ok "$mode: the new journal holds the sweep" || ok "$mode: the new journal does not hold it"
	type_line r$mode "quit"
	tm kill-session -t r$mode 2> /dev/null
done
done_testing

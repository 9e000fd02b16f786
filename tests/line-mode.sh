#!/bin/sh
# line-mode.sh - pave --line on a real terminal (tmux): completion of
# commands, keys and file names, history kept in the state folder, Ctrl-C
# drops the line, quit ends.  Skipped without tmux.
. "$top_srcdir/tests/lib/ptest.sh"
command -v tmux > /dev/null 2>&1 || skip_all "tmux not installed"
work=$(mktemp -d "${TMPDIR:-/tmp}/pave-line.XXXXXX") || exit 1
sock="$work/tmux.sock"
trap 'tmux -S "$sock" kill-server 2>/dev/null; rm -rf "$work"' EXIT INT TERM
mkdir "$work/state" "$work/home"
cp "$top_srcdir/tests/sessions/small.csv" "$work/small.csv"
T() { tmux -S "$sock" "$@"; }
screen() { T capture-pane -p -t pv; }
wait_for() { # wait_for TEXT: up to 5 s for TEXT on the screen
	i=0
	while [ $i -lt 50 ]; do
		screen | grep -qF -- "$1" && return 0
		sleep 0.1; i=$((i + 1))
	done
	return 1
}
T -f /dev/null new-session -d -s pv -x 100 -y 30 \
	"cd '$work' && env HOME='$work/home' XDG_STATE_HOME='$work/state' TERM=xterm '$PAVE' --line"
wait_for "pave>" && ok "prompt" || not_ok "no prompt: $(screen)"
T send-keys -t pv 'P = loa' Tab 'sma' Tab
wait_for "P = load small.csv" && ok "completes a command and a file name" || not_ok "completion: $(screen)"
T send-keys -t pv Enter
wait_for "P: profile, 2 tracks" && ok "runs the statement" || not_ok "run: $(screen)"
T send-keys -t pv 'st = stats P; info st' Enter
wait_for "left.rms" && ok "statements with ;" || not_ok "info: $(screen)"
T send-keys -t pv 'load small.csv resa' Tab
wait_for "resample=" && ok "completes a key of the command" || not_ok "key completion: $(screen)"
T send-keys -t pv 'li' Tab
wait_for "resample=linear" && ok "completes a key's value" || not_ok "value completion: $(screen)"
T send-keys -t pv C-c
sleep 0.3
T send-keys -t pv 'echo after-interrupt' Enter
wait_for "after-interrupt" && ok "Ctrl-C drops the line, the session goes on" || not_ok "ctrl-c: $(screen)"
T send-keys -t pv 'frobnicate' Enter
wait_for "unknown command 'frobnicate'" && ok "errors shown, session goes on" || not_ok "error: $(screen)"
T send-keys -t pv 'quit' Enter
i=0; while T has-session -t pv 2>/dev/null && [ $i -lt 50 ]; do sleep 0.1; i=$((i + 1)); done
T has-session -t pv 2>/dev/null && not_ok "quit did not end pave" || ok "quit ends pave"
grep -q 'st = stats P; info st' "$work/state/pave/history" 2>/dev/null \
	&& ok "history kept in \$XDG_STATE_HOME/pave/history" || not_ok "no history file"
[ -z "$(ls -A "$work/home")" ] && ok "nothing written outside the state folder" || not_ok "wrote into HOME: $(ls -A "$work/home")"
done_testing

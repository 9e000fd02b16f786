# lib.sh - helpers for the workbench tests that need a real terminal
# and of tests/line-mode.sh (sourced): a private tmux server (its own socket in the test's folder,
# no user configuration), pave started in a detached session of fixed
# size with HOME and XDG_STATE_HOME in the test's folder, keys sent, the
# pane captured and searched.  Without tmux the test is skipped.
. "$top_srcdir/tests/lib/ptest.sh"
command -v tmux > /dev/null 2>&1 || skip_all "tmux not installed"
unset TMUX TMUX_PANE
work=$(mktemp -d "${TMPDIR:-/tmp}/pave-tmux.XXXXXX") || exit 1
TMUX_TMPDIR="$work/tmux"
export TMUX_TMPDIR
mkdir -p "$TMUX_TMPDIR" "$work/home" "$work/state" "$work/run"
for l in data tests scripts; do ln -s "$top_srcdir/$l" "$work/run/$l"; done
tm() { tmux -f /dev/null -L pave "$@"; }
# children PID: the processes whose parent is PID, as "PID NAME" lines
children() {
	_pp=$1
	for _d in /proc/[0-9]*; do
		{ read -r _s < "$_d/stat"; } 2> /dev/null || continue
		_c=${_s#*(}; _c=${_c%%)*}
		# shellcheck disable=SC2086 # state, parent, ...
		set -- ${_s##*) }
		[ "$2" = "$_pp" ] && echo "${_d#/proc/} $_c"
	done
	return 0
}
# The panes' programs are killed before the server: a workbench that
# loses its terminal when the server goes can be left running (seen
# spinning on the dead terminal for an hour after its test).
cleanup() {
	for _pp in $(tm list-panes -a -F '#{pane_pid}' 2> /dev/null); do
		children "$_pp" | while read -r _p _c; do kill -9 "$_p" 2> /dev/null; done
	done
	tm kill-server > /dev/null 2>&1
	rm -rf "$work"
}
trap cleanup EXIT INT TERM
# a session that stays, so the server does not exit when a test kills its
# last one (a new session could reach the server as it is going)
tm new-session -d -s keep "sleep 3600"

# start NAME WIDTH HEIGHT [ENV=VALUE...] [-- PAVE-ARGS...]: pave in the
# folder $work/run; it is followed by a shell sleeping, so the pane stays
# after pave exits (its exit status is written to $work/NAME.status)
start() {
	name=$1 w=$2 h=$3
	shift 3
	envs=
	while [ $# -gt 0 ] && [ "$1" != "--" ]; do envs="$envs $1"; shift; done
	[ "$1" = "--" ] && shift
	tm new-session -d -s "$name" -x "$w" -y "$h" \
		"cd '$work/run' && env HOME='$work/home' XDG_STATE_HOME='$work/state' \
		TERM=screen LC_ALL=C $envs '$PAVE' $*; echo \$? > '$work/$name.status'; \
		sleep 600"
	tm set-option -t "$name" -g status off > /dev/null 2>&1
	tm resize-window -t "$name" -x "$w" -y "$h" > /dev/null 2>&1
}

screen() { tm capture-pane -p -t "$1"; }

# The waits below poll every 50 ms until what they wait for is there (a
# pass takes milliseconds), with a deadline of 30 s at least, whatever
# the caller asks: only a failing test waits that long, and a loaded
# machine does not fail a passing one.  No test sleeps a fixed time for
# pave to get somewhere; it waits for the screen, a file or the process.
wait_limit() { _l=${1:-0}; [ "$_l" -ge 30 ] || _l=30; echo $((_l * 20)); }

# wait_for NAME TEXT [SECONDS]: until the pane shows TEXT (a fixed string)
wait_for() {
	n=0 limit=$(wait_limit "$3")
	while [ $n -lt "$limit" ]; do
		if screen "$1" | grep -qF -- "$2"; then return 0; fi
		sleep 0.05
		n=$((n + 1))
	done
	echo "# timed out waiting for '$2' on:"
	screen "$1" | sed 's/^/#   /'
	return 1
}

# wait_gone NAME TEXT [SECONDS]: until the pane no longer shows TEXT
wait_gone() {
	n=0 limit=$(wait_limit "$3")
	while [ $n -lt "$limit" ]; do
		screen "$1" | grep -qF -- "$2" || return 0
		sleep 0.05
		n=$((n + 1))
	done
	echo "# timed out waiting for '$2' to go from:"
	screen "$1" | sed 's/^/#   /'
	return 1
}

# wait_status NAME [SECONDS]: until pave in NAME has ended (start writes
# its exit status to $work/NAME.status); status 1 if it has not
wait_status() {
	n=0 limit=$(wait_limit "$2")
	while [ ! -f "$work/$1.status" ] && [ $n -lt "$limit" ]; do
		sleep 0.05
		n=$((n + 1))
	done
	[ -f "$work/$1.status" ]
}

# wait_file FILE TEXT [SECONDS]: until FILE holds a line with TEXT (fixed)
wait_file() {
	n=0 limit=$(wait_limit "$3")
	while [ $n -lt "$limit" ]; do
		grep -qF -- "$2" "$1" 2> /dev/null && return 0
		sleep 0.05
		n=$((n + 1))
	done
	return 1
}

# wait_until COMMAND...: until COMMAND succeeds (a condition on the
# screen that no fixed string says: a width, a count)
wait_until() {
	n=0 limit=$(wait_limit)
	while [ $n -lt "$limit" ]; do
		"$@" && return 0
		sleep 0.05
		n=$((n + 1))
	done
	echo "# timed out waiting for: $*"
	return 1
}

# wait_exit PID: until process PID has ended
wait_exit() {
	n=0 limit=$(wait_limit)
	while [ $n -lt "$limit" ] && alive "$1"; do
		sleep 0.05
		n=$((n + 1))
	done
	! alive "$1"
}

# sync_keys NAME: type `echo "sync" "N"` (a new N each time) and wait for its
# output, "sync N", which the typed line does not show: every key sent
# before it has been handled.  For the keys that must do nothing (an
# unbound key does not quit): after sync_keys, nothing is still to come.
sync_n=0
sync_keys() {
	sync_n=$((sync_n + 1))
	type_line "$1" "echo \"sync\" \"$sync_n\""
	wait_for "$1" "sync $sync_n"
}

# pave_pid NAME: the process id of pave in NAME's pane (the child of the
# pane's shell)
pave_pid() {
	_sh=$(tm display-message -p -t "$1" '#{pane_pid}') || return 1
	children "$_sh" | while read -r _p _c; do
		[ "$_c" = pave ] && { echo "$_p"; break; }
	done | grep .
}

# ready NAME: wait for the prompt; without one the test cannot go on
ready() { wait_for "$1" "pave>" || { not_ok "no prompt"; done_testing; exit 1; }; }

# type NAME TEXT: the text literally, then Enter
type_line() { tm send-keys -t "$1" -l -- "$2"; tm send-keys -t "$1" Enter; }
keys() { t=$1; shift; tm send-keys -t "$t" "$@"; }

# the command line row (the last one)
cmdline() { screen "$1" | tail -n 1; }

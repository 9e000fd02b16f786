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
cleanup() { tm kill-server > /dev/null 2>&1; rm -rf "$work"; }
trap cleanup EXIT INT TERM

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

# wait_for NAME TEXT [SECONDS]: until the pane shows TEXT (a fixed string)
wait_for() {
	n=0 limit=$((${3:-10} * 10))
	while [ $n -lt $limit ]; do
		if screen "$1" | grep -qF -- "$2"; then return 0; fi
		sleep 0.1
		n=$((n + 1))
	done
	echo "# timed out waiting for '$2' on:"
	screen "$1" | sed 's/^/#   /'
	return 1
}

# ready NAME: wait for the prompt; without one the test cannot go on
ready() { wait_for "$1" "pave>" || { not_ok "no prompt"; done_testing; exit 1; }; }

# type NAME TEXT: the text literally, then Enter
type_line() { tm send-keys -t "$1" -l -- "$2"; tm send-keys -t "$1" Enter; }
keys() { t=$1; shift; tm send-keys -t "$t" "$@"; }

# the command line row (the last one)
cmdline() { screen "$1" | tail -n 1; }

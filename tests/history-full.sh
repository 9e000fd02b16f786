#!/bin/sh
# history-full.sh - issue 10 item 5: the history file is written whole to
# a temporary and renamed, so a full disk keeps the old history.  pave
# --line reads lines from a pipe (readline keeps history for them too)
# with its state folder (a) on a normal disk: the new lines are added;
# (b) on a full filesystem, a tiny tmpfs filled up (when this user can
# mount one); (c) under a file-size limit (ulimit -f, any user; SIGXFSZ
# ignored so writes fail with EFBIG).  In (b) and (c) the old file must
# be byte for byte as it was, no temporary of ours left, and the warning
# said once although three lines failed to save.
. "$top_srcdir/tests/lib/ptest.sh"
PAVE=${PAVE:-$top_builddir/src/pave}
work=$(mktemp -d "${TMPDIR:-/tmp}/pave-hist.XXXXXX") || exit 1
mounted=
cleanup() { [ -n "$mounted" ] && umount "$mounted" 2> /dev/null; rm -rf "$work"; }
trap cleanup EXIT INT TERM

# old STATE: a history of 80 lines (about 1 kB) in STATE/pave
old() {
	mkdir -p "$1/pave"
	i=1
	while [ $i -le 80 ]; do echo "print old_line_$i"; i=$((i + 1)); done > "$1/pave/history"
	cp "$1/pave/history" "$work/history.before"
}
lines='echo one
echo two
echo three
'
run() { # run STATE [ulimit blocks]: pave --line on $lines, stderr to $work/err
	if [ -n "$2" ]; then
		(trap '' XFSZ; ulimit -f "$2"; printf '%s' "$lines" |
			XDG_STATE_HOME="$1" HOME="$work" "$PAVE" --line > "$work/out" 2> "$work/err")
	else
		printf '%s' "$lines" | XDG_STATE_HOME="$1" HOME="$work" "$PAVE" --line \
			> "$work/out" 2> "$work/err"
	fi
}
no_tmp() { ! ls -A "$1/pave" | grep -q "^\.history\.pave-tmp"; }
kept() { # kept WHAT STATE
	grep -q "three" "$work/out" && ok "$1: the session ran" || not_ok "$1: output: $(cat "$work/out")"
	cmp -s "$2/pave/history" "$work/history.before" &&
		ok "$1: the old history is byte for byte as it was ($(wc -c < "$2/pave/history") bytes)" ||
		not_ok "$1: history changed: $(wc -c < "$2/pave/history") bytes"
	n=$(grep -c "warning: history not saved" "$work/err")
	[ "$n" = 1 ] && ok "$1: warned once: $(grep "history not saved" "$work/err")" ||
		not_ok "$1: $n warnings: $(cat "$work/err")"
	no_tmp "$2" && ok "$1: no temporary left" || not_ok "$1: left: $(ls -A "$2/pave")"
}

# (a) a normal disk
old "$work/a"
run "$work/a"
[ "$(head -n 80 "$work/a/pave/history")" = "$(cat "$work/history.before")" ] &&
	[ "$(tail -n 3 "$work/a/pave/history" | tr '\n' ' ')" = "echo one echo two echo three " ] &&
	ok "normal disk: the three lines added after the old ones" ||
	not_ok "normal disk: $(tail -n 4 "$work/a/pave/history")"
grep -q "history" "$work/err" && not_ok "normal disk: a warning: $(cat "$work/err")" ||
	ok "normal disk: no warning"
no_tmp "$work/a" && ok "normal disk: no temporary left" || not_ok "normal disk: $(ls -A "$work/a/pave")"

# (b) a full tmpfs
mkdir -p "$work/b"
if mount -t tmpfs -o size=64k,mode=0700 tmpfs "$work/b" 2> /dev/null; then
	mounted="$work/b"
	old "$work/b"
	dd if=/dev/zero of="$work/b/fill" bs=1024 2> /dev/null
	[ "$(df -P "$work/b" | awk 'NR == 2 { print $4 }')" = 0 ] && ok "tmpfs of 64 kB filled up" ||
		not_ok "tmpfs not full: $(df -P "$work/b" | tail -n 1)"
	run "$work/b"
	kept "full tmpfs" "$work/b"
	umount "$work/b" && mounted=
else
	ok "# SKIP full tmpfs: cannot mount one here (not root); the file-size limit below"
fi

# (c) a file-size limit of 512 bytes, below the old history's size
old "$work/c"
run "$work/c" 1
kept "ulimit -f 1" "$work/c"
done_testing

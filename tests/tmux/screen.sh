#!/bin/sh
# screen.sh - golden screens: each tests/tui/NAME.pave is sourced in the
# workbench at 100x30 and ends with `screendump screen.txt`; the dump
# (journal path and version made neutral) must equal tests/tui/NAME.screen.
# PAVE_UPDATE=1 rewrites the expected screens (read them: they are
# assertions).
. "$top_srcdir/tests/tmux/lib.sh"
for f in "$top_srcdir"/tests/tui/*.pave; do
	name=$(basename "$f" .pave)
	rm -f "$work/run/screen.txt"
	rm -rf "$work/state"/*
	start "$name" 100 30
	wait_for "$name" "pave>" > /dev/null
	type_line "$name" "source tests/tui/$name.pave"
	if ! wait_for "$name" "screen written to screen.txt" > "$work/wait"; then
		cat "$work/wait"
		not_ok "$name: no screendump"
		continue
	fi
	sed -E -e 's#^(.)journal: .*#\1journal: JOURNAL#' \
	    -e 's#^(.)pave [0-9][0-9.]* workbench.*#\1pave VERSION workbench#' \
		"$work/run/screen.txt" > "$work/$name.screen"
	if [ -n "$PAVE_UPDATE" ]; then
		cp "$work/$name.screen" "${f%.pave}.screen"
		ok "$name: updated"
	elif diff -u "${f%.pave}.screen" "$work/$name.screen" > "$work/diff"; then
		ok "$name: screen as expected"
	else
		sed 's/^/# /' "$work/diff" | head -60
		not_ok "$name: screen differs"
	fi
	keys "$name" F10
done
done_testing

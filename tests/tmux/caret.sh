#!/bin/sh
# caret.sh - issue 14 item 6 through a real terminal, at 80x24 and
# 120x40: a long typed line whose error message wraps in the log still
# gets its caret directly under the bad word.  The log quotes the line
# again and pins it with its caret line to the caret's display column, so
# the row above the caret shows the word at the caret's column whatever
# the width; a UTF-8 title before the word (two-byte and three-byte
# characters) must not shift it (the caret goes by display column).
. "$top_srcdir/tests/tmux/lib.sh"
export LC_ALL=C.UTF-8   # for sed, which then counts characters

# under_caret NAME: the text of the row above the newest caret, from the
# caret's column on
under_caret() {
	screen "$1" | awk '/\^~~~~/ { a = prev; b = $0 } { prev = $0 } END { print a; print b }' > "$work/two"
	caret=$(sed -n 2p "$work/two")
	k=$(printf '%s\n' "$caret" | sed 's/\^.*//' | wc -m)
	k=$((k - 1))
	sed -n 1p "$work/two" | sed "s/^.\{$k\}//"
}

for size in 80x24 120x40; do
	w=${size%x*} h=${size#*x} t=c$w
	start $t "$w" "$h" LC_ALL=C.UTF-8
	ready $t
	type_line $t "P = load data/surveys/demo_two_track.csv"
	wait_for $t "P: profile" > /dev/null
	# the bad key beyond the pane's width, after a title in UTF-8
	type_line $t "plot P title=\"Höhenprofil längs der Spur — Straße über die Brücke, km 0 bis 2\" x=0:100m y=-0.02:0.02m bogus=1"
	wait_for $t "unknown key 'bogus'" && ok "$size: the error is in the log" || not_ok "$size: no error"
	wait_for $t "^~~~~" 3 > /dev/null
	got=$(under_caret $t)
	case $got in
	bogus=1*) ok "$size: the caret is under 'bogus' (row above from its column: '$got')" ;;
	*) not_ok "$size: under the caret: '$got'"; screen $t | sed 's/^/#   /' ;;
	esac
	# at 80 the line is longer than the pane: its start is cut off, marked
	if [ "$w" = 80 ]; then
		sed -n 1p "$work/two" | grep -q "^│<" && ok "$size: the clipped start is marked '<'" ||
			not_ok "$size: no '<' on the clipped line: $(sed -n 1p "$work/two")"
	fi
	# a short line: the caret under its word and no clipping marks
	type_line $t "S = psd P bogus=2"
	wait_for $t "S = psd P bogus=2 " 3 > /dev/null
	got=$(under_caret $t)
	case $got in
	bogus=2*) ok "$size: short line: the caret under 'bogus'" ;;
	*) not_ok "$size: short line, under the caret: '$got'" ;;
	esac
	tm kill-session -t $t
done
done_testing

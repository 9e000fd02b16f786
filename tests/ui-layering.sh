#!/bin/sh
# ui-layering.sh - the layers of the workbench (ui/wb.h), read from the
# #include lines of ui/:
#     wb.h < draw.h < pane.h < form.h, help.h < keys.h < loop.h
# (ui.h, the front ends' public header, is below them all).  A header
# includes only headers of lower layers; a .c file belongs to one layer
# (the table below) and includes only its layer's header and lower ones,
# never a sibling's of the same rank (the form does not know the help
# screen).  Every ui/ file must be in the table, so a new file is placed
# on purpose.  The rule is run on ui/, then on a copy with planted
# violations, to prove it can fail.  Then the same order is checked on
# what the objects call: no object of libpaveui uses a wb_ function
# defined by an object of a higher layer.
. "$top_srcdir/tests/lib/ptest.sh"
work=$(mktemp -d "${TMPDIR:-/tmp}/pave-uilayer.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT INT TERM

# rank NAME: the layer of a ui header or file, or nothing
rank() {
	case $1 in
	ui.h|state.c|line.c|complete.c) echo 0 ;;
	wb.h|wb.c|layout.c) echo 1 ;;
	draw.h|draw.c) echo 2 ;;
	pane.h|pane_plot.c|pane_objects.c|pane_log.c|status.c|cmdline.c) echo 3 ;;
	form.h|form.c|form_draw.c|help.h|help.c) echo 4 ;;
	keys.h|keyname.c|keys.c|keyfile.c|keys_default.h) echo 5 ;;
	loop.h|ui.c|run.c|screen.c|screendump.c) echo 6 ;;
	esac
}
# home FILE: the layer header of a .c file (its sibling group)
home() {
	case $1 in
	form.c|form_draw.c) echo form.h ;;
	help.c) echo help.h ;;
	*) echo "" ;;
	esac
}

# violations DIR: FILE: INCLUDE (why) for each include breaking the rule
violations() {
	(cd "$1" && for f in *.c *.h; do
		[ -f "$f" ] || continue
		r=$(rank "$f")
		if [ -z "$r" ]; then echo "$f: (not placed in a layer)"; continue; fi
		sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$f" |
		while read -r inc; do
			case $inc in */*|config.h) continue ;; esac # src/ headers
			ri=$(rank "$inc")
			if [ -z "$ri" ]; then echo "$f: $inc (not a ui header)"; continue; fi
			case $f in
			*.h) [ "$ri" -lt "$r" ] || echo "$f: $inc (a header includes only lower layers)" ;;
			*)	if [ "$ri" -gt "$r" ]; then
					echo "$f: $inc (a higher layer)"
				elif [ "$ri" -eq "$r" ] && [ -n "$(home "$f")" ] &&
					[ "$inc" != "$(home "$f")" ]; then
					echo "$f: $inc (a sibling of the same layer)"
				fi ;;
			esac
		done
	done)
}
violations "$top_srcdir/ui" > "$work/found"
if [ -s "$work/found" ]; then
	not_ok "the ui layers hold: $(tr '\n' ';' < "$work/found")"
else
	ok "the ui layers hold ($(ls "$top_srcdir"/ui/*.c | wc -l) files)"
fi
# planted: a pane reaching up to the loop, the form including the help
# screen, a header including its own layer, a file in no layer
cp -R "$top_srcdir/ui" "$work/tree"
printf '#include "loop.h"\n' >> "$work/tree/pane_log.c"
printf '#include "help.h"\n' >> "$work/tree/form_draw.c"
printf '#include "help.h"\n' >> "$work/tree/form.h"
printf '/* new */\n' > "$work/tree/extra.c"
violations "$work/tree" > "$work/planted"
n=$(wc -l < "$work/planted")
if [ "$n" -eq 4 ] && grep -q '^pane_log.c: loop.h (a higher layer)' "$work/planted" &&
	grep -q '^form_draw.c: help.h (a sibling' "$work/planted" &&
	grep -q '^form.h: help.h (a header' "$work/planted" &&
	grep -q '^extra.c: (not placed' "$work/planted"; then
	ok "the rule finds the four planted violations (so it can fail)"
else
	not_ok "the rule missed a planted violation: $(tr '\n' ';' < "$work/planted")"
fi

# what the objects call: wb_ symbols defined per layer, used per layer
: "${NM:=nm}"
# (objects of sources no longer in ui/, left by an older build, are not
# the tree's)
objs=$(for o in "$top_builddir"/ui/libpaveui_a-*.o; do
	b=${o##*/libpaveui_a-}; [ -f "$top_srcdir/ui/${b%.o}.c" ] && echo "$o"
done)
[ -n "$objs" ] || { not_ok "no ui objects in $top_builddir/ui"; done_testing; exit 1; }
for o in $objs; do
	b=${o##*/libpaveui_a-}; b=${b%.o}.c
	r=$(rank "$b")
	$NM --defined-only "$o" | awk -v r="$r" -v f="$b" '$2 ~ /^[TDBR]$/ && $3 ~ /^wb_/ { print $3, r, f }'
done > "$work/defs"
calls() {
	for o in $objs; do
		b=${o##*/libpaveui_a-}; b=${b%.o}.c
		r=$(rank "$b")
		$NM -u "$o" | awk -v r="$r" -v f="$b" '$2 ~ /^wb_/ { print $2, r, f }'
	done
}
calls | sort > "$work/uses"
sort "$work/defs" > "$work/defs.s"
upcalls() {
	join "$1" "$work/defs.s" | awk '$2 < $4 || ($2 == $4 && $2 == 4 && substr($3,1,4) != substr($5,1,4)) { print $3 " calls " $1 " of " $5 }'
}
upcalls "$work/uses" > "$work/upcalls"
if [ -s "$work/upcalls" ]; then
	not_ok "no object calls a higher layer: $(tr '\n' ';' < "$work/upcalls")"
else
	ok "no object calls a higher layer ($(wc -l < "$work/uses") calls of wb_ functions checked)"
fi
# and that check can fail: the log pane calling wb_draw (the loop's), as
# cmdline.c once did, and the form calling the help screen
{ cat "$work/uses"; echo "wb_draw 3 pane_log.c"; echo "wb_help_open 4 form.c"; } | sort > "$work/uses2"
[ "$(upcalls "$work/uses2" | wc -l)" -eq 2 ] && upcalls "$work/uses2" | grep -q "pane_log.c calls wb_draw of screen.c" \
	&& ok "the call check finds two planted calls upward (so it can fail)" \
	|| not_ok "the call check missed a planted call: $(upcalls "$work/uses2" | tr '\n' ';')"
done_testing

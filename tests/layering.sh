#!/bin/sh
# layering.sh - the core library (src/libpave.a) must not use curses or
# readline: no such #include in src/, and no undefined symbol of libpave
# that libncursesw, libtinfo or libreadline defines (and libc does not).
. "$top_srcdir/tests/lib/ptest.sh"
if grep -nE '#[[:space:]]*include[[:space:]]*[<"](n?curses|ncursesw/|readline/|term\.h|panel\.h|form\.h)' \
	"$top_srcdir"/src/*.c "$top_srcdir"/src/*.h; then
	not_ok "src/ includes a curses or readline header"
else
	ok "src/ includes no curses or readline header"
fi
lib="$top_builddir/src/libpave.a"
[ -f "$lib" ] || { not_ok "no $lib"; done_testing; exit 1; }
: "${NM:=nm}"
work=$(mktemp -d "${TMPDIR:-/tmp}/pave-layer.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT INT TERM
$NM -u "$lib" 2>/dev/null | awk '{print $NF}' | sed 's/@.*//' | sort -u > "$work/undef"
[ -s "$work/undef" ] && ok "libpave has undefined symbols to check" || not_ok "nm found nothing in libpave"
defs() { $NM -D --defined-only "$1" 2>/dev/null | awk '{print $NF}' | sed 's/@.*//' | sort -u; }
libc=$(ldconfig -p | awk '$1 == "libc.so.6" { print $NF; exit }')
defs "$libc" > "$work/libc"
found=0
for so in libncursesw.so.6 libtinfo.so.6 libreadline.so.8; do
	path=$(ldconfig -p | awk -v s="$so" '$1 == s { print $NF; exit }')
	[ -n "$path" ] || continue
	found=1
	defs "$path" | comm -23 - "$work/libc" | comm -12 - "$work/undef" > "$work/bad"
	if [ -s "$work/bad" ]; then
		not_ok "libpave uses $so symbols: $(tr '\n' ' ' < "$work/bad")"
	else
		ok "libpave uses no $so symbol"
	fi
done
[ "$found" = 1 ] || not_ok "found no curses/readline library to compare with"
# and the check can fail: the UI library does use them
$NM -u "$top_builddir/ui/libpaveui.a" | awk '{print $NF}' | grep -qx readline \
	&& ok "the check sees readline in libpaveui (so it can fail)" \
	|| not_ok "libpaveui does not reference readline?"
done_testing

#!/bin/sh
# layering.sh - the layers of src/ (DESIGN.md "Architecture").
#
# 1. The folder rule, read from the #include lines:
#      base/                 includes only base/
#      lang/                 base/ and lang/
#      shell/                anything in src/ (it is the session around it)
#      profile/ spectrum/ road/ vehicle/ plot/ (the domains):
#        numerical files     base/ and the domains, never lang/ or shell/;
#        cmd_*.[ch], *obj.[ch]  speak the language: anything in src/
#      every src/ header is named with its folder ("base/status.h"), so
#      no include can slip past the rule, and only main.c reaches ui/.
#    It is run on the tree, then on a copy with a planted violation, to
#    prove it can fail.
# 2. The core library (src/libpave.a) must not use curses or readline: no
#    such #include in src/, and no undefined symbol of libpave that
#    libncursesw, libtinfo or libreadline defines (and libc does not).
. "$top_srcdir/tests/lib/ptest.sh"
work=$(mktemp -d "${TMPDIR:-/tmp}/pave-layer.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT INT TERM

domains="profile signal spectrum road vehicle index rig plot"
# violations TREE: print FILE: INCLUDE for each include that breaks the rule
violations() {
	(cd "$1" && for f in */*.c */*.h *.c *.h; do
		[ -f "$f" ] || continue
		dir=${f%/*}; [ "$dir" = "$f" ] && dir=.
		base=${f##*/}
		case $dir in
		base) allow="base" ;;
		lang) allow="base lang" ;;
		shell|.) allow="base lang shell $domains" ;;
		*)	case $base in
			cmd_*|*obj.c|*obj.h) allow="base lang shell $domains" ;;
			*) allow="base $domains" ;;
			esac ;;
		esac
		sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$f" |
		while read -r inc; do
			case $inc in
			config.h) continue ;;
			../ui/*) [ "$f" = main.c ] || echo "$f: $inc (only main.c reaches ui/)"; continue ;;
			pave.h) [ "$dir" = . ] || echo "$f: $inc (the umbrella header is for main.c and ui/)"; continue ;;
			groups.h) [ "$dir" = . ] || echo "$f: $inc (the list of every topic is for the top level)"; continue ;;
			*/*) ;;
			*) echo "$f: $inc (name the header with its folder)"; continue ;;
			esac
			top=${inc%%/*}
			case " $allow " in
			*" $top "*) ;;
			*) echo "$f: $inc ($dir/ may include only: $allow)" ;;
			esac
		done
	done)
}
violations "$top_srcdir/src" > "$work/found"
if [ -s "$work/found" ]; then
	not_ok "the folder rule holds in src/: $(tr '\n' ';' < "$work/found")"
else
	ok "the folder rule holds in src/ ($(ls -d "$top_srcdir"/src/*/ | wc -l) folders)"
fi
# plant violations in a copy: a numerical file that speaks the language,
# a base file that reaches up, and an unqualified include
cp -R "$top_srcdir/src" "$work/tree"
printf '#include "lang/interp.h"\n' >> "$work/tree/spectrum/spectrum.c"
printf '#include "profile/profile.h"\n' >> "$work/tree/base/buf.c"
printf '#include "units.h"\n' >> "$work/tree/road/roadtab.c"
violations "$work/tree" > "$work/planted"
n=$(wc -l < "$work/planted")
if [ "$n" -eq 3 ] && grep -q '^spectrum/spectrum.c: lang/interp.h' "$work/planted" &&
	grep -q '^base/buf.c: profile/profile.h' "$work/planted" &&
	grep -q '^road/roadtab.c: units.h' "$work/planted"; then
	ok "the folder rule finds the three planted violations (so it can fail)"
else
	not_ok "the folder rule missed a planted violation: $(tr '\n' ';' < "$work/planted")"
fi

if grep -rnE '#[[:space:]]*include[[:space:]]*[<"](n?curses|ncursesw/|readline/|term\.h|panel\.h|form\.h)' \
	"$top_srcdir"/src --include='*.c' --include='*.h'; then
	not_ok "src/ includes a curses or readline header"
else
	ok "src/ includes no curses or readline header"
fi
lib="$top_builddir/src/libpave.a"
[ -f "$lib" ] || { not_ok "no $lib"; done_testing; exit 1; }
: "${NM:=nm}"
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

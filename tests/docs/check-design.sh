#!/bin/sh
# check-design.sh - DESIGN.md's two maps are true of the code:
#   1. the command map (Part 2, "The command language": the indented
#      block after "this is the map:") names every command of the table
#      (pave --list-commands) and nothing else.  Each line of the map
#      begins with a command; a line holding several parts them by three
#      blanks or more; a part beginning with "->" or "(" says what the
#      command before it makes.
#   2. the layer listing (Part 1, the first plain ``` block of "The layers and
#      their folders") names only files that exist and every src/*.[ch]:
#      a line "src/DIR/  name name* ..." (continued on indented lines)
#      names DIR/name.c or DIR/name.h, a name with * is a glob; a line
#      "src/FILE.EXT ..." names that file.
# Each is then run on a copy of DESIGN.md with a command dropped from the
# map, a name that is no command, a file that does not exist and a file
# left out, to prove it can fail.
. "$top_srcdir/tests/lib/ptest.sh"
design="$top_srcdir/DESIGN.md"
work=$(mktemp -d "${TMPDIR:-/tmp}/pave-design.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT INT TERM
"$PAVE" --list-commands > "$work/cmds" ||
	{ not_ok "pave --list-commands"; done_testing; exit 1; }

# map_names DESIGN: the first word of each part of the command map, or
# "?PART" for a part that is neither a command nor a note
map_names() {
	awk '
	/this is the map:$/ { inmap = 1; next }
	inmap && /^    / {
		line = substr($0, 5)
		n = split(line, part, /   +/)
		for (i = 1; i <= n; i++) {
			w = part[i]
			sub(/^ +/, "", w)
			if (w == "" || w ~ /^(->|\()/)
				continue
			sub(/ .*/, "", w)
			print (w ~ /^[a-z][a-z0-9_]*$/ ? w : "?" w)
		}
		next
	}
	inmap && NF { exit }' "$1"
}
# map_errors DESIGN: commands missing from the map, names that are not
# commands
map_errors() {
	map_names "$1" | sort -u > "$work/map"
	sort -u "$work/cmds" | comm -23 - "$work/map" | sed 's/^/not in the map: /'
	sort -u "$work/cmds" | comm -13 - "$work/map" | sed 's/^/not a command: /'
}
map_errors "$design" > "$work/found"
if [ -s "$work/found" ]; then
	not_ok "DESIGN.md's command map is the table: $(tr '\n' ';' < "$work/found")"
else
	ok "DESIGN.md's command map names the $(wc -l < "$work/cmds")" \
		"commands of the table, and only them"
fi

# listed DESIGN: the listing's names as DIR/NAME (NAME may be a glob) or
# =FILE for a file named whole
listed() {
	awk '
	/^## The layers and their folders/ { want = 1; next }
	want && /^```/ {
		if (inblock) exit
		if (!fence && $0 == "```") inblock = 1
		fence = !fence
		next
	}
	!inblock { next }
	/^src\/[a-z]+\// {
		dir = $1; sub(/^src\//, "", dir); sub(/\/$/, "", dir)
		for (i = 2; i <= NF; i++) print dir "/" $i
		next
	}
	/^src\// { print "=" substr($1, 5); dir = ""; next }
	/^[ \t]/ && dir != "" { for (i = 1; i <= NF; i++) print dir "/" $i; next }
	{ dir = "" }' "$1"
}
# listing_errors DESIGN SRC: names of DESIGN's listing without a file in
# SRC, and files of SRC no name of the listing covers
listing_errors() {
	listed "$1" > "$work/listed"
	while read -r e; do
		case $e in
		=*) [ -f "$2/${e#=}" ] || echo "no such file: src/${e#=}" ;;
		*)	found=
			for f in "$2"/$e.c "$2"/$e.h; do
				[ -f "$f" ] && found=1
			done
			[ -n "$found" ] || echo "no such file: src/$e.[ch]" ;;
		esac
	done < "$work/listed"
	(cd "$2" && ls *.[ch] */*.[ch]) | while read -r f; do
		covered=
		stem=${f%.[ch]}
		while read -r e; do
			case $e in
			=*) [ "$f" = "${e#=}" ] && covered=1 ;;
			*) case $stem in $e) covered=1 ;; esac ;;
			esac
		done < "$work/listed"
		[ -n "$covered" ] || echo "not in the listing: src/$f"
	done
}
listing_errors "$design" "$top_srcdir/src" > "$work/found2"
if [ -s "$work/found2" ]; then
	not_ok "DESIGN.md's layer listing is src/: $(tr '\n' ';' < "$work/found2")"
else
	ok "DESIGN.md's layer listing names the $(wc -l < "$work/listed")" \
		"names of src/, each a file, and every file"
fi

# plant: iri dropped from the map, and a name that is no command added
sed '/this is the map:$/,/^[^ ]/{s/^    iri /    irx /}' "$design" \
	> "$work/d1.md"
map_errors "$work/d1.md" > "$work/p1"
if grep -qx 'not in the map: iri' "$work/p1" &&
	grep -qx 'not a command: irx' "$work/p1" &&
	[ "$(wc -l < "$work/p1")" -eq 2 ]; then
	ok "a command missing from the map and a name that is no command are caught"
else
	not_ok "the map check missed a planted change: $(tr '\n' ';' < "$work/p1")"
fi
# plant: a listed name without its file, and a file not listed
sed '/^## The layers/,/^## /{s/^\(src\/base\/ *\)status /\1status statu /}' \
	"$design" > "$work/d2.md"
mkdir "$work/src"
cp -R "$top_srcdir"/src/* "$work/src/"
touch "$work/src/road/newmod.c"
listing_errors "$work/d2.md" "$work/src" > "$work/p2"
if grep -qx 'no such file: src/base/statu.\[ch\]' "$work/p2" &&
	grep -qx 'not in the listing: src/road/newmod.c' "$work/p2" &&
	[ "$(wc -l < "$work/p2")" -eq 2 ]; then
	ok "a listed name without a file and a file not listed are caught"
else
	not_ok "the listing check missed a planted change: $(tr '\n' ';' < "$work/p2")"
fi
done_testing

#!/bin/sh
# layering.sh - the layers of src/ and ui/, as DESIGN.md declares them
# ("The layers and their folders": the ```layers and ```ui-layers blocks
# are read here, so the document and the check cannot disagree).
#
# The rules are tests/layering/rules.awk's:
# 1. Every .c/.h is placed: its folder (or the file itself) is a layer,
#    and a ui/ file is in a layer of ui.
# 2. Includes: every #include "..." of src/ and ui/ (ui's with a slash
#    too) against the order and the roles: a layer uses only itself and
#    the layers before it; inside a domain a numerical file includes no
#    lang/ header and no cmd_* or *obj.* header; every src/ header is
#    named with its folder; ui's own layers likewise; no curses or
#    readline header below ui/.
# 3. Symbols: nm of each object of libpave, libpaveui and pave: a symbol
#    one object uses and another defines must be defined in a layer (and
#    role) the user may use; no two objects (no cycle of objects) use
#    each other's symbols, and no two folders either; no object outside
#    lang/ and shell/ (trial runs) calls pv_ws_put or pv_ws_delete, no
#    lang/ object names a pv_cmds_ table, and no object but
#    base/filewrite.o calls rename, creat, mkstemp or truncate.
# 4. Greps (tests/layering/calls.awk): no key read (pv_key_*,
#    pv_stmt_key) outside lang/ but in the own functions of the
#    PV_CMD_ANYKEY commands (the exemption below), no command tested by
#    its name, and no file written outside base/filewrite.c (fopen,
#    freopen, fdopen with any mode but one that only reads, open with
#    O_WRONLY/O_RDWR/O_CREAT/... or without O_RDONLY, creat, rename,
#    mkstemp, truncate: the safe writer is the one writer; the same
#    calls found by their symbols in rule 3 too).
# 5. libpave's undefined symbols: none of curses or readline.
# 6. The one reader (rules.awk's reader_*): no file read outside
#    base/textfile.c -- by grep (calls.awk's "read": fopen "r...",
#    open O_RDONLY, fread, fgets, getline, read, pread, mmap, ...) and
#    by the objects' symbols of the calls that only read; the writer,
#    base/filewrite.c, reads back only the file it appends to.
# 7. Allocations (tests/layering/allocs.awk, issue 19): in the domains,
#    no malloc, calloc, realloc, FFT array or sized constructor of a
#    size from the input (not a constant) outside a function that asks
#    the budget (base/budget.h) or a statement marked /* budget: FUNC */
#    (FUNC asks it) or /* bounded: WHY */; a function named *_need asks
#    the budget.
# Each rule is proven able to fail: the fixtures tests/layering/*.plant
# are planted, one at a time, in a copy of the tree (and as objects
# compiled beside the tree's), and each must be found, by its line.
# Violations main still has are listed in tests/layering.allow, each with
# the change that removes it; a listed line that no longer occurs fails
# too, so the list only shrinks.
. "$top_srcdir/tests/lib/ptest.sh"
: "${NM:=nm}" "${CC:=cc}"
work=$(mktemp -d "${TMPDIR:-/tmp}/pave-layer.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT INT TERM
fix="$top_srcdir/tests/layering"

# The functions that read their keys themselves: those of the commands
# flagged PV_CMD_ANYKEY (edit, echo, row), by file and function, each
# with the handler it is (or serves).
cat > "$work/exempt" <<'EOF'
src/vehicle/cmd_vehicle.c	cmd_edit	cmd_edit
src/vehicle/cmd_vehicle.c	edit_apply	cmd_edit
src/shell/cmd_session.c	cmd_echo	cmd_echo
src/shell/cmd_batch.c	cmd_row	cmd_row
src/shell/cmd_batch.c	build	cmd_row
EOF

block() { # block TAG: the lines of DESIGN.md's ```TAG block
	awk -v tag="$1" '$0 == "```" tag { on = 1; next } on && /^```/ { exit } on' \
		"$top_srcdir/DESIGN.md"
}
layers=$(block layers)
uilayers=$(block ui-layers)
if [ -z "$layers" ] || [ -z "$uilayers" ]; then
	not_ok "DESIGN.md declares the layers (blocks \`\`\`layers, \`\`\`ui-layers)"
	done_testing; exit 1
fi
ok "DESIGN.md declares $(echo "$layers" | wc -l) layers," \
	"and $(echo "$uilayers" | wc -l) of ui"

# nmsyms NAME OBJECT...: NAME TAB D|U TAB SYMBOL for the objects' symbols
# (NAME "-": each object's own name in $work/objs, OBJECT TAB SOURCE)
nmsyms() {
	n=$1; shift
	$NM -A "$@" | awk -v n="$n" -v map="$work/objs" 'BEGIN {
		while (n == "-" && (getline l < map) > 0) {
			split(l, w, "\t"); src[w[1]] = w[2] } }
		{ i = index($0, ":"); o = substr($0, 1, i - 1); $0 = substr($0, i + 1)
		  f = n == "-" ? src[o] : n }
		NF == 2 && $1 == "U" { print f "\tU\t" $2 }
		NF == 3 && $2 ~ /^[A-TV-Z]$/ { print f "\tD\t" $3 }'
}
# violations TREE SYMTAB: the violations of the tree (and the objects'
# symbols), one a line: WHAT TAB DETAIL, sorted
violations() {
	(cd "$1" && find src ui -name '*.[ch]' | sort) > "$work/files"
	(cd "$1" && awk '/^[ \t]*#[ \t]*include[ \t]*"/ { s = $0
		sub(/^[^"]*"/, "", s); sub(/".*/, "", s); print FILENAME "\t" s }
		/^[ \t]*#[ \t]*include[ \t]*</ { s = $0
		sub(/^[^<]*/, "", s); sub(/>.*/, ">", s); print FILENAME "\t" s }' \
		$(cat "$work/files")) > "$work/incs"
	(cd "$1" && awk -f "$fix/calls.awk" $(grep '\.c$' "$work/files")) \
		> "$work/greps"
	{ awk -v layers="$layers" -v uilayers="$uilayers" -v files="$work/files" \
		-v incs="$work/incs" -v syms="$2" -v greps="$work/greps" \
		-v exempt="$work/exempt" -f "$fix/rules.awk"
	  allocs "$1"; } | sort
}
# allocs TREE: rule 7's violations, over the .c files of the domains
allocs() {
	(cd "$1" && awk -f "$fix/allocs.awk" $(echo "$layers" |
		awk '$3 == "domain" { print $2 }' | sed 's|$|*.c|'))
}
what() { cut -f1 "$@"; }
# copy TREE: the tree's sources into TREE (a new copy)
copy() {
	rm -rf "$1" && mkdir -p "$1" &&
	(cd "$top_srcdir" && find src ui -name '*.[ch]' | tar -cf - -T -) |
		(cd "$1" && tar -xf -)
}

# the objects: each source's, as automake names it (NAME.o, or
# PREFIX-NAME.o for a program's or a library's own flags)
: > "$work/objs"
missing=
for s in $(cd "$top_srcdir" && find src ui -name '*.c' | sort); do
	d=${s%/*}; n=${s##*/}; n=${n%.c}
	o="$top_builddir/$d/$n.o"
	if [ ! -f "$o" ]; then
		set -- "$top_builddir/$d/"*-"$n.o"
		o=$1
		[ $# -eq 1 ] && [ -f "$o" ] || { missing="$missing $s"; continue; }
	fi
	printf '%s\t%s\n' "$o" "$s" >> "$work/objs"
done
if [ -n "$missing" ]; then
	not_ok "every source has its object (build first):$missing"
else
	ok "every source has its object ($(wc -l < "$work/objs"), read with $NM)"
fi
nmsyms - $(cut -f1 "$work/objs") > "$work/syms"

copy "$work/tree"
violations "$work/tree" "$work/syms" > "$work/found"

# against the allow-list: what is not listed fails, and so does a listed
# line that no longer occurs
allowed() {
	sed -e '/^#/d' -e '/^[[:space:]]*$/d' -e 's/[[:space:]]*  # .*$//' "$1" |
		sort -u
}
allowed "$top_srcdir/tests/layering.allow" > "$work/allow"
if grep -v -e '^#' -e '^[[:space:]]*$' -e '  # ..*' \
	"$top_srcdir/tests/layering.allow" > "$work/bare"; then
	not_ok "every line of tests/layering.allow says what removes it ('  # ...'):"
	sed 's/^/#   /' "$work/bare"
else
	ok "every line of tests/layering.allow says what removes it"
fi
compare() { # compare FOUND ALLOW: the new lines, then the gone ones
	what "$1" | sort -u | comm -23 - "$2" > "$work/new"
	what "$1" | sort -u | comm -13 - "$2" > "$work/gone"
}
compare "$work/found" "$work/allow"
n0=$(wc -l < "$work/new")
g0=$(wc -l < "$work/gone")
if [ -s "$work/new" ]; then
	not_ok "no violation but those tests/layering.allow lists" \
		"($(wc -l < "$work/new") new):"
	awk -F'\t' 'NR == FNR { n[$0] = 1; next } $1 in n' "$work/new" "$work/found" |
		sed 's/^/#   /; s/\t\(..*\)$/   [\1]/'
else
	ok "no violation but those tests/layering.allow lists" \
		"($(wc -l < "$work/allow") still there)"
fi
if [ -s "$work/gone" ]; then
	not_ok "every line of tests/layering.allow still occurs (take these out):"
	sed 's/^/#   /' "$work/gone"
else
	ok "every line of tests/layering.allow still occurs"
fi
# and the list's check can fail: a line that does not occur, a line not
# listed
{ cat "$work/allow"
  echo "include: base/buf.c: vehicle/model.h (base is below vehicle)"
} | sort > "$work/allow2"
sed 1d "$work/allow" > "$work/allow3"
compare "$work/found" "$work/allow2"; g2=$(wc -l < "$work/gone")
compare "$work/found" "$work/allow3"; n3=$(wc -l < "$work/new")
if [ "$g2" -eq $((g0 + 1)) ] &&
	{ [ ! -s "$work/allow" ] || [ "$n3" -eq $((n0 + 1)) ]; }; then
	ok "the allow-list check finds a gone line and an unlisted one" \
		"(so it can fail)"
else
	not_ok "the allow-list check missed a planted line" \
		"($g2 gone, $n3 new; $g0, $n0 before)"
fi

# the exempt functions serve handlers of PV_CMD_ANYKEY commands (the
# table's entry names the handler and the flag)
cut -f1,3 "$work/exempt" | sort -u > "$work/handlers"
while read -r file h; do
	if tr '\n' ' ' < "$top_srcdir/$file" | grep -o "{\"[a-z]*\", $h,[^}]*" |
		grep -q PV_CMD_ANYKEY; then
		ok "$h of $file is a PV_CMD_ANYKEY handler (it may read its keys)"
	else
		not_ok "$h of $file is not a PV_CMD_ANYKEY handler:" \
			"take it out of the exemption"
	fi
done < "$work/handlers"

# the fixtures, one at a time
nfix=0
what "$work/found" | sort -u > "$work/was"
for f in "$fix"/*.plant; do
	[ -f "$f" ] || continue
	nfix=$((nfix + 1))
	name=${f##*/}
	copy "$work/tree"
	cp "$work/syms" "$work/syms.p"
	cur=
	: > "$work/want"
	while IFS= read -r l; do
		case $l in
		'in: '*) cur=${l#in: }; mkdir -p "$work/tree/${cur%/*}" ;;
		'add: '*) printf '%s\n' "${l#add: }" >> "$work/tree/$cur" ;;
		'object: '*) cur=${l#object: } ;;
		'code: '*) printf '%s\n' "${l#code: }" > "$work/planted.c"
			if $CC -c -o "$work/planted.o" "$work/planted.c" 2> "$work/cc.err"; then
				nmsyms "$cur" "$work/planted.o" >> "$work/syms.p"
			else
				not_ok "$name: $CC compiles the planted object: $(cat "$work/cc.err")"
			fi ;;
		'want: '*) printf '%s\n' "${l#want: }" >> "$work/want" ;;
		esac
	done < "$f"
	violations "$work/tree" "$work/syms.p" > "$work/planted"
	# what the plant added (a circle it closes may come with it)
	what "$work/planted" | sort -u | comm -13 "$work/was" - > "$work/added"
	sort -u "$work/want" > "$work/want.s"
	missed=$(comm -23 "$work/want.s" "$work/added")
	extra=$(comm -13 "$work/want.s" "$work/added" | grep -v '^circle: ')
	if [ ! -s "$work/want.s" ]; then
		not_ok "$name wants nothing"
	elif [ -z "$missed" ] && [ -z "$extra" ]; then
		ok "$name is found: $(tr '\n' ';' < "$work/want.s")"
	else
		not_ok "$name: missed [$missed] extra [$extra]"
	fi
done
[ "$nfix" -gt 0 ] || not_ok "no fixtures in $fix"

# libpave uses no curses or readline: the includes are checked above, the
# symbols here
lib="$top_builddir/src/libpave.a"
[ -f "$lib" ] || { not_ok "no $lib"; done_testing; exit 1; }
$NM -u "$lib" 2>/dev/null | awk '{print $NF}' | sed 's/@.*//' | sort -u \
	> "$work/undef"
[ -s "$work/undef" ] && ok "libpave has undefined symbols to check" ||
	not_ok "nm found nothing in libpave"
defs() {
	$NM -D --defined-only "$1" 2>/dev/null | awk '{print $NF}' |
		sed 's/@.*//' | sort -u
}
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

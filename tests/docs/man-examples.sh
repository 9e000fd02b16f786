#!/bin/sh
# man-examples.sh - every session in the EXAMPLES of man/pave.1 runs (as
# jq's manual does): each block marked '.\" example: NAME' (up to its .fi)
# is extracted, its roff escapes undone, and run as a script in a scratch
# folder where data, scripts and tests link to the source tree.  It must
# exit 0 with nothing on stderr, so its check lines must pass.  A block
# that writes an image is skipped when pave has no cairo.
. "$top_srcdir/tests/lib/ptest.sh"
man="$top_srcdir/man/pave.1"
work=$(mktemp -d "${TMPDIR:-/tmp}/pave-manex.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT INT TERM

awk -v dir="$work" '
/^\.\\" example: / { name = $3; file = dir "/" name ".pave"; n++; grab = 0; next }
name != "" && /^\.nf/ { grab = 1; next }
grab && /^\.fi/ { grab = 0; name = ""; close(file); next }
grab {
	line = $0
	gsub(/\\-/, "-", line); gsub(/\\\(aq/, "\047", line)
	gsub(/\\&/, "", line); gsub(/\\e/, "\\", line)
	print line > file
}
END { print n > (dir "/count") }' "$man"

count=$(cat "$work/count")
[ "$count" -ge 12 ] && ok "EXAMPLES holds $count sessions (a dozen or more)" ||
	not_ok "EXAMPLES holds only $count sessions"
cairo=no
grep -q '^#define HAVE_CAIRO 1' "$top_builddir/config.h" && cairo=yes
for f in "$work"/*.pave; do
	name=$(basename "$f" .pave)
	if [ $cairo = no ] && grep -q 'output=[^ ]*\.\(png\|svg\|pdf\)' "$f"; then
		ok "# SKIP example $name writes an image: pave has no cairo"
		continue
	fi
	dir="$work/run-$name"
	mkdir "$dir"
	for l in data tests scripts; do ln -s "$top_srcdir/$l" "$dir/$l"; done
	cp "$f" "$dir/example.pave"
	(cd "$dir" && "$PAVE" example.pave > out 2> err)
	st=$?
	if [ $st -eq 0 ] && [ ! -s "$dir/err" ]; then
		ok "example $name: $(wc -l < "$f") lines run, $(grep -c '^check ' "$f") checks pass"
	else
		not_ok "example $name: exit $st"
		sed 's/^/# /' "$dir/err" | head -10
	fi
	if grep -q 'output=response.png' "$f" && [ $cairo = yes ]; then
		od -An -c -N4 "$dir/response.png" | grep -q 'P   N   G' &&
			ok "example $name: its PNG is a PNG" || not_ok "example $name: no PNG"
	fi
done
done_testing

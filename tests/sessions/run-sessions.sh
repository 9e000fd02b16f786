#!/bin/sh
# run-sessions.sh - golden session tests.  For each tests/sessions/NAME.pave:
# run pave on it in a scratch folder (where data, tests and scripts link to
# the source tree, so files saved stay there), and compare its stdout with
# NAME.out and its stderr with NAME.err.  A NAME.err means the script is
# expected to fail: exit status 1.  NAME.args holds extra options (-k).
# PAVE_UPDATE=1 rewrites the expected files instead (review the diff!).
. "$top_srcdir/tests/lib/ptest.sh"
work=$(mktemp -d "${TMPDIR:-/tmp}/pave-sessions.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT INT TERM

# Inputs too awkward to commit: a 2 MiB line, binary garbage.
mkdir "$work/gen"
awk 'BEGIN { s = "1"; while (length(s) < 2200000) s = s s; print s }' \
	> "$work/gen/longline.csv"
printf 'x,z\n0,1\n\001\002\003\000\377\376garbage\n' > "$work/gen/binary.csv"
printf '\177ELF\002\001\001\000\000\000' > "$work/gen/elf.pave"

sessions=${1:-"$top_srcdir"/tests/sessions/*.pave}
for f in $sessions; do
	name=$(basename "$f" .pave)
	dir="$work/run-$name"
	mkdir "$dir"
	for l in data tests scripts gen; do
		case $l in
		gen) ln -s "$work/gen" "$dir/gen" ;;
		*) ln -s "$top_srcdir/$l" "$dir/$l" ;;
		esac
	done
	args=
	[ -f "${f%.pave}.args" ] && args=$(cat "${f%.pave}.args")
	(cd "$dir" && "$PAVE" $args "tests/sessions/$name.pave" \
		> "$dir/stdout" 2> "$dir/stderr")
	status=$?
	want_status=0
	[ -f "${f%.pave}.err" ] && want_status=1
	if [ -n "$PAVE_UPDATE" ]; then
		cp "$dir/stdout" "${f%.pave}.out"
		if [ -s "$dir/stderr" ] || [ -f "${f%.pave}.err" ]; then
			cp "$dir/stderr" "${f%.pave}.err"
		fi
		ok "$name: updated"
		continue
	fi
	fail=
	if ! cmp -s "$dir/stdout" "${f%.pave}.out"; then
		fail="stdout differs"
		diff -u "${f%.pave}.out" "$dir/stdout" | head -40 | sed 's/^/# /'
	fi
	if [ -f "${f%.pave}.err" ]; then
		if ! cmp -s "$dir/stderr" "${f%.pave}.err"; then
			fail="$fail stderr differs"
			diff -u "${f%.pave}.err" "$dir/stderr" | head -40 | sed 's/^/# /'
		fi
	elif [ -s "$dir/stderr" ]; then
		fail="$fail unexpected stderr"
		head -20 "$dir/stderr" | sed 's/^/# /'
	fi
	[ "$status" -eq "$want_status" ] || fail="$fail exit $status, expected $want_status"
	[ "$status" -lt 128 ] || fail="$fail CRASHED (signal $((status - 128)))"
	if [ -z "$fail" ]; then ok "$name"; else not_ok "$name: $fail"; fi
done
done_testing

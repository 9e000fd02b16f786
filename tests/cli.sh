#!/bin/sh
# cli.sh - options, exit statuses and the input sources of main.c.
. "$top_srcdir/tests/lib/ptest.sh"
work=$(mktemp -d "${TMPDIR:-/tmp}/pave-cli.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT INT TERM
cd "$work" || exit 1

"$PAVE" --help > out 2>&1; st=$?
[ $st -eq 0 ] && grep -q '^Usage: pave' out && ok "--help" || not_ok "--help ($st)"
# no placeholder bug address (issue 14): a real one, or none at all
! grep -qi 'invalid\|Report bugs to: *$' out && ok "--help names no fake bug address" ||
	not_ok "--help: $(grep 'Report bugs' out)"
"$PAVE" --version > out 2>&1; st=$?
[ $st -eq 0 ] && grep -q '^pave [0-9]' out && ok "--version" || not_ok "--version"
"$PAVE" --frobnicate > out 2>&1; st=$?
[ $st -eq 2 ] && grep -q "Try 'pave --help'" out && ok "bad option: exit 2" || not_ok "bad option ($st)"
"$PAVE" --list-commands | grep -qx load && ok "--list-commands" || not_ok "--list-commands"
# -q: update re-runs quietly, as the statements it re-runs would be
out=$("$PAVE" -q -c "W = road white J1=1e-6; S1 = vehicle new sdof; R = response S1 road=W speed=10 output=body.acc; W = road white J1=4e-6; update; print R.ms"); st=$?
[ $st -eq 0 ] && [ "$(printf '%s\n' "$out" | wc -l)" -eq 1 ] && ok "-q: update prints nothing of its own" || not_ok "-q update: '$out'"

out=$("$PAVE" -c 'echo one; echo two'); st=$?
[ $st -eq 0 ] && [ "$out" = "one
two" ] && ok "-c with ;" || not_ok "-c: '$out'"
out=$(printf 'echo a\necho b\n' | "$PAVE" -); st=$?
[ $st -eq 0 ] && [ "$out" = "a
b" ] && ok "- reads stdin" || not_ok "stdin: '$out'"
out=$(printf 'echo piped\n' | "$PAVE"); st=$?
[ "$out" = "piped" ] && ok "no terminal: reads stdin" || not_ok "no tty: '$out'"
printf 'echo file\n' > s.pave
out=$("$PAVE" -s s.pave) && [ "$out" = "file" ] && ok "-s FILE" || not_ok "-s"
out=$("$PAVE" s.pave -c 'echo after') && [ "$out" = "file
after" ] && ok "sources run in order" || not_ok "order: '$out'"

printf 'echo 1\nbogus\necho 3\n' > bad.pave
"$PAVE" bad.pave > out 2> err; st=$?
[ $st -eq 1 ] && [ "$(cat out)" = "1" ] && ok "stops at the first error, exit 1" || not_ok "bail ($st)"
grep -q '^bad.pave:2: error: unknown command' err && ok "FILE:LINE: error:" || not_ok "message: $(cat err)"
"$PAVE" -k bad.pave > out 2> err; st=$?
[ $st -eq 1 ] && [ "$(cat out)" = "1
3" ] && ok "-k goes on and exits 1" || not_ok "-k ($st)"
"$PAVE" missing.pave > out 2> err; st=$?
[ $st -eq 1 ] && grep -q "cannot open 'missing.pave'" err && ok "missing script" || not_ok "missing script ($st)"
"$PAVE" . > out 2> err; st=$?
[ $st -eq 1 ] && grep -q "is a directory" err && ok "a directory as a script" || not_ok "dir script"
printf 'echo a \\\n  b \\\n  c\necho d\n' > cont.pave
out=$("$PAVE" cont.pave) && [ "$out" = "a    b    c
d" ] && ok "continuation lines" || not_ok "continuation: '$out'"
printf 'echo x\nbogus \\\n  y\n' > cont2.pave
"$PAVE" cont2.pave > out 2> err
grep -q '^cont2.pave:2: error' err && ok "continued statement reports its first line" || not_ok "cont line: $(cat err)"
printf 'source s.pave\nsource nest.pave\n' > nest.pave
"$PAVE" nest.pave > out 2> err; st=$?
[ $st -eq 1 ] && grep -q 'nested more than 16 deep' err && ok "recursive source stops" || not_ok "recursion ($st): $(head -c 300 err)"
printf 'quit\necho not\n' > q.pave
out=$("$PAVE" q.pave -c 'echo nor') && [ -z "$out" ] && ok "quit stops everything" || not_ok "quit: '$out'"
LC_ALL=de_DE.UTF-8 "$PAVE" -c 'set digits 3; check x.y 1' > out 2> err
grep -q "no object named 'x'" err && ok "messages in C locale" || not_ok "locale: $(cat err)"
done_testing

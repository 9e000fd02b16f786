#!/bin/sh
# journal.sh - the journal and record through the plain prompt (--line,
# no terminal needed): statements land in the state directory as they run,
# failures marked; --recover replays what succeeded; record writes a
# script that replays; with nothing to recover, a clear error.
. "$top_srcdir/tests/lib/ptest.sh"
work=$(mktemp -d "${TMPDIR:-/tmp}/pave-journal.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT INT TERM
cd "$work" || exit 1
ln -s "$top_srcdir/data" data
state="$work/state"
printf 'P = load data/surveys/triangle_bump_profile_dx0.25m.csv\nbogus\nst = stats P\nprint st.z.n\nrecord r.pave\n' |
	XDG_STATE_HOME="$state" HOME="$work" "$PAVE" --line > out 2> err; st=$?
[ $st -eq 1 ] && ok "a failed statement: exit 1" || not_ok "exit $st"
grep -qx 122 out && ok "the statements ran" || not_ok "out: $(cat out)"
j=$(ls "$state"/pave/session-*.pave 2>/dev/null)
[ "$(echo "$j" | wc -w)" -eq 1 ] && ok "one journal in \$XDG_STATE_HOME/pave" || not_ok "journals: $j"
grep -A1 '^bogus$' "$j" | grep -qx '#! failed' && ok "the failure marked in the journal" || not_ok "journal: $(cat "$j")"
grep -q "^# cwd: $work$" "$j" && ok "the journal records the folder" || not_ok "cwd: $(grep cwd "$j")"
[ "$(grep -v '^#' r.pave)" = "P = load data/surveys/triangle_bump_profile_dx0.25m.csv
st = stats P
print st.z.n" ] && ok "record: the statements that succeeded" || not_ok "r.pave: $(cat r.pave)"
"$PAVE" r.pave > rec.out 2>&1 && grep -qx 122 rec.out && ok "the record replays" || not_ok "replay: $(cat rec.out)"
mkdir elsewhere
(cd elsewhere && XDG_STATE_HOME="$state" "$PAVE" --line --recover < /dev/null > ../out2 2> ../err2); st=$?
[ $st -eq 0 ] && grep -qx 122 out2 && ok "--recover replays the journal" || not_ok "recover ($st): $(cat out2 err2)"
grep -q "recovered 3 statements" err2 && ok "and says what it recovered" || not_ok "err2: $(cat err2)"
grep -q "bogus" out2 err2 && not_ok "the failed statement replayed" || ok "not the failed statement"
grep -q "from data/surveys" out2 && ok "file names relative to the journal's folder" || not_ok "paths: $(cat out2)"
XDG_STATE_HOME="$work/empty" "$PAVE" --line --recover < /dev/null > out3 2> err3; st=$?
[ $st -eq 1 ] && grep -q "no journal to recover" err3 && ok "nothing to recover: an error" || not_ok "empty ($st): $(cat err3)"
XDG_STATE_HOME="$state" "$PAVE" --line < /dev/null > /dev/null 2>&1
[ "$(ls "$state"/pave/session-*.pave | wc -l)" -eq 2 ] && ok "an empty session leaves no journal" || not_ok "journals: $(ls "$state/pave")"
printf 'echo no state\n' | env -u XDG_STATE_HOME -u HOME "$PAVE" --line > out4 2>&1; st=$?
[ $st -eq 0 ] && grep -q "no state" out4 && ok "no state directory: still works" || not_ok "no state ($st): $(cat out4)"
done_testing

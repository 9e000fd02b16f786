#!/bin/sh
# recover.sh - the journal: every statement typed is in a file in the state
# directory as soon as it runs, so killing the terminal loses nothing;
# pave --recover replays what succeeded; record writes a script that
# replays the session.
. "$top_srcdir/tests/tmux/lib.sh"
start r1 100 30
ready r1
type_line r1 "P = load data/surveys/triangle_bump_profile_dx0.25m.csv"
wait_for r1 "Plot: P" > /dev/null
type_line r1 "st = stats P"
type_line r1 "bogus"
wait_for r1 "unknown command 'bogus'" > /dev/null
type_line r1 "W = load data/surveys/wtp46_running_iri.csv columns=x,z"
wait_for r1 "Plot: W" > /dev/null && ok "work done" || not_ok "work"
pid=$(pave_pid r1)
tm kill-session -t r1
wait_exit "$pid"
j=$(ls "$work/state/pave"/session-*.pave 2>/dev/null | head -1)
[ -n "$j" ] && ok "a journal in the state directory" || not_ok "no journal"
grep -q "^st = stats P$" "$j" && grep -q "^W = load data" "$j" && ok "it has the statements" || not_ok "journal: $(cat "$j")"
grep -A1 "^bogus$" "$j" | grep -q "^#! failed$" && ok "the failure marked" || not_ok "no failure mark"

start r2 100 30 -- --recover
wait_for r2 "recovered 3 statements" && ok "pave --recover replays 3" || not_ok "recover"
screen r2 | grep -q ">W  *profile" && screen r2 | grep -q " P  *profile" && screen r2 | grep -q " st  *table" \
	&& ok "the objects are back" || not_ok "objects"
screen r2 | grep -q "bogus" && not_ok "the failed statement replayed" || ok "the failed one is not replayed"
screen r2 | grep -q "Plot: W" && ok "the newest plotted" || not_ok "plot"
type_line r2 "record rec.pave"
wait_for r2 "session recorded to rec.pave" && ok "record" || not_ok "record"
type_line r2 "quit"
wait_status r2
[ "$(ls "$work/state/pave"/session-*.pave | wc -l)" -eq 2 ] && ok "a new journal for the new session" || not_ok "journals: $(ls "$work/state/pave")"
grep -c "^P = load\|^st = stats\|^W = load" "$work/run/rec.pave" | grep -qx 3 && ok "the record holds the 3 statements" || not_ok "rec: $(cat "$work/run/rec.pave")"
grep -v "^#" "$work/run/rec.pave" | grep -q "bogus\|record\|quit" && not_ok "record has too much" || ok "and nothing else"
(cd "$work/run" && "$PAVE" rec.pave > rec.out 2> rec.err); st=$?
[ $st -eq 0 ] && grep -q "^W: profile, 1 track" "$work/run/rec.out" && ok "the record replays (pave rec.pave)" || not_ok "replay ($st): $(cat "$work/run/rec.err")"
done_testing

#!/bin/sh
# resize.sh - the workbench follows the terminal's size (SIGWINCH): the
# plot grows with the pane, below 60x16 a message replaces the panes (the
# command line still works), and the panes come back; NO_COLOR and a
# monochrome terminal draw without colour; TERM=dumb gives the plain prompt.
. "$top_srcdir/tests/tmux/lib.sh"
start z 100 30
ready z
type_line z "B = load data/surveys/triangle_bump_profile_dx0.25m.csv"
wait_for z "Plot: B" > /dev/null
# the column where the x label ends tells the plot's width
xlab_end() { screen z | awk '/x \[m\]/ { print index($0, "x [m]") + 4; exit }'; }
a=$(xlab_end)
[ -n "$a" ] && [ "$a" -gt 50 ] && [ "$a" -le 68 ] && ok "at 100x30 the plot pane is 68 wide ($a)" || not_ok "plot at 100x30: '$a'"
tm resize-window -t z -x 160 -y 48
grown() { [ "$(screen z | wc -l)" -eq 48 ] && [ "$(xlab_end)" -gt 100 ] 2> /dev/null; }
wait_until grown
b=$(xlab_end)
[ -n "$b" ] && [ "$b" -gt 100 ] && [ "$b" -le 109 ] && ok "at 160x48 the plot grows to 109 ($b)" || not_ok "plot at 160x48: '$b'"
[ "$(screen z | wc -l)" -eq 48 ] && ok "48 rows drawn" || not_ok "rows: $(screen z | wc -l)"
screen z | grep -q "0.020+" && ok "the plot was drawn again" || not_ok "no plot after resize"
tm resize-window -t z -x 59 -y 20
wait_for z "pave needs 60x16 (this is 59x20)" 3 && ok "59x20: the message" || not_ok "no message at 59x20"
screen z | grep -q "Objects" && not_ok "panes still shown" || ok "no panes below 60 columns"
type_line z "echo typed while small"
entered() { ! cmdline z | grep -q 'typed while small'; }
wait_until entered
tm resize-window -t z -x 80 -y 15
wait_for z "this is 80x15" 3 && ok "80x15: the message" || not_ok "no message at 80x15"
tm resize-window -t z -x 60 -y 16
wait_for z "Objects" 3 && ok "60x16: the panes again" || not_ok "no panes at 60x16"
screen z | grep -q "Plot: B" && ok "with the plot" || not_ok "plot gone"
screen z | grep -q "> echo typed while small" && ok "what was typed while small ran" || not_ok "typed line lost"
keys z F10

# colour: on by default, none with NO_COLOR, none on a monochrome terminal
sgr_colours() { tm capture-pane -e -p -t "$1" | grep -c "$(printf '\033')\[[0-9;]*3[1-6][;m]"; }
start col 100 30
wait_for col "pave>" > /dev/null
type_line col "T = load tests/sessions/small.csv"
wait_for col "Plot: T" > /dev/null
coloured() { [ "$(sgr_colours col)" -gt 0 ]; }
wait_until coloured && ok "series in colour by default" || not_ok "no colour"
start nc 100 30 NO_COLOR=1
wait_for nc "pave>" > /dev/null
type_line nc "T = load tests/sessions/small.csv"
# the legend drawn: the plot is whole
wait_for nc "* left   + right" > /dev/null
[ "$(sgr_colours nc)" -eq 0 ] && ok "NO_COLOR: no colour" || not_ok "NO_COLOR coloured"
screen nc | grep -q "* left   + right" && ok "NO_COLOR: markers tell the series apart" || not_ok "NO_COLOR legend"
start mono 100 30 TERM=vt100
wait_for mono "pave>" > /dev/null
type_line mono "T = load tests/sessions/small.csv"
wait_for mono "Plot: T" 5 && ok "a monochrome terminal (vt100) works" || not_ok "vt100"
[ "$(sgr_colours mono)" -eq 0 ] && ok "vt100: no colour" || not_ok "vt100 coloured"
start dumb 100 30 TERM=dumb
wait_for dumb "pave>" > /dev/null
type_line dumb "echo plain"
wait_for dumb "plain" 3 && ok "TERM=dumb: the plain prompt" || not_ok "TERM=dumb"
screen dumb | grep -q "Objects" && not_ok "TERM=dumb drew panes" || ok "TERM=dumb: no panes"
done_testing

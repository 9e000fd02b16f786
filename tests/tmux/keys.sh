#!/bin/sh
# keys.sh - the key bindings: the defaults (data/keys.pave) as F1 lists
# them, a user's ~/.config/pave/keys.pave that rebinds and unbinds keys
# and binds one to a command line, $XDG_CONFIG_HOME/pave/keys.pave taking
# the place of ~/.config, a bad line reported as FILE:LINE with a caret
# (and the file then not used), and Alt keys reaching readline (M-b and
# M-f move a word, M-. inserts the last word of the previous line).
. "$top_srcdir/tests/tmux/lib.sh"

# the defaults
start k 120 40
ready k
keys k F1
wait_for k "Keys:" > /dev/null
screen k | grep -q "(bindings read from the defaults, data/keys.pave)" && ok "F1 names where the bindings come from" || not_ok "from"
screen k | grep -q "^x  F10  *quit" && screen k | grep -q "^x  C-l  *redraw the screen" && ok "F1 lists the default bindings" || not_ok "defaults"
# the help closed before the next key (Esc then a key at once is Alt-key)
keys k Escape; wait_gone k "Keys:" > /dev/null
type_line k "echo abc def"
wait_for k "> echo abc def" > /dev/null
keys k -l "echo one two"; keys k M-b; keys k -l "X"; keys k Enter
wait_for k "> echo one Xtwo" 3 && ok "M-b reaches readline (a word back)" || not_ok "M-b: $(cmdline k)"
keys k -l "echo ab cd"; keys k C-a; keys k M-f; keys k M-f; keys k -l "Z"; keys k Enter
wait_for k "> echo abZ cd" 3 && ok "M-f reaches readline (a word forward; C-a to the start)" || not_ok "M-f: $(cmdline k)"
keys k -l "echo "; keys k M-.; keys k Enter
wait_for k "> echo cd" 3 && ok "M-. reaches readline (the last word of the line before)" || not_ok "M-.: $(cmdline k)"
keys k F10
wait_status k && ok "F10 quits by default" || not_ok "F10"

# a user's file: F10 unbound, F2 quits, F5 runs a command line
mkdir -p "$work/home/.config/pave"
cat > "$work/home/.config/pave/keys.pave" <<'KEYS'
# mine
unbind any F10
bind any F2 quit
bind panes F5 run echo hello from F5   # a comment
KEYS
start u 120 40
ready u
wait_for u "F1 help  Tab panes  F2 quit" 3 && ok "the status line's hint follows the bindings" || not_ok "hint"
keys u F5
wait_for u "> echo hello from F5" 3 && screen u | grep -q "^xhello from F5" && ok "F5 runs its command line" || not_ok "F5"
keys u F10
sync_keys u > /dev/null
[ -f "$work/u.status" ] && not_ok "F10 still quits" || ok "F10 unbound: it does not quit"
keys u F1
wait_for u "Keys:" > /dev/null
screen u | grep -q "then $work/home/.config/pave/keys.pave" && ok "F1 names the user's file" || not_ok "from user"
screen u | grep -q "^x  F2  *quit" && screen u | grep -q "^x  F5  *run echo hello from F5" && ok "F1 lists the bindings in force" || not_ok "list"
screen u | grep -q "^x  F10 " && not_ok "F1 lists F10" || ok "and not the unbound F10"
keys u Escape; wait_gone u "Keys:" > /dev/null
keys u F2
wait_status u && ok "F2 quits" || not_ok "F2"

# XDG_CONFIG_HOME is honoured (and ~/.config then not read)
mkdir -p "$work/xdg/pave"
printf 'bind any F3 quit\n' > "$work/xdg/pave/keys.pave"
start x 120 40 XDG_CONFIG_HOME="$work/xdg"
ready x
keys x F2
sync_keys x > /dev/null
[ -f "$work/x.status" ] && not_ok "~/.config read despite XDG_CONFIG_HOME" || ok "with XDG_CONFIG_HOME, ~/.config is not read"
keys x F3
wait_status x && ok "\$XDG_CONFIG_HOME/pave/keys.pave binds F3" || not_ok "F3"

# a bad line: FILE:LINE: error, the line, the caret; the file is not used
printf '# bad\nbind any F4 quit\nbind any F99 help\n' > "$work/xdg/pave/keys.pave"
start b 120 40 XDG_CONFIG_HOME="$work/xdg"
ready b
wait_for b "$work/xdg/pave/keys.pave:3: error: unknown key 'F99'" 3 && ok "a bad key: FILE:LINE: error naming it" || not_ok "error"
screen b | grep -q "^x  bind any F99 help" && screen b | grep -q "^x           ^~~ " && ok "the line quoted, the caret under F99" || not_ok "caret"
screen b | grep -q "keys.pave: not used (the defaults are in force)" && ok "and the file is not used" || not_ok "not used"
keys b F4
sync_keys b > /dev/null
[ -f "$work/b.status" ] && not_ok "F4 of the bad file bound" || ok "not even its good lines"
printf 'bind form Tab next-pane\n' > "$work/xdg/pave/keys.pave"
start c 120 40 XDG_CONFIG_HOME="$work/xdg"
ready c
wait_for c "keys.pave:1: error: action 'next-pane' is not one of this context's: " 3 && ok "an action of another context is refused, with the context's list" || not_ok "context"
keys c F10
wait_status c && ok "the defaults are in force" || not_ok "defaults after error"
done_testing

# funclen.awk - the functions of C files longer than LIMIT lines, as
# FILE:LINE NAME LINES.  A function is a body opened by "{" in column 0
# after the line of its declarator (the house style), closed by "}" in
# column 0.
/^[a-zA-Z].*\(/ && !/;[ \t]*$/ { cand = $0; candline = FNR }
/^\{/ { if (cand != "") { start = candline; name = cand; infn = 1 } }
/^\}/ && infn { n = FNR - start + 1; if (n > LIMIT) { sub(/\(.*/, "", name); m = split(name, w, /[ *]+/); printf "%s:%d %s %d\n", FILENAME, start, w[m], n } infn = 0; cand = "" }

# allocs.awk - rule 7 of tests/layering.sh: no large allocation outside
# the budget (base/budget.h, issue 19).  Run on the .c files of the
# domains (the folders DESIGN.md's layers mark "domain"); prints one
# violation a line, WHAT TAB DETAIL, as rules.awk does.
#
# An allocation is a call of malloc, calloc, realloc, fftw_malloc,
# fftw_alloc_real/complex, pv_fft_alloc_real/complex, pv_big_alloc, or of
# a constructor that sizes an object (pv_obj_new, pv_signal_new,
# pv_profile_new, pv_spec_new); its size is the arguments that size it
# (all of malloc's and calloc's, realloc's second, the constructors'
# count).  A size is constant when nothing but sizeof terms, numbers,
# casts and upper-case macros (PV_SWEEP_MAX, CHUNK) is left in it; a
# size that is not (a count from the input) must be
#   - in a function that asks the budget itself: calls pv_budget_need,
#     pv_budget_charge, pv_budget_alloc, pv_fft_plan, or a function whose
#     name ends in _need (pv_rig_need, pv_arg_need: each such function
#     must call one of the four itself, checked too), or
#   - marked on its statement's lines, on the comment just above it, or
#     for the whole function on a comment before its first statement:
#     /* budget: FUNC */ naming a function that asks the budget for it
#     (the handler that charged the table its helper makes), or the
#     function named *_bytes that states the size to the askers
#     (pv_correl_bytes; checked: a function that asks calls it), or
#     /* bounded: WHY */ when the size has a bound the code states
#     (PV_SWEEP_MAX values, a model's rows).
# The constructors' own bodies pass their callers' counts on and are
# not looked at; their callers are.
# What it proves: no size-dependent allocation of a domain escapes a
# budget call near it or a stated reason.  What it cannot: that the
# estimate asked is the allocation's size, or that a bound is true;
# test_budget_all.c runs every command just over the budget for that.
function out(what, detail) {
	if (!(what in said)) {
		said[what] = 1
		print what "\t" detail
	}
}
function show(p) { sub(/^src\//, "", p); return p }
# the text of the call's arguments starting after "(" at s[i..]: up to
# the matching ")", or the rest
function args_of(s, i,    d, c, o) {
	d = 1
	o = ""
	for (; i <= length(s); i++) {
		c = substr(s, i, 1)
		if (c == "(") d++
		else if (c == ")" && --d == 0) break
		o = o c
	}
	return o
}
# argument k (1-based) of an argument list, split at the commas outside
# parentheses
function arg(a, k,    i, c, d, n, o) {
	d = 0
	n = 1
	o = ""
	for (i = 1; i <= length(a); i++) {
		c = substr(a, i, 1)
		if (c == "(") d++
		else if (c == ")") d--
		else if (c == "," && d == 0) {
			if (n == k) return o
			n++
			o = ""
			continue
		}
		o = o c
	}
	return n == k ? o : ""
}
# 1 when size text s is constant
function constant(s) {
	gsub(/sizeof[ \t]*\([^()]*\)/, " ", s)        # sizeof(double)
	gsub(/sizeof[ \t]*[*]*[A-Za-z_][A-Za-z0-9_]*((->|\.)[A-Za-z_][A-Za-z0-9_]*|\[[^]]*\])*/, " ", s)
	gsub(/\((size_t|int|long|double|unsigned|unsigned long)\)/, " ", s)
	gsub(/[A-Z][A-Z0-9_]+/, " ", s)              # macros
	gsub(/[0-9.]+[uUlLfFeE]*/, " ", s)
	return s !~ /[A-Za-z_]/
}
function size_of(name, a) {
	if (name == "calloc") return arg(a, 1) "," arg(a, 2)
	if (name == "realloc") return arg(a, 2)
	if (name == "pv_obj_new") return arg(a, 2)
	if (name ~ /^pv_(signal|profile|spec)_new$/) return arg(a, 1)
	return a
}
# the statement st (comments out, strings emptied) of function fn:
# its allocations, its budget calls
function statement(st, mk,    s, name, a, sz) {
	if (st ~ /(^|[^A-Za-z0-9_])(pv_budget_(need|charge|alloc)|pv_fft_plan|[A-Za-z0-9_]*_need)[ \t]*\(/) {
		asks[FILENAME, fn] = 1
		asked[fn] = 1
	}
	s = st # the *_bytes functions it calls
	while (match(s, /[A-Za-z_][A-Za-z0-9_]*_bytes[ \t]*\(/)) {
		name = substr(s, RSTART, RLENGTH)
		sub(/[ \t]*\($/, "", name)
		bytes[FILENAME, fn, name] = 1
		s = substr(s, RSTART + RLENGTH)
	}
	s = st
	while (match(s, /(^|[^A-Za-z0-9_])(malloc|calloc|realloc|fftw_malloc|fftw_alloc_(real|complex)|pv_fft_alloc_(real|complex)|pv_big_alloc|pv_obj_new|pv_signal_new|pv_profile_new|pv_spec_new)[ \t]*\(/)) {
		name = substr(s, RSTART, RLENGTH)
		sub(/^[^A-Za-z_]/, "", name)
		sub(/[ \t]*\($/, "", name)
		a = args_of(s, RSTART + RLENGTH)
		s = substr(s, RSTART + RLENGTH)
		sz = size_of(name, a)
		if (constant(sz) || fn ~ /^pv_(obj|signal|profile|spec)_new$/)
			continue
		n_al++
		al_file[n_al] = FILENAME
		al_fn[n_al] = fn
		al_call[n_al] = name "(" a ")"
		al_mark[n_al] = mk
	}
}
# the marker of a comment: "budget: FUNC", "bounded: ...", or ""
function marker(c,    m) {
	if (match(c, /budget:[ \t]*[A-Za-z_][A-Za-z0-9_]*/)) {
		m = substr(c, RSTART, RLENGTH)
		sub(/budget:[ \t]*/, "", m)
		return "budget " m
	}
	if (c ~ /bounded:/) return "bounded"
	return ""
}
FNR == 1 { fn = ""; cand = ""; incomment = 0; st = ""; mk = ""; above = ""
	    fmark = ""; first = 0 }
{
	line = $0
	com = ""
	# comments out (their text kept for the markers), strings emptied
	if (incomment) {
		if (match(line, /\*\//)) {
			com = substr(line, 1, RSTART)
			line = substr(line, RSTART + 2)
			incomment = 0
		} else {
			if ((m = marker(line)) != "") {
				above = m
				if (first) fmark = m
			}
			next
		}
	}
	while (match(line, /\/\*([^*]|\*+[^*\/])*\*+\//)) {
		com = com substr(line, RSTART, RLENGTH)
		line = substr(line, 1, RSTART - 1) " " substr(line, RSTART + RLENGTH)
	}
	if (match(line, /\/\*/)) {
		com = com substr(line, RSTART)
		line = substr(line, 1, RSTART - 1)
		incomment = 1
	}
	sub(/\/\/.*$/, "", line)
	gsub(/"([^"\\]|\\.)*"/, "\"\"", line)
	m = marker(com)
	if (line ~ /^[ \t]*$/) { # a comment alone: for the next statement
		if (m != "") {
			above = m
			if (first) fmark = m # before the first: the function's
		}
		next
	}
	if (m != "") mk = m
}
/^[A-Za-z_]/ && line ~ /[A-Za-z_][A-Za-z0-9_]*[ \t]*\(/ && line !~ /;[ \t]*$/ {
	s = line
	sub(/\(.*/, "", s)
	sub(/[ \t]+$/, "", s)
	sub(/.*[^A-Za-z0-9_]/, "", s)
	if (s != "") cand = s
}
/^\{/ { fn = cand; defined[FILENAME, fn] = 1; st = ""; mk = ""; above = ""
	fmark = ""; first = 1; next }
/^\}/ { fn = ""; st = ""; mk = ""; above = ""; fmark = ""; first = 0; next }
{
	w = line
	sub(/^[ \t]+/, "", w)
	st = st (st == "" ? "" : " ") w
	if (line ~ /[;{}][ \t]*$/) {
		if (fn != "")
			statement(st, mk != "" ? mk : above != "" ? above : fmark)
		st = ""
		mk = ""
		above = ""
		first = 0
	}
}
END {
	# a *_bytes function called by a function that asks is asked for,
	# and so are the *_bytes functions an asked one adds up
	for (k in bytes) {
		split(k, fk, SUBSEP)
		if ((fk[1], fk[2]) in asks)
			asked[fk[3]] = 1
	}
	for (more = 1; more; ) {
		more = 0
		for (k in bytes) {
			split(k, fk, SUBSEP)
			if (fk[2] ~ /_bytes$/ && (fk[2] in asked) &&
			    !(fk[3] in asked)) {
				asked[fk[3]] = 1
				more = 1
			}
		}
	}
	# a function named *_need asks the budget itself
	for (k in defined) {
		split(k, fk, SUBSEP)
		if (fk[2] ~ /_need$/ && !(k in asks))
			out("need: " show(fk[1]) ": " fk[2] " (named _need, " \
			    "asks no budget)", "")
	}
	for (i = 1; i <= n_al; i++) {
		f = al_fn[i]
		m = al_mark[i]
		if ((al_file[i], f) in asks || m == "bounded") continue
		if (m ~ /^budget /) {
			g = substr(m, 8)
			if (g in asked) continue
			out("alloc: " show(al_file[i]) ": " f ": budget: " g \
			    " (names a function that asks no budget)", al_call[i])
			continue
		}
		out("alloc: " show(al_file[i]) ": " f " (a size from the " \
		    "input, asked of no budget)", al_call[i])
	}
}

# rules.awk - the layering rules (tests/layering.sh runs it; DESIGN.md
# "The layers and their folders" declares the order it reads).
#
# Variables (awk -v): layers, uilayers (the two blocks of DESIGN.md);
# and files to read: files (every .c/.h of the tree, one a line:
# src/base/buf.c, ui/wb.h), incs (FILE TAB INCLUDE; <...> for a system
# header), syms (FILE TAB D|U TAB SYMBOL, from nm), greps (key|name|write
# TAB FILE TAB FUNCTION TAB WHAT, from calls.awk), exempt (FILE TAB
# FUNCTION TAB HANDLER: a function that may read its keys itself).
# Prints one violation a line: WHAT TAB DETAIL (DETAIL may be empty).

function v(what, detail) {
	if (!(what in said)) {
		said[what] = 1
		print what "\t" detail
	}
}
function show(p) { sub(/^src\//, "", p); return p }
function base(p) { sub(/.*\//, "", p); return p }
function dir(p) { if (p !~ /\//) return ""; sub(/[^\/]*$/, "", p); return p }
function first(s) { sub(/^ +/, "", s); sub(/ .*/, "", s); return s }
# a path with x/../ taken out
function norm(p,    n, w, i, out, k, st) {
	n = split(p, w, "/")
	k = 0
	for (i = 1; i <= n; i++) {
		if (w[i] == "..") { if (k > 0) k--; continue }
		if (w[i] != ".") st[++k] = w[i]
	}
	out = st[1]
	for (i = 2; i <= k; i++) out = out "/" st[i]
	return out
}
# the role of a file in a domain: the commands and the objects' shape
# speak the language, the rest is numerical
function role(p,    b) {
	b = base(p)
	return (b ~ /^cmd_/ || b ~ /obj\.[ch]$/) ? "cmd" : "num"
}
# read a block: a rank a line; the "|" parts of a line stand side by side
function block(text, isui,    nl, ln, i, j, np, part, nw, w, name, k, r) {
	nl = split(text, ln, "\n")
	for (i = 1; i <= nl; i++) {
		if (ln[i] ~ /^[ \t]*$/) continue
		r = ++nrank[isui]
		np = split(ln[i], part, "|")
		for (j = 1; j <= np; j++) {
			nw = split(part[j], w, " ")
			if (nw == 0) continue
			name = w[1]
			if (isui) {
				urank[name] = r
				for (k = 2; k <= nw; k++) ufile["ui/" w[k]] = name
				continue
			}
			rank[name] = r
			for (k = 2; k <= nw; k++) {
				if (w[k] == "domain") domain[name] = 1
				else if (w[k] ~ /\/$/) folder[w[k]] = name
				else lfile[w[k]] = name
			}
		}
	}
}
function layerof(p,    d) {
	if (p in lfile) return lfile[p]
	d = dir(p)
	return (d in folder) ? folder[d] : ""
}
function why_order(la, lb) {
	if (rank[lb] > rank[la]) return la " is below " lb
	if (rank[lb] == rank[la] && la != lb)
		return la " and " lb " stand side by side"
	return ""
}
function why_ui(a, b,    ga, gb) {
	ga = ufile[a]
	gb = ufile[b]
	if (ga == "" || gb == "") return ""
	if (urank[gb] > urank[ga]) return "ui's " ga " is below its " gb
	if (urank[gb] == urank[ga] && ga != gb)
		return "ui's " ga " and " gb " stand side by side"
	return ""
}
# why a may not use b (include it: inc, or call it), or ""
function why(a, b, inc,    la, lb, w) {
	la = layerof(a)
	lb = layerof(b)
	if (la == "" || lb == "") return ""
	if ((w = why_order(la, lb)) != "") return w
	if (domain[la] && role(a) == "num") {
		if (lb == "lang")
			return "a numerical file " (inc ? "includes no lang header" \
			    : "calls no lang function")
		if (domain[lb] && role(b) == "cmd")
			return "a numerical file " (inc ? "includes no command or " \
			    "object header" : "calls no command or object function")
	}
	if (a ~ /^ui\// && b ~ /^ui\//) return why_ui(a, b)
	return ""
}
# the strongly connected parts (of more than one node) of graph g, SUBSEP
# pairs over the nodes of nodes[], printed as circles with their edges
function circles(kind, g, nodes,    a, b, n, i, j, k, q, seen, head, tail,
		 r, m, list, done, s, t, d) {
	n = 0
	for (a in nodes) list[++n] = a
	for (i = 1; i <= n; i++) { # r[x, y]: y is reached from x
		delete seen
		head = 1
		tail = 0
		q[++tail] = list[i]
		seen[list[i]] = 1
		while (head <= tail) {
			a = q[head++]
			for (j = 1; j <= n; j++)
				if (!(list[j] in seen) && ((a, list[j]) in g)) {
					seen[list[j]] = 1
					q[++tail] = list[j]
				}
		}
		for (b in seen) r[list[i], b] = 1
	}
	for (i = 1; i <= n; i++) {
		if (list[i] in done) continue
		m = 0
		delete t
		t[++m] = list[i]
		for (j = 1; j <= n; j++)
			if (j != i && ((list[i], list[j]) in r) &&
			    ((list[j], list[i]) in r))
				t[++m] = list[j]
		if (m == 1) continue
		for (j = 2; j <= m; j++) { # sorted, so the line is the same
			s = t[j]
			for (k = j - 1; k >= 1 && t[k] > s; k--) t[k + 1] = t[k]
			t[k + 1] = s
		}
		s = ""
		d = ""
		for (j = 1; j <= m; j++) {
			done[t[j]] = 1
			s = s (j > 1 ? " " : "") (kind == "file" ? show(t[j]) : t[j])
			for (k = 1; k <= m; k++) {
				if (!((t[j], t[k]) in g)) continue
				d = d (d == "" ? "" : ", ")
				if (kind == "file")
					d = d show(t[j]) " -> " show(t[k]) " " \
					    first(called[t[j], t[k]])
				else
					d = d t[j] " -> " t[k]
			}
		}
		v("circle: " s " (" kind "s that use each other)", d)
	}
}
# The one reader (issue 19): no file is read outside base/textfile.c --
# a read found by its call (calls.awk's "read") or by its object's
# symbol (rsyms: the calls that only read; fopen and open, whose mode
# says, are the greps').  base/filewrite.c is the writer: it reads back
# only the file it is appending to, which it opened and locked itself.
function reader_ok(p) {
	return p == "src/base/textfile.c" || p == "src/base/filewrite.c"
}
function reader_sym(a, s,    rsyms) {
	rsyms = "^(read|pread|pread64|readv|preadv|preadv2|fread|" \
		"fread_unlocked|fgets|fgets_unlocked|fgetc|fgetc_unlocked|getc|" \
		"_IO_getc|getc_unlocked|getchar|getw|getline|getdelim|" \
		"__getdelim|fscanf|__isoc99_fscanf|__isoc23_fscanf|vfscanf|" \
		"__isoc99_vfscanf|scanf|__isoc99_scanf|__isoc23_scanf|mmap|" \
		"mmap64|__read_chk|__pread_chk|__pread64_chk|__fread_chk|" \
		"__fread_unlocked_chk|__fgets_chk|__fgets_unlocked_chk)$"
	if (s ~ rsyms && !reader_ok(a))
		v("read: " show(a) " calls " s " (reads a file itself, not " \
		  "through base/textfile.h)", "")
}
function reader_grep(f) {
	if (f[1] == "read" && !reader_ok(f[2]))
		v("read: " show(f[2]) ": " f[3] " (reads a file itself, not " \
		  "through base/textfile.h)", f[4])
}
function link(a, b) {
	if (layerof(a) != layerof(b) && layerof(a) != "" && layerof(b) != "")
		lg[layerof(a), layerof(b)] = 1
}
BEGIN {
	FS = "\t"
	block(layers, 0)
	block(uilayers, 1)
	curses = "^<(n?curses|ncursesw/|readline/|term\\.h|panel\\.h|form\\.h)"
	# what only the safe writer calls (a file made, renamed or cut)
	wsyms = "^(creat|creat64|rename|renameat|renameat2|mkstemp|mkstemp64|" \
		"mkostemp|mkostemp64|mkstemps|mkostemps|tmpfile|tmpfile64|" \
		"truncate|truncate64|ftruncate|ftruncate64)$"
	# every file is placed: its folder (or itself) in the order, a ui/
	# file in a layer of ui
	while ((getline p < files) > 0) {
		have[p] = 1
		if (layerof(p) == "") {
			d = dir(p)
			if (d ~ /^src\/./)
				v("place: " d " (a folder not in the layers of DESIGN.md)", "")
			else
				v("place: " p " (a file not in the layers of DESIGN.md)", "")
		} else if (p ~ /^ui\// && !(p in ufile))
			v("place: " p " (a file in no layer of ui)", "")
	}
	for (p in ufile) have[p] = 1 # generated ones too (keys_default.h)
	while ((getline l < incs) > 0) {
		split(l, f, "\t")
		a = f[1]
		inc = f[2]
		what = "include: " show(a) ": " inc
		if (inc == "config.h") continue
		if (inc ~ /^</) { # a system header: libpave (below ui) draws nothing
			if (rank[layerof(a)] < rank["ui"] && inc ~ curses)
				v(what " (libpave uses no curses or readline)", "")
			continue
		}
		if (a ~ /^src\/[^\/]+\// && inc !~ /\//) {
			v(what " (name the header with its folder)", "")
			continue
		}
		b = (a ~ /^ui\// && inc !~ /\//) ? "ui/" inc : norm("src/" inc)
		if (!(b in have)) {
			v(what " (no such header in src/ or ui/)", "")
			continue
		}
		if ((w = why(a, b, 1)) != "") v(what " (" w ")", "")
		link(a, b)
	}
	while ((getline l < syms) > 0) {
		split(l, f, "\t")
		if (f[2] == "D") {
			if (!(f[3] in def)) def[f[3]] = f[1]
		} else {
			nu++
			ua[nu] = f[1]
			us[nu] = f[3]
		}
	}
	for (i = 1; i <= nu; i++) {
		a = ua[i]
		s = us[i]
		reader_sym(a, s)
		la = layerof(a)
		if (la == "lang" && s ~ /^pv_cmds_/)
			v("topic: " show(a) " names " s " (the language names no topic)", "")
		if ((s == "pv_ws_put" || s == "pv_ws_delete") && la != "lang" &&
		    la != "shell")
			v("store: " show(a) " calls " s " (the interpreter stores and " \
			  "deletes)", "")
		if (s ~ wsyms && a != "src/base/filewrite.c")
			v("write: " show(a) " calls " s " (writes a file itself, " \
			  "not through base/filewrite.h)", "")
		if (!(s in def) || def[s] == a) continue
		b = def[s]
		if (!((a, b) in g)) {
			g[a, b] = 1
			node[a] = node[b] = 1
			called[a, b] = s
		} else if (length(called[a, b]) < 200)
			called[a, b] = called[a, b] " " s
		link(a, b)
	}
	for (k in g) {
		split(k, ab, SUBSEP)
		if ((w = why(ab[1], ab[2], 0)) != "")
			v("symbol: " show(ab[1]) " -> " show(ab[2]) " (" w ")", called[k])
	}
	circles("file", g, node)
	for (k in lg) {
		split(k, ab, SUBSEP)
		lnode[ab[1]] = lnode[ab[2]] = 1
	}
	circles("folder", lg, lnode)
	while ((getline l < exempt) > 0) {
		split(l, f, "\t")
		ex[f[1] "\t" f[2]] = 1
	}
	while ((getline l < greps) > 0) {
		split(l, f, "\t")
		reader_grep(f)
		if (f[1] == "key" && layerof(f[2]) != "lang" &&
		    !((f[2] "\t" f[3]) in ex))
			v("key: " show(f[2]) ": " f[3] " (reads a key itself, not " \
			  "from the pv_args)", f[4])
		if (f[1] == "name")
			v("name: " show(f[2]) ": " f[3] " (tests a command by its name)",
			  f[4])
		if (f[1] == "write" && f[2] != "src/base/filewrite.c")
			v("write: " show(f[2]) ": " f[3] " (writes a file itself, " \
			  "not through base/filewrite.h)", f[4])
	}
}

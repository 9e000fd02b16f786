# calls.awk - what the greps of tests/layering.sh look for in C sources,
# with the function each is in (a definition opens with "{" in column 0
# after its name's line; file scope is "(file scope)"):
#   key   a call of a lang/ key reader (pv_key_*, pv_stmt_key; not
#         pv_key_describe, which describes a table's key)
#   read  a file read by hand, not through base/textfile.h: fopen,
#         freopen or fdopen with a mode that reads ("r", "rb", ...), open
#         or openat with O_RDONLY (not O_DIRECTORY: a folder to sync),
#         and the calls that read a stream or a descriptor opened
#         elsewhere (fread, fgets, getc, getline, fscanf, read, pread,
#         mmap, ...; not a member's x->read()); looked for in each
#         statement whole, as reads() below
#   name  a command name tested: strcmp(...cmd..., "x"), the reverse, or
#         pv_cmd_find(..., "x")
#   write a file written by hand: fopen, freopen or fdopen with any mode
#         but a literal that only reads ("r", "rb", ...; so a mode in a
#         variable counts; not of the literal "/dev/null", which is no
#         file: readline's output thrown away), open or openat with
#         O_WRONLY, O_RDWR, O_CREAT, O_APPEND or O_TRUNC or without a
#         literal O_RDONLY, creat, rename, mkstemp and its kin,
#         truncate (not a member's x->open()); looked for in each
#         statement whole (a call over several lines too)
# Prints KIND TAB FILE TAB FUNCTION TAB WHAT, once per file and function.
function out(kind, what,    k) {
	k = kind "\t" FILENAME "\t" (fn == "" ? "(file scope)" : fn)
	if (!(k in seen)) { seen[k] = what; order[++n] = k }
	else if (index(" " seen[k] " ", " " what " ") == 0) seen[k] = seen[k] " " what
}
BEGIN {
	cmd = "([^;]*[^A-Za-z0-9_])?cmd(->name)?[ \t]*"
	cmd_lit = "cmp[ \t]*\\(" cmd ",[ \t]*\""         # strcmp(s->cmd, "x")
	lit_cmd = "cmp[ \t]*\\([ \t]*\"[^\"]*\"[ \t]*," cmd "\\)" # the reverse
	find_lit = "pv_cmd_find[ \t]*\\([^;]*,[ \t]*\""   # pv_cmd_find(g, "x")
	id0 = "(^|[^A-Za-z0-9_.>])"
	w_fopen = id0 "(fopen|fopen64|freopen|freopen64|fdopen)[ \t]*\\("
	w_rmode = "\"r[bcem]*\"[ \t]*[,)]"       # a mode that only reads
	w_null = id0 "fopen[ \t]*\\([ \t]*\"/dev/null\""
	w_open = id0 "(open|open64|openat|openat64)[ \t]*\\("
	w_oflag = "O_(WRONLY|RDWR|CREAT|APPEND|TRUNC)"
	w_call = id0 "(creat|creat64|rename|renameat|renameat2|mkstemp|" \
		 "mkstemp64|mkostemp|mkstemps|mkostemps|tmpfile|tmpfile64|" \
		 "truncate|truncate64|ftruncate|ftruncate64)[ \t]*\\("
}
FNR == 1 { fn = ""; cand = ""; incomment = 0; stmt = "" }
{
	line = $0
	# comments out (those over several lines too), strings kept
	if (incomment) { if (sub(/^.*\*\//, "", line)) incomment = 0; else next }
	gsub(/\/\*([^*]|\*+[^*\/])*\*+\//, "", line)
	if (sub(/\/\*.*$/, "", line)) incomment = 1
	sub(/\/\/.*$/, "", line)
	code = line
	gsub(/"([^"\\]|\\.)*"/, "\"\"", code)
}
/^[A-Za-z_]/ && code ~ /[A-Za-z_][A-Za-z0-9_]*[ \t]*\(/ && code !~ /;[ \t]*$/ {
	s = code
	sub(/\(.*/, "", s)
	sub(/[ \t]+$/, "", s)
	sub(/.*[^A-Za-z0-9_]/, "", s)
	if (s != "") cand = s
}
/^\{/ { fn = cand }
/^\}/ { fn = "" }
{
	s = code
	while (match(s, /pv_(key_[a-z_]+|stmt_key)[ \t]*\(/)) {
		m = substr(s, RSTART, RLENGTH)
		sub(/[ \t]*\($/, "", m)
		if (m != "pv_key_describe") out("key", m)
		s = substr(s, RSTART + RLENGTH)
	}
	if (line ~ cmd_lit || line ~ lit_cmd || line ~ find_lit) {
		w = line
		sub(/^[ \t]+/, "", w)
		out("name", w)
	}
	# a statement whole (strings kept, comments out) for the writers
	w = line
	sub(/^[ \t]+/, "", w)
	stmt = stmt (stmt == "" ? "" : " ") w
	if (line ~ /[;{}][ \t]*$/ || line ~ /^[ \t]*#/) {
		if ((stmt ~ w_fopen && stmt !~ w_rmode && stmt !~ w_null) ||
		    (stmt ~ w_open && (stmt ~ w_oflag || stmt !~ /O_RDONLY/)) ||
		    stmt ~ w_call)
			out("write", substr(stmt, 1, 120))
		stmt = ""
	}
}
END { for (i = 1; i <= n; i++) print order[i] "\t" seen[order[i]] }

# The readers (kind "read"): a statement is gathered whole, with its
# strings (rstmt: fopen's mode) and without them (rcode: the calls, not
# a message that says "read("), and looked at when it ends.
function reads(    id, r_fopen, r_open, r_call, w) {
	id = "(^|[^A-Za-z0-9_.>])"
	r_fopen = id "(fopen|fopen64|freopen|freopen64|fdopen)[ \t]*\\([^;]*" \
		  "\"r[bcemx]*\""
	r_open = id "(open|open64|openat|openat64)[ \t]*\\([^;]*O_RDONLY"
	r_call = id "(fread|fread_unlocked|fgets|fgets_unlocked|fgetc|" \
		 "fgetc_unlocked|getc|getc_unlocked|getchar|getw|getline|" \
		 "getdelim|fscanf|vfscanf|scanf|vscanf|read|pread|pread64|" \
		 "readv|preadv|preadv2|mmap|mmap64)[ \t]*\\("
	w = line
	sub(/^[ \t]+/, "", w)
	rstmt = rstmt (rstmt == "" ? "" : " ") w
	w = code
	sub(/^[ \t]+/, "", w)
	rcode = rcode (rcode == "" ? "" : " ") w
	if (line !~ /[;{}][ \t]*$/ && line !~ /^[ \t]*#/)
		return
	if (rstmt ~ r_fopen || (rcode ~ r_open && rcode !~ /O_DIRECTORY/) ||
	    rcode ~ r_call)
		out("read", substr(rstmt, 1, 120))
	rstmt = rcode = ""
}
FNR == 1 { rstmt = rcode = "" }
{ reads() }

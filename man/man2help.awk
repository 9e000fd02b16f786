# man2help.awk - the text of `help CMD`, from the man parts (man/*.man).
#
# Each command's section of the man page is the one source of its prose:
#
#   .SS NAME
#   .nf
#   .B the usage line
#   .fi
#   the help part: what `help NAME` prints after the usage and summary
#   .\" help ends
#   the rest of the man section (details, choices, references, examples)
#
# A section whose NAME is a word in lower case (a command; others, such as
# "Values and units", are the man page's own) must have the marker.  The
# help part is turned into plain text: the font macros (.B .I .BR .IR .IB
# .BI .RB .RI) lose their fonts and their arguments are joined as roff
# joins them, except that a bold span holding a blank is a piece of the
# command language and is quoted ('stats file=F'); .PP, .LP, .P, .IP and
# .TP start a paragraph; .RS and .RE are dropped; escapes become ASCII
# (\- -, \(ha ^, \(<= <=, \(*p pi, \(*Dx dx, \(is int, \(sr sqrt, ...).
# Anything else (.nf, .br, an unknown escape) is an error, so a help part
# cannot print roff.  Paragraphs are joined by "\n"; pv_help_cmd wraps each.
#
# Writes C (src/lang/helptext.c: {NAME, TEXT} pairs, see lang/helptext.h)
# to stdout, or with -v text=1 one line "NAME<tab>PARAGRAPH" a paragraph
# (for tests/docs/check-help.sh); errors go to stderr as FILE:LINE:
# message, and exit 1.  A section given twice (in one file or two) is an
# error too.

BEGIN {
	split("alpha a beta b gamma g delta d epsilon e zeta z eta y " \
	      "theta h iota i kappa k lambda l mu m nu n xi c omicron o " \
	      "pi p rho r sigma s tau t upsilon u phi f chi x psi q " \
	      "omega w", gr, " ")
	for (i = 1; i < 48; i += 2) {
		glyph["*" gr[i + 1]] = gr[i]
		up = toupper(substr(gr[i], 1, 1)) substr(gr[i], 2)
		glyph["*" toupper(gr[i + 1])] = up
	}
	glyph["ha"] = "^"; glyph["ti"] = "~"; glyph["aq"] = "'"
	glyph["dq"] = "\""; glyph["lq"] = "\""; glyph["rq"] = "\""
	glyph["oq"] = "'"; glyph["cq"] = "'"; glyph["ga"] = "`"
	glyph["em"] = "--"; glyph["en"] = "-"; glyph["hy"] = "-"
	glyph["mi"] = "-"; glyph["pl"] = "+"; glyph["eq"] = "="
	glyph["<="] = "<="; glyph[">="] = ">="; glyph["!="] = "!="
	glyph["+-"] = "+-"; glyph["mu"] = "x"; glyph["di"] = "/"
	glyph["ap"] = "~"; glyph["~~"] = "~"; glyph["~="] = "~="
	glyph["is"] = "int "; glyph["sr"] = "sqrt"; glyph["if"] = "inf"
	glyph["de"] = " deg"; glyph["bu"] = "*"; glyph["->"] = "->"
	glyph["<-"] = "<-"; glyph["sc"] = "section "; glyph["co"] = "(c)"
	glyph["pc"] = "."; glyph["ba"] = "|"; glyph["rs"] = "\\"
	glyph["sl"] = "/"; glyph["lB"] = "["; glyph["rB"] = "]"
	glyph["lC"] = "{"; glyph["rC"] = "}"; glyph["la"] = "<"
	glyph["ra"] = ">"; glyph["fm"] = "'"; glyph["sd"] = "\""
	glyph["pd"] = "d"; glyph["gr"] = "nabla"; glyph["pt"] = "~"
	glyph["es"] = "{}"; glyph["mo"] = " in "; glyph["tm"] = "(TM)"
	marker = ".\\\" help ends"
	nerr = 0
	n = 0
}

function fail(msg) {
	printf "%s:%d: %s\n", FILENAME, FNR, msg > "/dev/stderr"
	nerr++
}

# s with its escapes rendered as plain text
function plain(s,    out, c, name, i, len) {
	out = ""
	len = length(s)
	for (i = 1; i <= len; i++) {
		c = substr(s, i, 1)
		if (c != "\\") {
			out = out c
			continue
		}
		c = substr(s, ++i, 1)
		if (c == "-" || c == "." || c == "'")
			out = out c
		else if (c == "e" || c == "\\")
			out = out "\\"
		else if (c == "&" || c == "|" || c == "^" || c == ")")
			;
		else if (c == " " || c == "~" || c == "0")
			out = out " "
		else if (c == "\"")
			break
		else if (c == "f") {
			c = substr(s, ++i, 1)
			if (c == "(")
				i += 2
			else if (c == "[") {
				while (i < len && substr(s, i, 1) != "]")
					i++
			} else if (c !~ /[BIRP1-4]/)
				fail("unknown font \\f" c " in the help part")
		} else if (c == "(" || c == "[") {
			if (c == "(") {
				name = substr(s, i + 1, 2)
				i += 2
			} else {
				name = ""
				while (++i <= len && substr(s, i, 1) != "]")
					name = name substr(s, i, 1)
			}
			if (name == "*D" && substr(s, i + 1, 1) == "x")
				out = out "d"
			else if (name in glyph)
				out = out glyph[name]
			else
				fail("no plain text for \\(" name \
				     " in the help part")
		} else
			fail("escape \\" c " in the help part")
	}
	return out
}

# split a macro line's arguments as roff does into args[1..], return count
function margs(s,    k, c, a, q) {
	k = 0
	sub(/^\.[A-Za-z]+[ \t]*/, "", s)
	while (s != "") {
		sub(/^[ \t]+/, "", s)
		if (s == "")
			break
		a = ""
		if (substr(s, 1, 1) == "\"") {
			s = substr(s, 2)
			while (s != "") {
				c = substr(s, 1, 1)
				s = substr(s, 2)
				if (c == "\"") {
					if (substr(s, 1, 1) != "\"")
						break
					s = substr(s, 2)
				}
				a = a c
			}
		} else {
			q = match(s, /[ \t]/)
			a = q ? substr(s, 1, q - 1) : s
			s = q ? substr(s, q) : ""
		}
		args[++k] = a
	}
	return k
}

# a span in a font: bold with a blank is quoted command language
function span(text, font) {
	text = plain(text)
	if (font == "B" && text ~ / /)
		return "'" text "'"
	return text
}

function add(t) {
	if (t == "")
		return
	para = para == "" ? t : para " " t
}

function endpara() {
	gsub(/  +/, " ", para)
	sub(/^ /, "", para)
	sub(/ $/, "", para)
	if (para == "")
		return
	help = help == "" ? para : help "\n" para
	para = ""
}

function endsection() {
	if (cmd != "" && state != "done")
		fail("section '" cmd "' has no '" marker "' line" \
		     (state == "usage" ? " (nor its .nf/.B/.fi usage)" : ""))
	cmd = ""
	state = ""
}

# s as C string literals of at most 60 characters each, split at blanks
# (a "??" split between two literals is no trigraph)
function cstring(s,    out, len) {
	out = ""
	while (length(s) > 60) {
		len = 60
		while (len > 20 && substr(s, len, 1) != " ")
			len--
		if (substr(s, len, 1) != " ")
			len = 60
		out = out "\t \"" cesc(substr(s, 1, len)) "\"\n"
		s = substr(s, len + 1)
	}
	return out "\t \"" cesc(s) "\""
}

# s escaped for a C string literal (a loop: awks differ on "\\" in gsub)
function cesc(s,    out, c, i) {
	out = ""
	for (i = 1; i <= length(s); i++) {
		c = substr(s, i, 1)
		if (c == "\\" || c == "\"")
			out = out "\\" c
		else if (c == "\n")
			out = out "\\n"
		else if (c == "?" && substr(s, i + 1, 1) == "?")
			out = out "?\\"
		else
			out = out c
	}
	return out
}

FNR == 1 { endsection() }

/^\.SS / {
	endsection()
	name = substr($0, 5)
	if (name !~ /^[a-z][a-z0-9_]*$/)
		next
	if (name in where)
		fail("section '" name "' again (first at " where[name] ")")
	where[name] = FILENAME ":" FNR
	cmd = name
	state = "usage"
	help = para = ""
	next
}

/^\.S[Hh] / { endsection(); next }

cmd == "" { next }

state == "usage" {
	if ($0 == ".fi")
		state = "help"
	next
}

state == "done" { next }

$0 == marker {
	endpara()
	names[++n] = cmd
	text_of[cmd] = help
	state = "done"
	next
}

/^\.\\"/ || /^\.[ \t]*$/ { next }

/^\.(B|I)[ \t]/ {
	k = margs($0)
	t = ""
	for (i = 1; i <= k; i++)
		t = t (i > 1 ? " " : "") args[i]
	add(span(t, substr($0, 2, 1)))
	next
}

/^\.(BR|RB|IR|RI|BI|IB)[ \t]/ {
	k = margs($0)
	t = ""
	for (i = 1; i <= k; i++)
		t = t span(args[i], substr($0, 2 + (i + 1) % 2, 1))
	add(t)
	next
}

/^\.(PP|LP|P|TP|HP)[ \t]*$/ { endpara(); next }

/^\.IP/ {
	endpara()
	if (margs($0) > 0)
		add(plain(args[1]))
	next
}

/^\.(RS|RE)/ { next }

/^[.']/ { fail("'" $0 "' in the help part of '" cmd "'"); next }

{ add(plain($0)) }

END {
	endsection()
	if (nerr)
		exit 1
	if (text) {
		for (i = 1; i <= n; i++) {
			k = split(text_of[names[i]], paras, "\n")
			for (j = 1; j <= k; j++)
				print names[i] "\t" paras[j]
		}
		exit 0
	}
	print "/* helptext.c - the text `help CMD` prints after the usage"
	print " * line and the summary: the help part of each command's"
	print " * section of the man page, made by man/man2help.awk.  Do"
	print " * not edit: edit the man part (see lang/helptext.h). */"
	print "#include <stddef.h>"
	print ""
	print "#include \"lang/helptext.h\""
	print ""
	print "const pv_helptext pv_helptexts[] = {"
	for (i = 1; i <= n; i++)
		printf "\t{\"%s\",\n%s},\n", names[i],
		       cstring(text_of[names[i]])
	print "\t{NULL, NULL},"
	print "};"
}

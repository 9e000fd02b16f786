/* test_lex.c - the tokeniser (src/lang/lex.c). */
#include "../lib/ptest.h"

#include "lang/lex.h"

static pv_words *st;
static int nst;

static int lex(const char *line)
{
	pv_err e;
	pv_err_clear(&e);
	if (st)
		pv_lex_free(st, nst);
	st = NULL;
	nst = 0;
	return pv_lex(line, &st, &nst, &e) == PV_OK;
}

static void lex_fails(const char *line, int col, const char *frag)
{
	pv_words *s = NULL;
	int n = 0;
	pv_err e;
	pv_err_clear(&e);
	pt_ok(pv_lex(line, &s, &n, &e) == PV_ESYNTAX, "'%s' is a syntax error",
	      line);
	pt_ok(e.col == col, "'%s': column %d (got %d)", line, col, e.col);
	pt_has(e.msg, frag, "message");
}

int main(void)
{
	pt_ok(lex("load a.csv dx=0.1m"), "simple statement");
	pt_ok(nst == 1 && st[0].n == 3, "one statement of 3 words");
	pt_str(st[0].w[0].text, "load", "word 1");
	pt_str(st[0].w[2].key, "dx", "key");
	pt_str(st[0].w[2].text, "0.1m", "value");
	pt_ok(st[0].w[2].col == 12 && st[0].w[2].vcol == 15, "columns");

	pt_ok(lex("a; b c ;; d # e; f"), "; separates, # comments");
	pt_ok(nst == 3, "three statements (got %d)", nst);
	pt_str(st[2].w[0].text, "d", "comment ends the line");

	pt_ok(lex("echo \"a b; c\" title=\"x = y\""), "quoted strings");
	pt_str(st[0].w[1].text, "a b; c", "quotes keep spaces and ;");
	pt_ok(st[0].w[1].quoted, "quoted flag");
	pt_str(st[0].w[2].key, "title", "key before a quote");
	pt_str(st[0].w[2].text, "x = y", "quoted value");

	pt_ok(lex("echo \"say \\\"hi\\\" \\\\\""), "escapes");
	pt_str(st[0].w[1].text, "say \"hi\" \\", "escaped quote and backslash");

	pt_ok(lex("r output=sill(x=0, y=0.61).acc"), "parentheses group");
	pt_ok(st[0].n == 2, "one word inside parentheses");
	pt_str(st[0].w[1].key, "output", "key outside parentheses");
	pt_str(st[0].w[1].text, "sill(x=0, y=0.61).acc", "value with =");

	pt_ok(lex("P = load x"), "assignment");
	pt_str(st[0].w[1].text, "=", "lone =");
	pt_ok(st[0].w[1].key == NULL, "lone = is not a key");

	pt_ok(lex("x#y"), "# inside a word is not a comment");
	pt_str(st[0].w[0].text, "x#y", "word with #");

	pt_ok(lex("   # only a comment"), "comment line");
	pt_ok(nst == 0, "no statements");
	pt_ok(lex(""), "empty line");
	pt_ok(nst == 0, "no statements in an empty line");

	pt_ok(lex("f=0.5:30Hz:200"), "grid word");
	pt_str(st[0].w[0].text, "0.5:30Hz:200", "grid value");

	lex_fails("echo \"abc", 6, "unterminated string");
	lex_fails("r x=a(b", 6, "unmatched '('");
	lex_fails("r x=a)b", 6, "unmatched ')'");

	pt_ok(pv_is_ident("P_1") && !pv_is_ident("1P") && !pv_is_ident("a.b") &&
	      !pv_is_ident(""), "identifiers");
	pv_lex_free(st, nst);
	return pt_done();
}

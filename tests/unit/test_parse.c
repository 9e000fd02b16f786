/* test_parse.c - statements (src/lang/parse.c) and typed values (src/lang/args.c). */
#include "../lib/ptest.h"

#include "lang/args.h"
#include "lang/parse.h"

static pv_stmt *st;
static int nst;
static pv_err e;

static int parse(const char *line)
{
	pv_err_clear(&e);
	if (st)
		pv_stmts_free(st, nst);
	st = NULL;
	nst = 0;
	return pv_parse(line, &st, &nst, &e) == PV_OK;
}

static void fails(const char *line, int col, const char *frag)
{
	pt_ok(!parse(line), "'%s' fails", line);
	pt_ok(e.col == col, "'%s': column %d (got %d)", line, col, e.col);
	pt_has(e.msg, frag, "message");
}

int main(void)
{
	double a, b, v;
	pv_grid g;
	int given;
	long l;

	pt_ok(parse("S = psd P method=bt lags=100"), "assignment");
	pt_str(st[0].target, "S", "target");
	pt_str(st[0].cmd, "psd", "command");
	pt_ok(st[0].nargs == 1 && st[0].nkeys == 2, "1 argument, 2 keys");
	pt_str(st[0].args[0].text, "P", "argument");
	pt_str(pv_stmt_key(&st[0], "method", NULL), "bt", "key lookup");
	pt_ok(pv_stmt_key(&st[0], "window", NULL) == NULL, "absent key");
	pt_str(st[0].text, "S = psd P method=bt lags=100", "statement text");
	pt_str(st[0].rest, "P method=bt lags=100", "rest of the line");

	pt_ok(parse("P=load x.csv"), "assignment without spaces");
	pt_str(st[0].target, "P", "target");
	pt_str(st[0].cmd, "load", "command");
	pt_str(st[0].rest, "x.csv", "rest");

	pt_ok(parse("stats P; list"), "two statements");
	pt_ok(nst == 2 && st[0].target == NULL, "no target");
	pt_str(st[1].cmd, "list", "second command");

	pt_ok(parse("load a \\\n"), "trailing text");

	fails("1x = load f", 1, "not a valid name");
	fails("P =", 3, "expected a command");
	fails("dx=0.5", 1, "expected a command");
	fails("\"load\" x", 1, "expected a command");
	fails("psd P lags=1 lags=2", 14, "given twice");
	fails("P = 5", 5, "expected a command, found '5'");

	/* typed values of keys */
	pt_ok(parse("r V speed=48km/h f=0.5:30Hz:200 band=1:20Hz n=12 "
		    "m=fft x=2ft:3"), "keys");
	pt_ok(pv_key_double(&st[0], "speed", PV_Q_SPEED, 0, &v, &given, &e) ==
	      PV_OK && given, "speed read");
	pt_rel(v, 48 / 3.6, 1e-15, "speed in SI");
	pt_ok(pv_key_double(&st[0], "absent", PV_Q_SPEED, 7, &v, &given, &e) ==
	      PV_OK && !given && v == 7, "default when absent");
	pt_ok(pv_key_grid(&st[0], "f", PV_Q_FREQ, &g, &given, &e) == PV_OK &&
	      g.n == 200 && g.log, "log grid of frequencies");
	pt_rel(pv_grid_at(&g, 0), 0.5, 1e-15, "grid start (unit of the end)");
	pt_rel(pv_grid_at(&g, 199), 30, 1e-14, "grid end");
	pt_rel(pv_grid_at(&g, 1), 0.5 * pow(60, 1.0 / 199), 1e-14,
	       "log spacing");
	pt_ok(pv_key_range(&st[0], "band", PV_Q_FREQ, &a, &b, &given, &e) ==
	      PV_OK && a == 1 && b == 20, "range with a unit on one end");
	pt_ok(pv_key_range(&st[0], "x", PV_Q_LENGTH, &a, &b, &given, &e) ==
	      PV_OK, "range with a unit on the first end");
	pt_rel(a, 0.6096, 1e-15, "2ft");
	pt_rel(b, 0.9144, 1e-15, "3 (ft from the other end)");
	pt_ok(pv_key_long(&st[0], "n", 0, 1, 100, &l, &given, &e) == PV_OK &&
	      l == 12, "whole number");
	pt_ok(pv_key_long(&st[0], "n", 0, 1, 10, &l, &given, &e) == PV_EARG,
	      "whole number out of range");
	pt_has(e.msg, "from 1 to 10", "range in the message");
	{
		static const pv_keyword kw[] = {
			{"bt", 1}, {"fft", 2}, {"welch", 3}, {NULL, 0}};
		int c;
		pt_ok(pv_key_choice(&st[0], "m", kw, 0, &c, &given, &e) == PV_OK &&
		      c == 2, "keyword");
		pt_ok(parse("psd P method=wave"), "bad keyword parses");
		pt_ok(pv_key_choice(&st[0], "method", kw, 0, &c, &given, &e) ==
		      PV_EARG, "bad keyword fails");
		pt_has(e.msg, "method=wave: expected one of: bt, fft, welch",
		       "expected-one-of message");
		pt_ok(e.col == 14, "caret at the value (col %d)", e.col);
	}
	pt_ok(parse("r speed=48kmh"), "parse");
	pt_ok(pv_key_double(&st[0], "speed", PV_Q_SPEED, 0, &v, NULL, &e) ==
	      PV_EUNIT, "unknown unit");
	pt_has(e.msg, "speed=48kmh: unknown unit 'kmh'", "message names key");
	pt_has(e.msg, "speed units: m/s, km/h", "lists speed units");
	pt_ok(e.col == 9, "caret at the value");
	pt_ok(parse("r f=30:1Hz:10 g=1:2:x"), "parse");
	pt_ok(pv_key_grid(&st[0], "f", PV_Q_FREQ, &g, NULL, &e) == PV_EARG,
	      "decreasing grid fails");
	pt_ok(pv_key_grid(&st[0], "g", PV_Q_LENGTH, &g, NULL, &e) ==
	      PV_ESYNTAX, "bad count fails");
	pt_ok(parse("r f=0:10Hz:5"), "parse");
	pt_ok(pv_key_grid(&st[0], "f", PV_Q_FREQ, &g, NULL, &e) == PV_EARG,
	      "log grid from 0 fails");
	pt_has(e.msg, "spacing=lin", "suggests spacing=lin");
	pt_ok(parse("r f=0:10Hz:5 spacing=lin"), "parse");
	pt_ok(pv_key_grid(&st[0], "f", PV_Q_FREQ, &g, NULL, &e) == PV_OK &&
	      !g.log && pv_grid_at(&g, 1) == 2.5, "linear grid");
	pv_stmts_free(st, nst);
	return pt_done();
}

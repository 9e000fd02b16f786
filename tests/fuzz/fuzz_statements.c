/* fuzz_statements.c - libFuzzer harness: any bytes as a session text, run
 * through the whole interpreter.  make check replays its corpus
 * (tests/fuzz/corpus/statements and tests/sessions) through the plain
 * driver replay.c; make fuzz FUZZ_TIME=600 fuzzes it with libFuzzer, ASan
 * and UBSan (tests/fuzz/fuzz.am).  Run in a scratch folder: `save` may
 * write files. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "lang/interp.h"
#include "shell/session.h"

static void sink(void *u, const char *t, size_t n)
{
	(void)u;
	(void)t;
	(void)n;
}

static void rep(void *u, const pv_err *e, const char *l)
{
	(void)u;
	(void)e;
	(void)l;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	char *text = malloc(size + 1);
	pv_ctx *c = pv_ctx_new();
	pv_err e;
	if (!text || !c) {
		free(text);
		pv_ctx_free(c);
		return 0;
	}
	memcpy(text, data, size);
	text[size] = '\0';
	c->write = sink;
	c->report = rep;
	c->keep_going = 1;
	pv_err_clear(&e);
	pv_run_text(c, "fuzz", text, &e);
	pv_ctx_free(c);
	free(text);
	return 0;
}

/* fuzz_statements.c - libFuzzer harness: any bytes as a session text, run
 * through the whole interpreter.  Build and run by hand (not in make check):
 *   clang -g -O1 -fsanitize=fuzzer,address,undefined -D_POSIX_C_SOURCE=200809L \
 *     -Isrc -I. tests/fuzz/fuzz_statements.c $(ls src/[a-z]*.c | grep -v main) \
 *     -o fuzz_statements \
 *     $(pkg-config --libs fftw3 gsl) -lm
 *   ./fuzz_statements -max_total_time=60 CORPUS  # seed it with tests/sessions/*.pave
 * Run it in a scratch folder: `save` may write files. */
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

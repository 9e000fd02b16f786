/* fuzz_statements.c - libFuzzer harness: any bytes as a session text, run
 * through the whole interpreter.  make check replays its corpus
 * (tests/fuzz/corpus/statements and tests/sessions) through the plain
 * driver replay.c; make fuzz FUZZ_TIME=600 fuzzes it with libFuzzer, ASan
 * and UBSan (tests/fuzz/fuzz.am).  Run in a scratch folder: `save` may
 * write files. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "groups.h"
#include "lang/interp.h"
#include "shell/session.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	char *text = malloc(size + 1);
	pv_ctx *c = pv_ctx_new(pv_groups);
	pv_err e;
	if (!text || !c) {
		free(text);
		pv_ctx_free(c);
		return 0;
	}
	memcpy(text, data, size);
	text[size] = '\0';
	c->write = pv_write_discard;
	c->report = pv_report_discard;
	c->keep_going = 1;
	pv_err_clear(&e);
	pv_run_text(c, "fuzz", text, &e);
	pv_ctx_free(c);
	free(text);
	return 0;
}

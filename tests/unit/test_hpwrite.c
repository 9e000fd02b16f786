/* test_hpwrite.c - a high-pass over a source of rows written as CSV as it
 * goes (spectrum/hpwrite.h): the file holds the bytes pv_obj_csv writes of
 * the profile pv_highpass makes (x implicit from the first output's x),
 * for the direct sum and the FFT blocks, both end rules and several
 * chunk sizes; a record too short, chunks too short and an output that
 * cannot be opened are refused, and a failure leaves no file. */
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "base/buf.h"
#include "base/object.h"
#include "spectrum/filter.h"
#include "spectrum/hpwrite.h"
#include "tests/lib/ptest.h"

#define N 20000
#define X0 3.0
#define DX 0.05

static double left[N], right[N];

/* A source that is not arrays: r's pass is m's (arrays in chunks). */
typedef struct chunked {
	pv_rows r, m;
} chunked;

static pv_status chunked_pass(const pv_rows *r, size_t overlap,
			      pv_rows_fn fn, void *ctx, pv_err *e)
{
	const pv_rows *m = r->src;
	return m->pass(m, overlap, fn, ctx, e);
}

static void make_chunked(chunked *c, size_t chunk)
{
	static const char *const names[] = {"left", "right"};
	const double *tr[2] = {left, right};
	int t;
	pv_rows_mem(&c->m, tr, 2, names, N, X0, DX, chunk);
	c->r = c->m;
	for (t = 0; t < PV_ROWS_MAXTRACKS; t++)
		c->r.mem[t] = NULL;
	c->r.pass = chunked_pass;
	c->r.src = &c->m;
	c->r.label = "survey";
}

/* What save writes of the profile pv_highpass makes. */
static int expected(const double *b, size_t k, pv_ends ends, pv_buf *out)
{
	size_t nout = pv_highpass_len(N, k, ends);
	size_t lost = ends == PV_ENDS_DROP ? k : 0;
	pv_obj *o = pv_obj_new(PV_OBJ_PROFILE, nout);
	double *l, *r;
	pv_err e;
	int bad;
	if (!o || pv_obj_add_xcol(o, "x", "m", X0 + (double)lost * DX, DX) ||
	    !(l = pv_obj_add_col(o, "left", "m")) ||
	    !(r = pv_obj_add_col(o, "right", "m"))) {
		pv_obj_free(o);
		return -1;
	}
	bad = pv_highpass(b, k, left, N, ends, l, &e) ||
	      pv_highpass(b, k, right, N, ends, r, &e);
	if (!bad)
		pv_obj_csv(o, out);
	pv_obj_free(o);
	return bad ? -1 : 0;
}

static char *slurp(const char *path, size_t *n)
{
	FILE *f = fopen(path, "rb");
	char *s;
	long len;
	if (!f)
		return NULL;
	fseek(f, 0, SEEK_END);
	len = ftell(f);
	rewind(f);
	s = malloc((size_t)len + 1);
	*n = s ? fread(s, 1, (size_t)len, f) : 0;
	fclose(f);
	return s;
}

static void one(const char *dir, const double *b, size_t k, pv_ends ends,
		size_t chunk)
{
	char path[512];
	pv_hpwrite h;
	chunked c;
	pv_buf want;
	pv_err e;
	size_t n = 0;
	char *got;
	pv_status rc;
	snprintf(path, sizeof path, "%s/out.csv", dir);
	make_chunked(&c, chunk);
	pv_buf_init(&want);
	rc = pv_hpwrite_begin(&h, &c.r, b, k, ends, &e);
	if (rc == PV_OK)
		rc = pv_hpwrite_open(&h, path, NULL, &e);
	if (rc == PV_OK)
		rc = pv_hpwrite_run(&h, &e);
	pt_ok(rc == PV_OK && h.nout == pv_highpass_len(N, k, ends), "k %zu, "
	      "%s, chunks of %zu: written (%zu rows)", k,
	      ends == PV_ENDS_DROP ? "drop" : "reflect", chunk, h.nout);
	pv_hpwrite_release(&h);
	got = slurp(path, &n);
	rc = expected(b, k, ends, &want) == 0 ? PV_OK : PV_ENUM;
	pt_ok(rc == PV_OK && got && n == want.len &&
	      memcmp(got, want.s, n) == 0, "k %zu, %s, chunks of %zu: the "
	      "bytes save writes (%zu and %zu)", k,
	      ends == PV_ENDS_DROP ? "drop" : "reflect", chunk, n, want.len);
	free(got);
	pv_buf_release(&want);
	unlink(path);
}

static void refused(const char *dir, const double *b, size_t k)
{
	char path[512];
	pv_hpwrite h;
	chunked c;
	pv_err e;
	make_chunked(&c, pv_hpwrite_chunk(k) - 1);
	pt_ok(pv_hpwrite_begin(&h, &c.r, b, k, PV_ENDS_DROP, &e) == PV_EARG,
	      "chunks shorter than two blocks refused: %s", e.msg);
	pv_hpwrite_release(&h);
	make_chunked(&c, 1 << 16);
	c.r.n = c.m.n = 2 * k;
	pt_ok(pv_hpwrite_begin(&h, &c.r, b, k, PV_ENDS_DROP, &e) == PV_EARG,
	      "a record of 2k samples refused: %s", e.msg);
	pv_hpwrite_release(&h);
	make_chunked(&c, 1 << 16);
	snprintf(path, sizeof path, "%s/no/such/dir.csv", dir);
	pt_ok(pv_hpwrite_begin(&h, &c.r, b, k, PV_ENDS_DROP, &e) == PV_OK &&
	      pv_hpwrite_open(&h, path, NULL, &e) != PV_OK,
	      "an output that cannot "
	      "be opened: %s", e.msg);
	pv_hpwrite_release(&h);
	/* a pass that fails leaves the target as it was: none */
	snprintf(path, sizeof path, "%s/half.csv", dir);
	make_chunked(&c, 1 << 16);
	c.r.n = N + 1; /* one sample more than the arrays' pass gives */
	pt_ok(pv_hpwrite_begin(&h, &c.r, b, k, PV_ENDS_DROP, &e) == PV_OK &&
	      pv_hpwrite_open(&h, path, NULL, &e) == PV_OK &&
	      pv_hpwrite_run(&h, &e) != PV_OK, "rows short of the record: %s",
	      e.msg);
	pv_hpwrite_release(&h);
	pt_ok(access(path, F_OK) != 0, "and no file is left");
}

int main(void)
{
	char dir[] = "/tmp/pave-hpwrite.XXXXXX";
	double ma[101], martin[21];
	unsigned long s = 777;
	size_t i;
	pv_err e;
	for (i = 0; i < N; i++) { /* two random walks (an LCG) */
		s = (s * 1103515245 + 12345) % 2147483648UL;
		left[i] = (i ? left[i - 1] : 0) +
			  1e-3 * ((double)s / 2147483648.0 - 0.5);
		s = (s * 1103515245 + 12345) % 2147483648UL;
		right[i] = 0.5 * left[i] + (i ? 0.5 * right[i - 1] : 0) +
			   1e-3 * ((double)s / 2147483648.0 - 0.5);
	}
	if (!mkdtemp(dir))
		return 1;
	pv_ma_design(100, ma);            /* k 100: FFT blocks */
	pt_ok(pv_martin_design(0.1, 0.5, DX, 20, martin, NULL, &e) == PV_OK,
	      "Martin's weights, k 20 (the direct sum)");
	one(dir, martin, 20, PV_ENDS_DROP, pv_hpwrite_chunk(20));
	one(dir, martin, 20, PV_ENDS_REFLECT, 1000);
	one(dir, ma, 100, PV_ENDS_DROP, pv_hpwrite_chunk(100));
	one(dir, ma, 100, PV_ENDS_REFLECT, 50000);
	one(dir, ma, 100, PV_ENDS_DROP, 30001);
	refused(dir, ma, 100);
	rmdir(dir);
	return pt_done();
}

/* test_rows.c - the array source of rows (base/rows.h): every sample
 * handed over once in order (the overlap repeated at each chunk's start),
 * the first index and the last flag right, an error of the consumer ending
 * the pass, and an overlap that does not fit refused. */
#include "base/rows.h"
#include "tests/lib/ptest.h"

typedef struct {
	const double *z;
	size_t next, calls, overlap, bad;
	int lasts, fail_at;
} seen;

static pv_status take(void *ctx, const double *const *tr, size_t n,
		      size_t first, int last, pv_err *e)
{
	seen *s = ctx;
	size_t i;
	if (s->calls && first != s->next - s->overlap)
		s->bad++;
	for (i = 0; i < n; i++)
		if (tr[0][i] != s->z[first + i] || tr[1][i] != -s->z[first + i])
			s->bad++;
	s->next = first + n;
	s->calls++;
	s->lasts += last;
	if (s->fail_at && (int)s->calls == s->fail_at)
		return pv_err_set(e, PV_EARG, "stop");
	return PV_OK;
}

int main(void)
{
	double z[1000], m[1000];
	const double *tr[2] = {z, m};
	pv_rows r;
	pv_err e;
	seen s;
	size_t i;
	for (i = 0; i < 1000; i++) {
		z[i] = (double)i * 0.5;
		m[i] = -z[i];
	}
	pv_rows_mem(&r, tr, 2, NULL, 1000, 0, 0.1, 64);
	memset(&s, 0, sizeof s);
	s.z = z;
	s.overlap = 10;
	pt_ok(pv_rows_pass(&r, 10, take, &s, &e) == PV_OK, "a pass in chunks "
	      "of 64 with an overlap of 10");
	pt_ok(s.bad == 0 && s.next == 1000, "every sample in order, the "
	      "overlap repeated (%zu bad, ended at %zu)", s.bad, s.next);
	pt_ok(s.calls == 19 && s.lasts == 1, "19 chunks (1 + ceil(936/54)), "
	      "one last: %zu, %d", s.calls, s.lasts);
	pv_rows_mem(&r, tr, 2, NULL, 1000, 0, 0.1, 0);
	memset(&s, 0, sizeof s);
	s.z = z;
	pt_ok(pv_rows_pass(&r, 0, take, &s, &e) == PV_OK && s.calls == 1 &&
	      s.lasts == 1 && s.bad == 0, "chunk 0: all at once");
	pv_rows_mem(&r, tr, 2, NULL, 1000, 0, 0.1, 64);
	memset(&s, 0, sizeof s);
	s.z = z;
	s.fail_at = 3;
	pt_ok(pv_rows_pass(&r, 0, take, &s, &e) == PV_EARG && s.calls == 3,
	      "the consumer's error ends the pass: %s", e.msg);
	pt_ok(pv_rows_pass(&r, 64, take, &s, &e) == PV_EARG,
	      "an overlap of a whole chunk refused: %s", e.msg);
	return pt_done();
}

/* test_stream.c - the kernels fed in pieces give the bits of one call
 * (pv_iri_steps vs pv_iri_run, the moments' passes vs pv_moments_of, the
 * high-pass's pieces vs pv_highpass, direct and FFT, both end rules), and
 * pv_stream hands over exactly the loaded profile's samples, in order, with
 * each chunk's overlap repeated, and every pass reads the file the first
 * reading read. */
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "index/iri.h"
#include "profile/io_survey.h"
#include "profile/stats.h"
#include "profile/survey_stream.h"
#include "spectrum/filter.h"
#include "../lib/ptest.h"

#define N 6000

static unsigned long long lcg = 88172645463325252ULL;
static double urand(void)
{
	lcg = lcg * 6364136223846793005ULL + 1442695040888963407ULL;
	return (double)(lcg >> 11) / 9007199254740992.0;
}

static void iri_pieces(double dx, int mean)
{
	static double y[N], y2[N], r1[N], r2[N];
	double acc1[64] = {0}, acc2[64] = {0};
	size_t edges[65], nb = 0, m, first = 0, look, i;
	pv_iri_filter f;
	pv_iri_state st;
	pv_err e;
	double a = 0, b = 0;
	int ok;
	memset(&e, 0, sizeof e);
	for (i = 0; i < N; i++) {
		a += urand() - 0.5;
		b += urand() - 0.5;
		y[i] = 1e-3 * a + 100;
		y2[i] = 1e-3 * b;
	}
	pv_iri_filter_init(&f, &pv_golden_car, dx, PV_IRI_SPEED, -1, &e);
	m = pv_iri_nsteps(&f, N);
	for (i = 0; i <= m; i += 1 + (size_t)(urand() * 400))
		edges[nb++] = i;
	edges[nb] = m;
	pv_iri_run(&f, y, mean ? y2 : NULL, N, r1, edges, nb, acc1, &e);
	look = pv_iri_lookahead(&f);
	/* pieces of 1 .. 300 new samples after the overlap, as the stream */
	ok = pv_iri_start(&f, y, mean ? y2 : NULL, N, N, &st, &e) == PV_OK;
	while (ok) {
		size_t len = look + 1 + (size_t)(urand() * 300), end;
		int last = first + len >= N;
		if (last)
			len = N - first;
		end = last ? m : first + len - look;
		pv_iri_steps(&f, &st, y + first, mean ? y2 + first : NULL,
			     first, end, r2, edges, nb, acc2);
		if (last)
			break;
		first += len - look;
	}
	pt_ok(ok && memcmp(r1, r2, m * sizeof *r1) == 0,
	      "iri at dx %g%s: outputs piece by piece = one run, bit for bit",
	      dx, mean ? " (mean profile)" : "");
	pt_ok(memcmp(acc1, acc2, nb * sizeof *acc1) == 0,
	      "iri at dx %g: %zu segment sums bit for bit", dx, nb);
	r2[m / 2] += 1e-15;
	pt_ok(memcmp(r1, r2, m * sizeof *r1) != 0,
	      "the comparison sees a change of 1e-15");
}

static void moments_pieces(void)
{
	static double z[N];
	pv_moments m1, m2;
	pv_moments_acc a;
	size_t i, at;
	int pass;
	for (i = 0; i < N; i++)
		z[i] = 350 + 1e-3 * (urand() - 0.5);
	pv_moments_of(z, N, &m1);
	pv_moments_init(&a);
	for (pass = 1; pass <= 2; pass++)
		for (at = 0; at < N;) {
			size_t len = 1 + (size_t)(urand() * 500);
			if (at + len > N)
				len = N - at;
			if (pass == 1)
				pv_moments_pass1(&a, z + at, len);
			else
				pv_moments_pass2(&a, z + at, len);
			at += len;
		}
	pv_moments_finish(&a, &m2);
	pt_ok(memcmp(&m1, &m2, sizeof m1) == 0,
	      "moments piece by piece = pv_moments_of, bit for bit (std %.17g)",
	      m2.std);
}

typedef struct {
	const pv_obj *p;
	size_t next, overlap, calls;
	int bad;
} collect;

static pv_status take(void *ctx, const double *const *tr, size_t n,
		      size_t first, int last, pv_err *e)
{
	collect *c = ctx;
	size_t i;
	int t;
	(void)e;
	if (c->calls && first + c->overlap != c->next && !last)
		c->bad = 1;
	for (t = 0; t < 2; t++)
		for (i = 0; i < n; i++)
			if (memcmp(&tr[t][i], &pv_profile_track(c->p, t)->v[first + i],
				   sizeof(double)))
				c->bad = 1;
	c->next = first + n;
	c->calls++;
	return PV_OK;
}

static void stream_file(void)
{
	char path[] = "/tmp/pave-test-stream-XXXXXX";
	int fd = mkstemp(path);
	FILE *f = fdopen(fd, "w");
	pv_loadopts o;
	pv_obj *p = NULL;
	pv_stream st;
	collect c;
	pv_err e;
	pv_status rc;
	size_t i;
	memset(&o, 0, sizeof o);
	memset(&e, 0, sizeof e);
	fprintf(f, "# a comment\ndistance[ft],left[mm],right[mm]\n");
	for (i = 0; i < 5000; i++)
		fprintf(f, "%.10g,%.17g,%.6g\n", 0.1 * (double)i,
			1000 * (urand() - 0.5), urand());
	fclose(f);
	pt_ok(pv_load_text(path, &o, &p, &e) == PV_OK, "load %s", e.msg);
	pt_ok(pv_stream_open(&st, path, &o, 777, &e) == PV_OK, "stream %s",
	      e.msg);
	pt_ok(st.n == p->nrows && st.dx == pv_profile_dx(p) &&
	      st.x0 == pv_profile_x0(p) && st.ntracks == 2,
	      "the stream's grid is the profile's (n %zu, dx %.17g)", st.n,
	      st.dx);
	memset(&c, 0, sizeof c);
	c.p = p;
	c.overlap = 13;
	rc = pv_stream_pass(&st, 13, take, &c, &e);
	pt_ok(rc == PV_OK && !c.bad && c.next == st.n && c.calls > 6,
	      "a pass hands over the loaded samples bit for bit, chunks "
	      "overlapping by 13 (%zu chunks)", c.calls);
	pt_ok(pv_stream_pass(&st, 777, take, &c, &e) == PV_EARG,
	      "an overlap as long as the chunk is refused: %s", e.msg);
	pv_obj_free(p);
	unlink(path);
}

/* A survey of n rows of z, each value written as seed + row, so two
 * seeds give files of one size; 0 on success. */
static int write_z(const char *path, int n, int seed)
{
	FILE *f = fopen(path, "w");
	int i;
	if (!f)
		return -1;
	fprintf(f, "z\n");
	for (i = 0; i < n; i++)
		fprintf(f, "%d.%03d\n", seed, i % 1000);
	return fclose(f);
}

static pv_status sum_z(void *ctx, const double *const *tr, size_t n,
		       size_t first, int last, pv_err *e)
{
	double *sum = ctx;
	size_t i;
	(void)first, (void)last, (void)e;
	for (i = 0; i < n; i++)
		*sum += tr[0][i];
	return PV_OK;
}

/* The passes of one stream read one file (issue 19, item 5): a file
 * renamed over between two passes, one grown or one changed in place
 * with its size kept, is refused by name, not read as the second half
 * of a mixed result. */
static void stream_replaced(void)
{
	char dir[] = "/tmp/pave-test-replace-XXXXXX", path[64], other[64];
	pv_loadopts o;
	pv_stream st;
	pv_err e;
	double sum = 0;
	FILE *f;
	memset(&o, 0, sizeof o);
	memset(&e, 0, sizeof e);
	o.dx = 0.1;
	if (!mkdtemp(dir))
		return;
	snprintf(path, sizeof path, "%s/s.csv", dir);
	snprintf(other, sizeof other, "%s/new.csv", dir);
	pt_ok(write_z(path, 3000, 1) == 0 &&
	      pv_stream_open(&st, path, &o, 500, &e) == PV_OK &&
	      pv_stream_pass(&st, 0, sum_z, &sum, &e) == PV_OK,
	      "a stream over a 3000-row file and one pass (%s)", e.msg);
	/* another file of the same size and rows, renamed over it */
	pt_ok(write_z(other, 3000, 2) == 0 && rename(other, path) == 0 &&
	      pv_stream_pass(&st, 0, sum_z, &sum, &e) == PV_EIO &&
	      strstr(e.msg, path) && strstr(e.msg, "was replaced"),
	      "a file renamed over between two passes is refused: %s", e.msg);
	/* grown in place */
	pt_ok(pv_stream_open(&st, path, &o, 500, &e) == PV_OK &&
	      (f = fopen(path, "a")) != NULL && fprintf(f, "2.5\n") > 0 &&
	      fclose(f) == 0 &&
	      pv_stream_pass(&st, 0, sum_z, &sum, &e) == PV_EIO &&
	      strstr(e.msg, path) && strstr(e.msg, "grew"),
	      "a file grown between two passes is refused: %s", e.msg);
	/* one digit changed in place, the size kept (the modification
	 * time set apart: a file system's clock may not have ticked) */
	{
		struct timespec t[2] = {{0, UTIME_OMIT}, {1, 0}};
		int fd;
		pt_ok(pv_stream_open(&st, path, &o, 500, &e) == PV_OK &&
		      (fd = open(path, O_WRONLY)) >= 0 &&
		      pwrite(fd, "7", 1, 2) == 1 && futimens(fd, t) == 0 &&
		      close(fd) == 0 &&
		      pv_stream_pass(&st, 0, sum_z, &sum, &e) == PV_EIO &&
		      strstr(e.msg, path) && strstr(e.msg, "changed"),
		      "a file changed in place between two passes is refused: "
		      "%s", e.msg);
	}
	memset(&e, 0, sizeof e);
	pt_ok(pv_stream_open(&st, path, &o, 500, &e) == PV_OK &&
	      pv_stream_pass(&st, 0, sum_z, &sum, &e) == PV_OK &&
	      pv_stream_pass(&st, 0, sum_z, &sum, &e) == PV_OK,
	      "  and one left alone is read in every pass (%s)", e.msg);
	remove(path);
	rmdir(dir);
}

/* pv_highpass_feed over pieces of random lengths overlapping by span, as
 * pv_stream_pass hands them over, against one pv_highpass call. */
static void highpass_pieces(size_t k, pv_ends ends)
{
	enum { NH = 40000 };
	static double z[NH], ref[NH], got[NH], b[20001];
	pv_highpass_state st;
	pv_err e;
	size_t i, first = 0, m, have = 0, pieces = 0;
	int ok = 1;
	double w = 0;
	for (i = 0; i < NH; i++) {
		w += urand() - 0.5;
		z[i] = w;
	}
	pv_ma_design(k, b);
	ok &= pv_highpass(b, k, z, NH, ends, ref, &e) == PV_OK;
	ok &= pv_highpass_begin(&st, b, k, NH, ends, &e) == PV_OK;
	while (ok) {
		size_t len = st.span + 1 + (size_t)(urand() * 2.0 * st.span);
		int last = first + len >= NH;
		if (last)
			len = NH - first;
		ok &= pv_highpass_feed(&st, z + first, first, len, got + have,
				       &m, &e) == PV_OK;
		have += m;
		pieces++;
		if (last)
			break;
		first += len - st.span;
	}
	ok &= pv_highpass_end(&st, &e) == PV_OK;
	m = pv_highpass_len(NH, k, ends);
	pt_ok(ok && have == m && memcmp(ref, got, m * sizeof *ref) == 0,
	      "high-pass k=%zu %s in %zu pieces = one call, bit for bit (%s)",
	      k, ends == PV_ENDS_DROP ? "ends dropped" : "ends reflected",
	      pieces, st.P ? "FFT blocks" : "direct sums");
	/* pieces overlapping by one sample leave outputs unmade */
	pv_highpass_begin(&st, b, k, NH, ends, &e);
	for (first = 0, have = 0; first < NH; first += 2 * st.span - 1)
		pv_highpass_feed(&st, z + first, first, NH - first < 2 *
				 st.span ? NH - first : 2 * st.span,
				 got, &m, &e), have += m;
	pt_ok(have < pv_highpass_len(NH, k, ends) &&
	      pv_highpass_end(&st, &e) == PV_EARG,
	      "  pieces overlapping by one sample: refused (%s)", e.msg);
}

int main(void)
{
	highpass_pieces(20, PV_ENDS_DROP);
	highpass_pieces(20, PV_ENDS_REFLECT);
	highpass_pieces(300, PV_ENDS_DROP);
	highpass_pieces(300, PV_ENDS_REFLECT);
	highpass_pieces(1000, PV_ENDS_REFLECT);
	iri_pieces(0.025, 0);
	iri_pieces(0.03, 1);
	iri_pieces(0.3, 0);
	moments_pieces();
	stream_file();
	stream_replaced();
	return pt_done();
}

/* bench_load.c - make bench: reading and writing a long two-track CSV
 * survey (10^6 rows), each against its comparisons in the same run on the
 * same file: a plain fscanf loop and a plain fprintf("%.17g") loop over
 * the same values (the least a C program can do with stdio), and numpy's
 * loadtxt and pandas' read_csv when Debian's python3-numpy and
 * python3-pandas are installed (skipped, with a note, when not).  Each
 * figure is the median of 3 runs, in MB/s of the file's bytes.  Then the
 * 10^7-row two-track save (CSV and ERD) and load that issue 13 asks for
 * in under 3 s, and the check that what was saved loads back bit for
 * bit.  Files go to $TMPDIR (default /tmp) and are removed. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "bench.h"
#include "profile/io_survey.h"
#include "profile/profile.h"

#define REPS 3

static double mb(const char *path)
{
	struct stat st;
	return stat(path, &st) == 0 ? (double)st.st_size / 1e6 : 0;
}

static double median(double *t)
{
	pv_bench_sort(t, REPS);
	return t[REPS / 2];
}

static int fail(const pv_err *e)
{
	fprintf(stderr, "bench_load: %s\n", e->msg);
	return 1;
}

/* fscanf's plain loop over the file: the sum keeps it from being cut */
static double scanf_loop(const char *path, double *sum)
{
	double a, b, c, t0 = pv_bench_now();
	FILE *f = fopen(path, "r");
	if (!f || fscanf(f, "%*[^\n]\n") != 0)
		return -1;
	while (fscanf(f, "%lf,%lf,%lf", &a, &b, &c) == 3)
		*sum += a + b + c;
	fclose(f);
	return pv_bench_now() - t0;
}

static double printf_loop(const char *path, const pv_obj *p)
{
	double t0 = pv_bench_now();
	const double *l = pv_profile_track(p, 0)->v, *r =
		pv_profile_track(p, 1)->v;
	FILE *f = fopen(path, "w");
	size_t i;
	if (!f)
		return -1;
	fprintf(f, "x[m],left[m],right[m]\n");
	for (i = 0; i < p->nrows; i++)
		fprintf(f, "%.17g,%.17g,%.17g\n", p->cols[0].x0 + (double)i *
			p->cols[0].dx, l[i], r[i]);
	fclose(f);
	return pv_bench_now() - t0;
}

static int same_tracks(const pv_obj *p, const pv_obj *q)
{
	int t;
	if (p->nrows != q->nrows)
		return 0;
	for (t = 0; t < 2; t++)
		if (memcmp(pv_profile_track(p, t)->v, pv_profile_track(q, t)->v,
			   sizeof(double) * p->nrows) != 0)
			return 0;
	return 1;
}

/* numpy and pandas on the same file, or a note when they are missing */
static void python_side(const char *path, double size)
{
	char cmd[2048];
	const char *py = access("/usr/bin/python3", X_OK) == 0
			 ? "/usr/bin/python3" : "python3";
	snprintf(cmd, sizeof cmd,
		 "%s - <<'EOF'\n"
		 "import time, statistics\n"
		 "def best(f):\n"
		 "    t = []\n"
		 "    for i in range(%d):\n"
		 "        t0 = time.perf_counter(); f(); t.append(time.perf_counter() - t0)\n"
		 "    return statistics.median(t)\n"
		 "try:\n"
		 "    import numpy as np\n"
		 "except ImportError:\n"
		 "    print('numpy: not installed (apt-get install python3-numpy); no comparison')\n"
		 "    raise SystemExit(0)\n"
		 "t = best(lambda: np.loadtxt('%s', delimiter=',', skiprows=1))\n"
		 "print('numpy %%s np.loadtxt, same file, same run: %%.3f s (%%.0f MB/s)' %% (np.__version__, t, %.3f / t))\n"
		 "try:\n"
		 "    import pandas as pd\n"
		 "except ImportError:\n"
		 "    print('pandas: not installed (apt-get install python3-pandas); no comparison')\n"
		 "    raise SystemExit(0)\n"
		 "t = best(lambda: pd.read_csv('%s'))\n"
		 "print('pandas %%s read_csv (C engine), same file, same run: %%.3f s (%%.0f MB/s)' %% (pd.__version__, t, %.3f / t))\n"
		 "EOF",
		 py, REPS, path, size, path, size);
	fflush(stdout);
	if (system(cmd) != 0)
		printf("numpy/pandas: the comparison failed to run\n");
}

int main(void)
{
	const char *tmp = getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
	char path[512], out[600], outp[600], big[600], bigerd[600];
	int fd;
	FILE *f;
	const long n = 1000000, nbig = 10000000;
	long i;
	unsigned long long x = 1;
	double tl[REPS], ts[REPS], tf[REPS], tp[REPS], sum = 0, size, t0;
	double tcsv, terd, tlcsv, tlerd, ml, mf, ms, mp;
	pv_loadopts o = {0, NULL, NULL, 0};
	pv_obj *p = NULL, *q = NULL;
	pv_err e;
	int r, same;
	const char *names[2] = {"left", "right"};

	snprintf(path, sizeof path, "%s/pave-bench-load-XXXXXX", tmp);
	fd = mkstemp(path);
	f = fd >= 0 ? fdopen(fd, "w") : NULL;
	if (!f)
		return 1;
	fprintf(f, "x[m],left[mm],right[mm]\n");
	for (i = 0; i < n; i++) {
		x = x * 6364136223846793005ull + 1442695040888963407ull;
		fprintf(f, "%.2f,%.4f,%.4f\n", (double)i * 0.05,
			(double)(x >> 40) / 1e4 - 800, (double)(x >> 44) / 1e3 - 500);
	}
	fclose(f);
	size = mb(path);
	snprintf(out, sizeof out, "%s-pave.csv", path);
	snprintf(outp, sizeof outp, "%s-printf.csv", path);

	/* interleaved, so that a busy machine slows both alike */
	for (r = 0; r < REPS; r++) {
		pv_obj_free(p);
		p = NULL;
		t0 = pv_bench_now();
		if (pv_load_text(path, &o, &p, &e) != PV_OK)
			return fail(&e);
		tl[r] = pv_bench_now() - t0;
		tf[r] = scanf_loop(path, &sum);
		t0 = pv_bench_now();
		if (pv_save_csv(p, out, NULL, &e) != PV_OK)
			return fail(&e);
		ts[r] = pv_bench_now() - t0;
		tp[r] = printf_loop(outp, p);
	}
	ml = median(tl); /* medians first: median() sorts in place */
	mf = median(tf);
	ms = median(ts);
	mp = median(tp);
	printf("load: %ld-row two-track CSV (%.1f MB), median of %d: pave "
	       "%.3f s (%.0f MB/s); plain fscanf loop, same file, same run: "
	       "%.3f s (%.0f MB/s): pave %.1fx\n", n, size, REPS, ml,
	       size / ml, mf, size / mf, mf / ml);
	python_side(path, size);
	printf("save: the same profile as CSV, median of %d: pave (shortest "
	       "round-trip decimals) %.3f s (%.1f MB, %.0f MB/s); plain "
	       "fprintf %%.17g loop, same run: %.3f s (%.1f MB, %.0f MB/s)\n",
	       REPS, ms, mb(out), mb(out) / ms, mp, mb(outp), mb(outp) / mp);
	if (pv_load_text(out, &o, &q, &e) != PV_OK)
		return fail(&e);
	printf("save then load: the elevations %s bit for bit\n",
	       same_tracks(p, q) ? "come back" : "DO NOT come back");
	pv_obj_free(p);
	pv_obj_free(q);
	unlink(path);
	unlink(out);
	unlink(outp);

	/* 10^7 rows: the sizes issue 13 measures (5.2 s to load, 46 s and
	 * 38 s to save before) */
	p = pv_profile_new((size_t)nbig, 0, 0.025, 2, names);
	if (!p)
		return 1;
	for (i = 0; i < nbig; i++) {
		x = x * 6364136223846793005ull + 1442695040888963407ull;
		pv_profile_track_mut(p, 0)[i] = ((double)(x >> 40) / 1e4 - 800)
						* 1e-3;
		pv_profile_track_mut(p, 1)[i] = ((double)(x >> 44) / 1e3 - 500)
						* 1e-3;
	}
	snprintf(big, sizeof big, "%s-big.csv", path);
	snprintf(bigerd, sizeof bigerd, "%s-big.erd", path);
	t0 = pv_bench_now();
	if (pv_save_csv(p, big, NULL, &e) != PV_OK)
		return fail(&e);
	tcsv = pv_bench_now() - t0;
	t0 = pv_bench_now();
	if (pv_save_erd(p, bigerd, NULL, &e) != PV_OK)
		return fail(&e);
	terd = pv_bench_now() - t0;
	printf("save 10^7 rows, two tracks: CSV %.2f s (%.0f MB, %.0f MB/s), "
	       "ERD %.2f s (%.0f MB, %.0f MB/s)\n", tcsv, mb(big),
	       mb(big) / tcsv, terd, mb(bigerd), mb(bigerd) / terd);
	t0 = pv_bench_now();
	if (pv_load_text(big, &o, &q, &e) != PV_OK)
		return fail(&e);
	tlcsv = pv_bench_now() - t0;
	same = same_tracks(p, q);
	pv_obj_free(q);
	t0 = pv_bench_now();
	if (pv_load_erd(bigerd, &o, &q, &e) != PV_OK)
		return fail(&e);
	tlerd = pv_bench_now() - t0;
	printf("load 10^7 rows: CSV %.2f s (%.0f MB/s), bit for bit: %s; ERD "
	       "%.2f s (%.0f MB/s)\n", tlcsv, mb(big) / tlcsv, same ? "yes"
	       : "NO", tlerd, mb(bigerd) / tlerd);
	pv_obj_free(p);
	pv_obj_free(q);
	unlink(big);
	unlink(bigerd);
	return sum == 0.12345; /* keep the loop */
}

/* bench_load.c - make bench: reading and writing a long two-track CSV
 * survey (10^6 rows), each against its comparisons in the same run: a
 * plain fscanf loop and a plain fprintf("%.17g") loop over the same
 * values (the least a C program can do with stdio), and numpy's loadtxt
 * and savetxt when python3-numpy is installed.  Figures in MB/s of the
 * file's bytes. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "bench.h"
#include "profile/io_survey.h"
#include "profile/profile.h"

static double mb(const char *path)
{
	struct stat st;
	return stat(path, &st) == 0 ? (double)st.st_size / 1e6 : 0;
}

int main(void)
{
	char path[] = "/tmp/pave-bench-load-XXXXXX";
	char out[64], outp[64], cmd[512];
	int fd = mkstemp(path);
	FILE *f = fd >= 0 ? fdopen(fd, "w") : NULL;
	const long n = 1000000;
	long i;
	unsigned long long x = 1;
	double t0, t1, t2, t3, t4, a, b, c, sum = 0;
	pv_loadopts o = {0, NULL, NULL, 0};
	pv_obj *p = NULL, *q = NULL;
	pv_err e;
	int same = 1, t;

	if (!f)
		return 1;
	fprintf(f, "x[m],left[mm],right[mm]\n");
	for (i = 0; i < n; i++) {
		x = x * 6364136223846793005ull + 1442695040888963407ull;
		fprintf(f, "%.2f,%.4f,%.4f\n", (double)i * 0.05,
			(double)(x >> 40) / 1e4 - 800, (double)(x >> 44) / 1e3 - 500);
	}
	fclose(f);
	snprintf(out, sizeof out, "%s-pave.csv", path);
	snprintf(outp, sizeof outp, "%s-printf.csv", path);

	t0 = pv_bench_now();
	if (pv_load_text(path, &o, &p, &e) != PV_OK) {
		fprintf(stderr, "%s\n", e.msg);
		return 1;
	}
	t1 = pv_bench_now();
	f = fopen(path, "r");
	if (!f || fscanf(f, "%*[^\n]\n") != 0)
		return 1;
	while (fscanf(f, "%lf,%lf,%lf", &a, &b, &c) == 3)
		sum += a + b + c;
	fclose(f);
	t2 = pv_bench_now();
	if (pv_save_csv(p, out, &e) != PV_OK) {
		fprintf(stderr, "%s\n", e.msg);
		return 1;
	}
	t3 = pv_bench_now();
	f = fopen(outp, "w");
	if (!f)
		return 1;
	fprintf(f, "x[m],left[m],right[m]\n");
	for (i = 0; i < n; i++)
		fprintf(f, "%.17g,%.17g,%.17g\n", p->cols[0].x0 + (double)i *
			p->cols[0].dx, pv_profile_track(p, 0)->v[i],
			pv_profile_track(p, 1)->v[i]);
	fclose(f);
	t4 = pv_bench_now();

	printf("load: %ld-row two-track CSV (%.1f MB): pave %.3f s (%.0f MB/s); "
	       "plain fscanf loop, same file, same run: %.3f s (%.0f MB/s)\n",
	       n, mb(path), t1 - t0, mb(path) / (t1 - t0), t2 - t1,
	       mb(path) / (t2 - t1));
	printf("save: the same profile as CSV: pave (shortest round-trip "
	       "decimals) %.3f s (%.1f MB, %.0f MB/s); plain fprintf %%.17g "
	       "loop, same run: %.3f s (%.1f MB, %.0f MB/s)\n", t3 - t2,
	       mb(out), mb(out) / (t3 - t2), t4 - t3, mb(outp),
	       mb(outp) / (t4 - t3));
	if (pv_load_text(out, &o, &q, &e) != PV_OK) {
		fprintf(stderr, "%s\n", e.msg);
		return 1;
	}
	for (t = 0; t < 2; t++)
		same = same && memcmp(pv_profile_track(p, t)->v,
				      pv_profile_track(q, t)->v,
				      sizeof(double) * (size_t)n) == 0;
	printf("save then load: the elevations %s bit for bit\n",
	       same ? "come back" : "DO NOT come back");
	snprintf(cmd, sizeof cmd,
		 "python3 -c 'import time, numpy as np\n"
		 "t0 = time.perf_counter(); a = np.loadtxt(\"%s\", delimiter=\",\", skiprows=1)\n"
		 "t1 = time.perf_counter(); np.savetxt(\"%s-np.csv\", a, fmt=\"%%.17g\", delimiter=\",\")\n"
		 "t2 = time.perf_counter()\n"
		 "print(\"numpy, same files, same run: loadtxt %%.3f s, savetxt %%%%.17g %%.3f s\" %% (t1 - t0, t2 - t1))' 2>/dev/null"
		 " || echo 'numpy: not installed (apt-get install python3-numpy), no comparison'",
		 path, path);
	fflush(stdout);
	if (system(cmd) != 0)
		printf("numpy: comparison failed\n");
	snprintf(cmd, sizeof cmd, "%s-np.csv", path);
	unlink(cmd);
	pv_obj_free(p);
	pv_obj_free(q);
	unlink(path);
	unlink(out);
	unlink(outp);
	return sum == 0.12345; /* keep the loop */
}

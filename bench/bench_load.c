/* bench_load.c - make bench: reading a long two-track CSV survey (10^6
 * rows) with pave's reader, against a plain fscanf loop over the same file
 * in the same run (the least a C program can do with stdio). */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include <unistd.h>

#include "bench.h"
#include "profile/io_survey.h"

int main(void)
{
	char path[] = "/tmp/pave-bench-load-XXXXXX";
	int fd = mkstemp(path);
	FILE *f = fd >= 0 ? fdopen(fd, "w") : NULL;
	const long n = 1000000;
	long i;
	unsigned long long x = 1;
	double t0, t1, t2, a, b, c, sum = 0;
	pv_loadopts o = {0, NULL, NULL, 0};
	pv_obj *p = NULL;
	pv_err e;

	if (!f)
		return 1;
	fprintf(f, "x[m],left[mm],right[mm]\n");
	for (i = 0; i < n; i++) {
		x = x * 6364136223846793005ull + 1442695040888963407ull;
		fprintf(f, "%.2f,%.4f,%.4f\n", (double)i * 0.05,
			(double)(x >> 40) / 1e4 - 800, (double)(x >> 44) / 1e3 - 500);
	}
	fclose(f);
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
	printf("load: %ld-row two-track CSV: pave %.3f s (%.1f Mrows/s); "
	       "plain fscanf loop, same file, same run: %.3f s\n", n, t1 - t0,
	       (double)n / (t1 - t0) / 1e6, t2 - t1);
	pv_obj_free(p);
	unlink(path);
	return sum == 0.12345; /* keep the loop */
}

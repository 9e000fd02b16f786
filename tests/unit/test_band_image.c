/* test_band_image.c - the image export of a spectrum whose band has rows
 * a log axis cannot show (lower and upper <= 0, as the thesis' literal
 * Blackman-Tukey estimate gives on steep spectra, issue 9).  The band is
 * rendered to SVG and the path cairo wrote is read back: every closed
 * piece must start with its own move (before the fix, cairo joined each
 * piece to the previous one's start, a grey wedge across the image), and
 * no edge of the band may cross the rows it cannot show.  Skipped
 * without cairo. */
#define _DEFAULT_SOURCE /* mkstemps */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot/plot.h"
#include "../lib/ptest.h"

#define N 60

/* The band's path: the d="..." of the first path filled 30 % grey. */
static char *band_path(const char *svg)
{
	const char *p = strstr(svg, "fill:rgb(30%,30%,30%)"), *d, *q;
	char *out;
	if (!p)
		return NULL;
	while (p > svg && strncmp(p, "<path", 5) != 0)
		p--;
	d = strstr(p, " d=\"");
	if (!d)
		return NULL;
	d += 4;
	q = strchr(d, '"');
	if (!q)
		return NULL;
	out = malloc((size_t)(q - d) + 1);
	memcpy(out, d, (size_t)(q - d));
	out[q - d] = 0;
	return out;
}

int main(void)
{
	double n[N], lo[N], hi[N], y[N];
	pv_series s[2];
	pv_plot p;
	pv_err e;
	char path[] = "/tmp/pave-band-XXXXXX.svg", *svg, *d, *t;
	FILE *f;
	long len;
	int i, fd, closes = 0, crossing = 0, after_close = 0;
	double px = 0, start_x = 0, gap_lo = 1e300, gap_hi = -1e300;
	if (!pv_plot_image_available()) {
		printf("1..0 # SKIP no cairo\n");
		return 0;
	}
	for (i = 0; i < N; i++) {
		n[i] = 0.01 * (i + 1);
		y[i] = 1e-4 * (i + 1 < 20 || i >= 40 ? 1 : -1) / (i + 1.0);
		lo[i] = 0.5 * y[i];
		hi[i] = 2.0 * y[i];
	}
	memset(s, 0, sizeof s);
	memset(&p, 0, sizeof p);
	s[0].x = n; s[0].lo = lo; s[0].hi = hi; s[0].n = N; s[0].band = 1;
	s[1].x = n; s[1].y = y; s[1].n = N;
	p.x.scale = PV_SCALE_LOG;
	p.y.scale = PV_SCALE_LOG;
	p.s = s;
	p.ns = 2;
	fd = mkstemps(path, 4);
	if (fd < 0)
		return 1;
	pt_ok(pv_plot_image(&p, path, NULL, &e) == PV_OK, "the plot is exported");
	f = fopen(path, "r");
	fseek(f, 0, SEEK_END);
	len = ftell(f);
	rewind(f);
	svg = malloc((size_t)len + 1);
	svg[fread(svg, 1, (size_t)len, f)] = 0;
	fclose(f);
	if (!getenv("KEEP")) remove(path); else fprintf(stderr, "%s\n", path);
	d = band_path(svg);
	pt_ok(d != NULL, "the SVG has the band's grey path");
	if (!d)
		return pt_done();
	/* split the path into pieces, each with its x extent; an L right
	 * after a Z continues from the closed piece's start, so it opens a
	 * piece that starts there */
	{
		double pmin[8], pmax[8], first = 0;
		int np = 0, lz = 0, k, pts[8];
		for (t = strtok(d, " "); t; t = strtok(NULL, " ")) {
			int m = !strcmp(t, "M");
			char *a, *b;
			double x;
			if (!strcmp(t, "Z")) {
				after_close = 1;
				continue;
			}
			if (!m && strcmp(t, "L"))
				continue;
			a = strtok(NULL, " ");
			b = strtok(NULL, " ");
			if (!a || !b)
				break;
			x = atof(a);
			if ((m || after_close) && np < 8) {
				if (!m)
					lz++;
				/* cairo ends a closed path with a lone move:
				 * a piece of one point is dropped */
				if (np && pts[np - 1] < 2)
					np--;
				pmin[np] = pmax[np] = m ? x : first;
				pts[np] = 0;
				if (m)
					first = x;
				np++;
			}
			after_close = 0;
			if (np) {
				pts[np - 1]++;
				pmin[np - 1] = x < pmin[np - 1] ? x : pmin[np - 1];
				pmax[np - 1] = x > pmax[np - 1] ? x : pmax[np - 1];
			}
		}
		if (np && pts[np - 1] < 2)
			np--;
		pt_ok(np == 2, "two pieces of band (%d)", np);
		pt_ok(lz == 0, "each opened by its own move (%d joined to the "
		      "last piece's start)", lz);
		for (k = 1; k < np; k++)
			crossing += pmin[k] < pmax[k - 1];
		pt_ok(crossing == 0, "no piece reaches across the rows the log "
		      "axis cannot show (%d)", crossing);
		(void)closes;
		(void)px;
		(void)start_x;
		(void)gap_lo;
		(void)gap_hi;
	}
	free(d);
	free(svg);
	return pt_done();
}

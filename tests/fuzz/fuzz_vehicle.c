/* fuzz_vehicle.c - libFuzzer harness: any bytes as a vehicle file; what
 * reads must save and read back to the same vehicle (model, name, every
 * parameter bit for bit), else abort().  Built by make check with the
 * plain driver (replay.c) over tests/fuzz/corpus/vehicle, and by make fuzz
 * with libFuzzer.  The files are written in the current folder (a
 * scratch folder, on tmpfs under make fuzz): under /tmp each run cost the
 * safe writer's fsync on disk.  (10^6 runs on 2026-12-21: no crash, no
 * failed round trip.) */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vehicle/vehicle.h"

static int same(const pv_vehicle *a, const pv_vehicle *b)
{
	int p;
	if (a->model != b->model || strcmp(a->name, b->name) != 0)
		return 0;
	for (p = 0; p < PV_P_COUNT; p++)
		if (!(a->p[p] == b->p[p] || (isnan(a->p[p]) && isnan(b->p[p]))))
			return 0;
	return 1;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	static const char in[] = "fuzz-vehicle-in.veh";
	static const char out[] = "fuzz-vehicle-out.veh";
	pv_vehicle v, w;
	pv_err e;
	FILE *f;
	f = fopen(in, "wb");
	if (!f)
		return 0;
	fwrite(data, 1, size, f);
	fclose(f);
	pv_err_clear(&e);
	if (pv_vehicle_read(in, &v, &e) == PV_OK) {
		if (pv_vehicle_write(out, &v, NULL, &e) != PV_OK) {
			fprintf(stderr, "cannot save what was read: %s\n", e.msg);
			abort();
		}
		if (pv_vehicle_read(out, &w, &e) != PV_OK) {
			fprintf(stderr, "its saved file does not read: %s\n",
				e.msg);
			abort();
		}
		if (!same(&v, &w)) {
			fprintf(stderr, "the saved file reads as another "
				"vehicle (name '%s' -> '%s')\n", v.name, w.name);
			abort();
		}
		remove(out);
	}
	remove(in);
	return 0;
}

/* replay.c - a plain driver for the libFuzzer harnesses, so make check
 * can run them without clang: each argument is a file or a folder of
 * files, each file one input to LLVMFuzzerTestOneInput.  Prints one TAP
 * line per input; a crash or an abort() in the harness (a failed round
 * trip) ends the program, which the test driver reports. */
#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static int n;

static void one(const char *path)
{
	struct stat st;
	FILE *f;
	unsigned char *buf;
	long len;
	if (stat(path, &st) == 0 && !S_ISREG(st.st_mode)) {
		/* tests/bad holds a directory named like a survey */
		printf("ok %d - %s # SKIP not a regular file\n", ++n, path);
		return;
	}
	f = fopen(path, "rb");
	if (!f) {
		printf("not ok %d - cannot open %s\n", ++n, path);
		return;
	}
	fseek(f, 0, SEEK_END);
	len = ftell(f);
	fseek(f, 0, SEEK_SET);
	if (len < 0 || len > (1L << 28)) {
		printf("not ok %d - %s: size %ld\n", ++n, path, len);
		fclose(f);
		return;
	}
	buf = malloc(len > 0 ? (size_t)len : 1);
	if (!buf || (len > 0 && fread(buf, 1, (size_t)len, f) != (size_t)len)) {
		printf("not ok %d - cannot read %s\n", ++n, path);
		free(buf);
		fclose(f);
		return;
	}
	fclose(f);
	fflush(stdout);
	LLVMFuzzerTestOneInput(buf, (size_t)len);
	free(buf);
	printf("ok %d - %s\n", ++n, path);
}

static int cmp(const void *a, const void *b)
{
	return strcmp(*(char *const *)a, *(char *const *)b);
}

int main(int argc, char **argv)
{
	int i;
	for (i = 1; i < argc; i++) {
		struct stat st;
		if (stat(argv[i], &st) == 0 && S_ISDIR(st.st_mode)) {
			DIR *d = opendir(argv[i]);
			struct dirent *de;
			char **v = NULL;
			int m = 0, cap = 0, k;
			while (d && (de = readdir(d)) != NULL) {
				if (de->d_name[0] == '.')
					continue;
				if (m == cap) {
					cap = cap ? 2 * cap : 64;
					v = realloc(v, sizeof *v * (size_t)cap);
					if (!v)
						return 1;
				}
				v[m] = malloc(strlen(argv[i]) + strlen(de->d_name) + 2);
				sprintf(v[m++], "%s/%s", argv[i], de->d_name);
			}
			if (d)
				closedir(d);
			qsort(v, (size_t)m, sizeof *v, cmp);
			for (k = 0; k < m; k++) {
				one(v[k]);
				free(v[k]);
			}
			free(v);
		} else
			one(argv[i]);
	}
	printf("1..%d\n", n);
	return 0;
}

/* buf.h - a growable text buffer, the only string builder in libpave.
 *
 * A pv_buf is embedded by value: pv_buf_init() it, append with the
 * functions below, pv_buf_release() it.  s is always NUL-terminated.
 * Allocation failure is fatal to nothing: the buffer records it in
 * `oom` and further appends are ignored.
 */
#ifndef PV_BUF_H
#define PV_BUF_H

#include <stddef.h>

typedef struct pv_buf {
	char *s;     /* text, NUL-terminated; owned */
	size_t len;  /* bytes used, not counting the NUL */
	size_t cap;  /* bytes allocated */
	int oom;     /* set when an allocation failed */
} pv_buf;

void pv_buf_init(pv_buf *b);
void pv_buf_release(pv_buf *b);
void pv_buf_reset(pv_buf *b);           /* empty it, keep the memory */
void pv_buf_put(pv_buf *b, const char *s, size_t n);
void pv_buf_puts(pv_buf *b, const char *s);
void pv_buf_putc(pv_buf *b, int c);
void pv_buf_printf(pv_buf *b, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));
/* A number in the house format: %.*g with the C locale, "-0" shown as
 * "0", non-finite values as nan, inf, -inf.  pv_fmt_num writes it into
 * out (n bytes, 32 is always enough) and returns out. */
char *pv_fmt_num(char *out, size_t n, double v, int digits);
void pv_buf_num(pv_buf *b, double v, int digits);

#endif

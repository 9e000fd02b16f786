/* expm.h - the exponential of a general real square matrix by scaling
 * and squaring with the diagonal [6/6] Pade approximant (Moler and Van
 * Loan, "Nineteen dubious ways...", SIAM Review 45 (2003), method 3;
 * Golub and Van Loan, Matrix Computations, 3rd ed., algorithm 11.3.1):
 *     s = max(0, ceil(log2(||A||_inf / (1/2)))),  X = A/2^s,
 *     N = sum_k c_k X^k,  D = sum_k (-1)^k c_k X^k,  k = 0..6,
 *     c_0 = 1, c_k = c_{k-1} (q - k + 1)/(k (2q - k + 1)), q = 6,
 *     e^X ~ D^{-1} N (solved by LU, nothing inverted),  e^A = (e^X)^(2^s).
 * With ||X|| <= 1/2 the relative backward error of the approximant is
 * below 2^(3-2q) (q!)^2/((2q)! (2q+1)!) = 3.4e-16 (Golub and Van Loan
 * 11.3.1), about the unit round-off.  GSL has an exponential only for
 * symmetric or 2-D matrices, hence this file.
 *
 * Row-major n x n arrays.  Memory: the caller passes a workspace of
 * pv_expm_work(n) doubles; nothing is allocated.
 */
#ifndef PV_EXPM_H
#define PV_EXPM_H

#include <stddef.h>

#include "base/status.h"

/* Doubles of workspace pv_expm needs for an n x n matrix. */
size_t pv_expm_work(int n);

/* E = e^A (A, E: n x n row-major; E may not alias A).  PV_ENUM when the
 * denominator is singular (it cannot be for ||X|| <= 1/2 unless A holds
 * NaN or infinity). */
pv_status pv_expm(int n, const double *A, double *E, double *work,
		  pv_err *e);

#endif

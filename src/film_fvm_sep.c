/*
 * Direct solve of the linear (full-film) finite-volume problem by
 * separation of variables in z: the fast path for Gümbel without a supply
 * feature, and the start of the Reynolds iteration.
 *
 * The film thickness does not depend on z, so the z-faces of cell (i, j)
 * carry the coefficient h_i^3 da/dz of its own column and the discrete
 * operator is a Kronecker sum (film_fvm.h for the grid):
 *
 *     A = cx T (x) I  +  cz H (x) K,
 *
 * T the periodic circumferential stiffness (weights h^3 at the alpha faces),
 * H = diag(h_i^3), K the axial stiffness (second difference with the
 * half-cell Dirichlet faces at z = -L/2, +L/2, or the zero-flux mid-plane).
 * With K = Q Lambda Q^T (LAPACK dstev, once, at alloc) and a right-hand
 * side beta_i that does not depend on z (no supply patch),
 *
 *     p_ij = sum_k Q_jk s_k v_ik,   s_k = sum_j Q_jk,
 *     (cx T + lambda_k cz H) v_k = beta,
 *
 * one periodic tridiagonal SPD system per axial mode, solved by LAPACK band
 * Cholesky (dpbtrf/dpbtrs) after the interleaved ring ordering
 * 0, 1, na-1, 2, na-2, ... that turns the periodic tridiagonal matrix into
 * a band of half-width 2.  This is exact linear algebra on the same
 * discretization as the band solver (film_fvm_cav.c), not an approximation;
 * it costs O(na nzc) for the modal solves plus one na x nzc x nzc product
 * (BLAS dgemm).  Modes with s_k = 0 (antisymmetric in z) are skipped.
 * The factors are kept for the last eccentricity.
 */
#include <math.h>
#include <string.h>

#include <cblas.h>
#include <lapacke.h>

#include "film_fvm.h"

int cf_fvm_sep_init(fvm_state *s)
{
    const int m = s->nzc, na = s->na;
    double *d = s->lambda, *off = s->work;
    for (int j = 0; j < m; ++j) {
        d[j] = (j > 0) + (j < m - 1) + 2.0 * (j == 0) + 2.0 * (j == m - 1 && !s->half);
        if (j < m - 1)
            off[j] = -1.0;
    }
    int info = (int)LAPACKE_dstev(LAPACK_COL_MAJOR, 'V', m, d, off, s->q, m);
    if (info != 0)
        return info;
    /* The ring ordering of the periodic alpha direction. */
    s->ring[0] = 0;
    for (int k = 1; k < na; ++k)
        s->ring[k] = (k % 2) ? (k + 1) / 2 : na - k / 2;
    for (int k = 0; k < na; ++k)
        s->ring_pos[s->ring[k]] = k;
    /* Modal weights, in the column-major layout the product wants. */
    for (int k = 0; k < m; ++k) {
        double sum = 0.0;
        for (int j = 0; j < m; ++j)
            sum += s->q[j + m * k];
        s->qsum[k] = sum;
        for (int j = 0; j < m; ++j)
            s->mode_w[k + m * j] = sum * s->q[j + m * k];
    }
    s->sep_valid = 0;
    return 0;
}

/* Band of mode k in the ring ordering, lower storage, ldab = 3. */
static void mode_matrix(const fvm_state *s, double lambda, double *ab)
{
    const int na = s->na;
    memset(ab, 0, 3 * (size_t)na * sizeof *ab);
    for (int i = 0; i < na; ++i) {
        int iw = i == 0 ? na - 1 : i - 1, ie = i == na - 1 ? 0 : i + 1;
        int r = s->ring_pos[i];
        ab[3 * r] = s->cx * (s->he3[i] + s->he3[iw]) + lambda * s->cz * s->h3[i];
        /* the east coupling, stored in the column of the earlier position */
        int re = s->ring_pos[ie];
        int lo = r < re ? r : re, hi = r < re ? re : r;
        ab[(hi - lo) + 3 * lo] = -s->cx * s->he3[i];
    }
}

int cf_fvm_sep_solve(fvm_state *s, const double e[2])
{
    const int na = s->na, m = s->nzc;
    int refactor = !(s->sep_valid && s->sep_e[0] == e[0] && s->sep_e[1] == e[1]);
    s->sep_valid = 0;
    for (int k = 0; k < m; ++k) {
        double *v = s->mode_v + (size_t)na * k;
        /* An axial mode the constant right-hand side does not excite. */
        if (fabs(s->qsum[k]) < 1e-12) {
            memset(v, 0, (size_t)na * sizeof *v);
            continue;
        }
        double *ab = s->mode_ab + 3 * (size_t)na * k;
        if (refactor) {
            mode_matrix(s, s->lambda[k], ab);
            int info = (int)LAPACKE_dpbtrf_work(LAPACK_COL_MAJOR, 'L', na, 2, ab, 3);
            if (info != 0)
                return info;
        }
        for (int r = 0; r < na; ++r)
            s->work[r] = s->beta[s->ring[r]];
        int info = (int)LAPACKE_dpbtrs_work(LAPACK_COL_MAJOR, 'L', na, 2, 1, ab, 3,
                                            s->work, na);
        if (info != 0)
            return info;
        for (int i = 0; i < na; ++i)
            v[i] = s->work[s->ring_pos[i]];
    }
    s->sep_valid = 1;
    s->sep_e[0] = e[0];
    s->sep_e[1] = e[1];
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, na, m, m, 1.0, s->mode_v, na,
                s->mode_w, m, 0.0, s->p, na);
    return 0;
}

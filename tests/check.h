/*
 * Minimal assertions for crankfilm's tests: each failed check prints where
 * and what, the program goes on, and check_finish() turns the count into
 * the exit code, so one run shows every failure.
 */
#ifndef CRANKFILM_TEST_CHECK_H
#define CRANKFILM_TEST_CHECK_H

#include <math.h>
#include <stdio.h>
#include <string.h>

static int check_failures;
static int check_count;

#define CHECK(cond)                                                          \
    do {                                                                     \
        ++check_count;                                                       \
        if (!(cond)) {                                                       \
            ++check_failures;                                                \
            fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, \
                    #cond);                                                  \
        }                                                                    \
    } while (0)

/* |actual - expected| <= tol, reported with both values. */
#define CHECK_NEAR(actual, expected, tol)                                      \
    do {                                                                       \
        double check_a_ = (actual), check_e_ = (expected), check_t_ = (tol);   \
        ++check_count;                                                         \
        if (!(fabs(check_a_ - check_e_) <= check_t_)) {                        \
            ++check_failures;                                                  \
            fprintf(stderr,                                                    \
                    "%s:%d: CHECK_NEAR failed: %s = %.17g, expected %.17g "    \
                    "(tolerance %.3g, off by %.3g)\n",                         \
                    __FILE__, __LINE__, #actual, check_a_, check_e_, check_t_, \
                    fabs(check_a_ - check_e_));                                \
        }                                                                      \
    } while (0)

/* haystack contains needle. */
#define CHECK_CONTAINS(haystack, needle)                                     \
    do {                                                                     \
        const char *check_h_ = (haystack), *check_n_ = (needle);             \
        ++check_count;                                                       \
        if (!check_h_ || !strstr(check_h_, check_n_)) {                      \
            ++check_failures;                                                \
            fprintf(stderr, "%s:%d: CHECK_CONTAINS failed: \"%s\" not in \"%s\"\n", \
                    __FILE__, __LINE__, check_n_, check_h_ ? check_h_ : "(null)"); \
        }                                                                    \
    } while (0)

static inline int check_finish(const char *name)
{
    printf("%s: %d checks, %d failed\n", name, check_count, check_failures);
    return check_failures ? 1 : 0;
}

#endif

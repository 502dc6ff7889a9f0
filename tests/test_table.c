/*
 * Tables (table.h): exact interpolation of linear data, the periodic wrap
 * through the segment from the last row to the first row plus one period,
 * slopes (right-sided at rows), extrapolation of non-periodic tables, and
 * every validation error.
 */
#include <crankfilm/table.h>

#include <stdlib.h>

#include "check.h"

#define TWO_PI 6.28318530717958647692

static cf_table *make(size_t nrows, size_t ncols, const double *v, double period)
{
    cf_table *t = NULL;
    cf_error err;
    cf_status status = cf_table_create(nrows, ncols, v, period, &t, &err);
    CHECK(status == CF_OK);
    if (status != CF_OK)
        fprintf(stderr, "  %s\n", err.message);
    return t;
}

/* y1 = 3 x - 2 and y2 = -0.5 x + 7 on uneven abscissae: linear
 * interpolation must reproduce them to rounding everywhere. */
static void linear_data(void)
{
    const double xs[] = {-1.0, -0.25, 0.0, 0.4, 1.7, 2.0, 5.5};
    double v[7 * 3];
    size_t i;
    cf_table *t;
    for (i = 0; i < 7; ++i) {
        v[3 * i] = xs[i];
        v[3 * i + 1] = 3.0 * xs[i] - 2.0;
        v[3 * i + 2] = -0.5 * xs[i] + 7.0;
    }
    t = make(7, 3, v, 0.0);
    if (!t)
        return;
    CHECK(cf_table_rows(t) == 7);
    CHECK(cf_table_columns(t) == 3);
    CHECK(cf_table_period(t) == 0.0);
    CHECK(cf_table_first(t) == -1.0);
    CHECK(cf_table_last(t) == 5.5);
    CHECK(cf_table_value(t, 3, 0) == 0.4);
    CHECK(isnan(cf_table_value(t, 7, 0)));
    CHECK(isnan(cf_table_value(t, 0, 3)));
    for (i = 0; i <= 650; ++i) {
        double x = -1.0 + 0.01 * (double)i;
        CHECK_NEAR(cf_table_eval(t, 1, x), 3.0 * x - 2.0, 1e-13);
        CHECK_NEAR(cf_table_eval(t, 2, x), -0.5 * x + 7.0, 1e-13);
        CHECK_NEAR(cf_table_slope(t, 1, x), 3.0, 1e-12);
        CHECK_NEAR(cf_table_slope(t, 2, x), -0.5, 1e-12);
    }
    /* At the rows the value is the row's, bit for bit. */
    for (i = 0; i < 7; ++i) {
        CHECK(cf_table_eval(t, 1, xs[i]) == v[3 * i + 1]);
        CHECK(cf_table_eval(t, 2, xs[i]) == v[3 * i + 2]);
    }
    CHECK(cf_table_contains(t, -1.0));
    CHECK(cf_table_contains(t, 5.5));
    CHECK(!cf_table_contains(t, 5.5000001));
    CHECK(!cf_table_contains(t, -1.0000001));
    CHECK(!cf_table_contains(t, NAN));
    /* Outside: the end segments extend (table.h). */
    CHECK_NEAR(cf_table_eval(t, 1, 7.0), 19.0, 1e-12);
    CHECK_NEAR(cf_table_eval(t, 1, -3.0), -11.0, 1e-12);
    /* Column 0 and out-of-range columns are not values. */
    CHECK(isnan(cf_table_eval(t, 0, 1.0)));
    CHECK(isnan(cf_table_eval(t, 3, 1.0)));
    CHECK(isnan(cf_table_eval(t, 1, NAN)));
    cf_table_free(t);
}

/* Slopes of a kinked table: right-sided at the rows. */
static void slopes(void)
{
    const double v[] = {0.0, 0.0, 1.0, 2.0, 3.0, -4.0};
    cf_table *t = make(3, 2, v, 0.0);
    if (!t)
        return;
    CHECK_NEAR(cf_table_slope(t, 1, 0.5), 2.0, 0);
    CHECK_NEAR(cf_table_slope(t, 1, 1.0), -3.0, 0); /* right of the row */
    CHECK_NEAR(cf_table_slope(t, 1, 0.999999), 2.0, 0);
    CHECK_NEAR(cf_table_slope(t, 1, 3.0), -3.0, 0); /* last row: last segment */
    CHECK_NEAR(cf_table_eval(t, 1, 2.0), -1.0, 1e-15);
    cf_table_free(t);
}

/* A periodic table that does not repeat its first row: the wrap segment
 * runs from (x_last, y_last) to (x_first + P, y_first). */
static void periodic_wrap(void)
{
    /* Period 10: rows at 1, 4, 8; the wrap segment is [8, 11]. */
    const double v[] = {1.0, 10.0, 4.0, 40.0, 8.0, 20.0};
    cf_table *t = make(3, 2, v, 10.0);
    int k;
    if (!t)
        return;
    CHECK(cf_table_period(t) == 10.0);
    CHECK(cf_table_contains(t, 1e6));
    CHECK(cf_table_contains(t, -1e6));
    for (k = -3; k <= 3; ++k) {
        double shift = 10.0 * k;
        CHECK_NEAR(cf_table_eval(t, 1, 2.5 + shift), 25.0, 1e-12);
        CHECK_NEAR(cf_table_eval(t, 1, 8.0 + shift), 20.0, 1e-12);
        /* In the wrap segment: 20 + (10 - 20) (x - 8)/3. */
        CHECK_NEAR(cf_table_eval(t, 1, 9.5 + shift), 15.0, 1e-12);
        CHECK_NEAR(cf_table_eval(t, 1, 0.5 + shift), 20.0 - 10.0 * 2.5 / 3.0, 1e-12);
        CHECK_NEAR(cf_table_eval(t, 1, 1.0 + shift), 10.0, 1e-12);
        CHECK_NEAR(cf_table_slope(t, 1, 9.0 + shift), -10.0 / 3.0, 1e-12);
        CHECK_NEAR(cf_table_slope(t, 1, 0.2 + shift), -10.0 / 3.0, 1e-12);
        CHECK_NEAR(cf_table_slope(t, 1, 5.0 + shift), -5.0, 1e-12);
    }
    cf_table_free(t);
}

/* A table over exactly one period (last row repeats the first): a cosine
 * sampled at 0, 90, ..., 360 degrees, also as the degree conversion leaves
 * it (360 deg converted need not be 2 pi to the last bit). */
static void periodic_closed(void)
{
    double v[5 * 2];
    size_t i;
    cf_table *t;
    for (i = 0; i < 5; ++i) {
        v[2 * i] = (double)(90 * i) * 0.017453292519943295;
        v[2 * i + 1] = i % 2 ? 0.0 : (i % 4 ? -1.0 : 1.0);
    }
    t = make(5, 2, v, TWO_PI);
    if (!t)
        return;
    CHECK_NEAR(cf_table_eval(t, 1, TWO_PI), 1.0, 1e-12);
    CHECK_NEAR(cf_table_eval(t, 1, 3 * TWO_PI + 0.25 * TWO_PI / 4), 0.75, 1e-9);
    CHECK_NEAR(cf_table_eval(t, 1, -0.25 * TWO_PI / 4), 0.75, 1e-9);
    CHECK_NEAR(cf_table_eval(t, 1, 0.5 * TWO_PI), -1.0, 1e-12);
    CHECK_NEAR(cf_table_slope(t, 1, -1e-3), 1.0 / (TWO_PI / 4), 1e-9); /* last segment */
    CHECK_NEAR(cf_table_slope(t, 1, 1e-3), -1.0 / (TWO_PI / 4), 1e-9);
    cf_table_free(t);
}

static void expect_error(size_t nrows, size_t ncols, const double *v, double period, cf_status expected,
                         const char *needle)
{
    cf_table *t = (cf_table *)&t; /* must be reset to NULL */
    cf_error err;
    cf_status status = cf_table_create(nrows, ncols, v, period, &t, &err);
    CHECK(status == expected);
    CHECK(t == NULL);
    CHECK_CONTAINS(err.message, needle);
}

static void errors(void)
{
    const double one_row[] = {0.0, 1.0};
    const double one_col[] = {0.0, 1.0, 2.0};
    const double flat[] = {0.0, 1.0, 1.0, 2.0, 1.0, 3.0};
    const double back[] = {0.0, 1.0, 2.0, 2.0, 1.0, 3.0};
    const double nan_value[] = {0.0, 1.0, 1.0, NAN};
    const double inf_x[] = {0.0, 1.0, INFINITY, 2.0};
    const double too_long[] = {0.0, 1.0, 7.0, 2.0};
    const double open_period[] = {0.0, 1.0, TWO_PI, 2.0};
    CHECK(cf_table_create(2, 2, one_row, 0.0, NULL, NULL) == CF_ERR_INVALID);
    expect_error(1, 2, one_row, 0.0, CF_ERR_TABLE, "at least two rows");
    expect_error(3, 1, one_col, 0.0, CF_ERR_TABLE, "at least two columns");
    expect_error(3, 2, flat, 0.0, CF_ERR_TABLE, "row 3");
    expect_error(3, 2, flat, 0.0, CF_ERR_TABLE, "increase strictly");
    expect_error(3, 2, back, 0.0, CF_ERR_TABLE, "row 3");
    expect_error(2, 2, nan_value, 0.0, CF_ERR_TABLE, "row 2, column 2");
    expect_error(2, 2, inf_x, 0.0, CF_ERR_TABLE, "not finite");
    expect_error(2, 2, too_long, TWO_PI, CF_ERR_TABLE, "more than the period");
    expect_error(2, 2, open_period, TWO_PI, CF_ERR_TABLE, "repeat the first");
    expect_error(2, 2, open_period, -1.0, CF_ERR_INVALID, "period");
    expect_error(2, 2, open_period, NAN, CF_ERR_INVALID, "period");
    expect_error(2, 2, NULL, 0.0, CF_ERR_INVALID, "NULL");
    /* NULL tables answer, but with nothing. */
    CHECK(cf_table_rows(NULL) == 0);
    CHECK(isnan(cf_table_eval(NULL, 1, 0.0)));
    CHECK(!cf_table_contains(NULL, 0.0));
    cf_table_free(NULL);
}

/* Many rows: the binary search finds the right segment everywhere. */
static void many_rows(void)
{
    enum { N = 1001 };
    double *v = malloc(2 * N * sizeof *v);
    size_t i;
    cf_table *t;
    CHECK(v != NULL);
    if (!v)
        return;
    for (i = 0; i < N; ++i) {
        double x = (double)i * (double)i * 1e-3; /* uneven spacing */
        v[2 * i] = x;
        v[2 * i + 1] = x * x;
    }
    t = make(N, 2, v, 0.0);
    if (t) {
        for (i = 0; i + 1 < N; i += 7) {
            double x0 = v[2 * i], x1 = v[2 * i + 2], xm = 0.5 * (x0 + x1);
            CHECK_NEAR(cf_table_eval(t, 1, xm), 0.5 * (x0 * x0 + x1 * x1), 1e-9 * x1 * x1 + 1e-15);
            CHECK_NEAR(cf_table_slope(t, 1, xm), x0 + x1, 1e-9 * (x0 + x1));
        }
        cf_table_free(t);
    }
    free(v);
}

int main(void)
{
    linear_data();
    slopes();
    periodic_wrap();
    periodic_closed();
    errors();
    many_rows();
    return check_finish("test_table");
}

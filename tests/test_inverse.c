/*
 * Inverse and forward dynamics agree (MODEL.md §2): the drive torque that
 * the inverse dynamics computes for a prescribed crank speed, fed back as a
 * torque-driven run, reproduces the prescribed speed to integration
 * tolerance.  Also checks the prescribed motion itself (theta is the
 * integral of the speed table).
 */
#include <crankfilm/ideal.h>

#include <stdlib.h>

#include "check.h"

/* The prescribed model computes the torque the forward run is driven by. */
static double inverse_torque(double t, double theta, double omega, void *user)
{
    (void)theta;   /* the torque is a function of time alone */
    (void)omega;
    const cf_ideal *prescribed = user;
    double theta_p, omega_p, alpha_p;
    cf_ideal_sample s;
    if (cf_ideal_prescribed(prescribed, t, &theta_p, &omega_p, &alpha_p, NULL) != CF_OK ||
        cf_ideal_evaluate(prescribed, t, theta_p, omega_p, &s, NULL) != CF_OK)
        return NAN;
    return s.drive_torque;
}

typedef struct {
    const cf_ideal *prescribed;
    double worst_speed;        /* max |omega - omega_p| / omega_p */
    double worst_angle;        /* max |theta - theta_p| */
    double torque_range[2];
    long samples;
} compare;

static int compare_sample(const cf_ideal_sample *s, void *user)
{
    compare *c = user;
    double theta_p, omega_p, alpha_p;
    if (cf_ideal_prescribed(c->prescribed, s->t, &theta_p, &omega_p, &alpha_p, NULL) != CF_OK)
        return 1;
    double ds = fabs(s->kin.omega - omega_p) / omega_p;
    double da = fabs(s->kin.theta - theta_p);
    if (ds > c->worst_speed)
        c->worst_speed = ds;
    if (da > c->worst_angle)
        c->worst_angle = da;
    if (s->drive_torque < c->torque_range[0])
        c->torque_range[0] = s->drive_torque;
    if (s->drive_torque > c->torque_range[1])
        c->torque_range[1] = s->drive_torque;
    ++c->samples;
    return 0;
}

int main(void)
{
    cf_mechanism m;
    cf_mechanism_case_a(&m);
    m.offset = 0.01;
    m.crank_damping = 1e-3;

    /* A speed that rises, dips and rises again: 300 -> 500 -> 420 -> 520 rad/s. */
    const double rows[] = {-0.01, 300.0, 0.02, 500.0, 0.05, 420.0, 0.09, 520.0, 0.3, 520.0};
    cf_table *table;
    cf_error err;
    CHECK(cf_table_create(5, 2, rows, 0.0, &table, &err) == CF_OK);
    cf_drive prescribed_drive = {.type = CF_DRIVE_SPEED_TABLE, .speed_table = table,
                                 .initial_angle = 0.2};
    cf_load load = {.type = CF_LOAD_CONSTANT, .force = -25.0};
    cf_ideal *prescribed;
    CHECK(cf_ideal_create(&m, &prescribed_drive, &load, &prescribed, &err) == CF_OK);

    /* theta(t) is the exact integral of the piecewise-linear speed. */
    double theta, omega, alpha;
    CHECK(cf_ideal_prescribed(prescribed, 0.05, &theta, &omega, &alpha, &err) == CF_OK);
    const double omega_at_0 = 300.0 + 200.0 / 3.0;   /* on the first segment */
    double expected = 0.2 + 0.5 * (omega_at_0 + 500.0) * 0.02 + 0.5 * (500.0 + 420.0) * 0.03;
    CHECK_NEAR(theta, expected, 1e-12);
    CHECK_NEAR(omega, 420.0, 1e-12);
    CHECK(cf_ideal_prescribed(prescribed, 0.03, &theta, &omega, &alpha, &err) == CF_OK);
    CHECK_NEAR(alpha, -80.0 / 0.03, 1e-9);

    cf_drive forward_drive = {.type = CF_DRIVE_CALLBACK, .torque_fn = inverse_torque,
                              .torque_user = prescribed, .initial_speed = omega_at_0,
                              .initial_angle = 0.2};
    cf_ideal *forward;
    CHECK(cf_ideal_create(&m, &forward_drive, &load, &forward, &err) == CF_OK);

    cf_run_options o;
    cf_run_options_default(&o);
    o.end_type = CF_END_TIME;
    o.end_time = 0.12;
    o.grid_type = CF_GRID_TIME;
    o.grid_step = 1e-4;
    o.rtol = 1e-10;
    o.atol = 1e-10;
    compare c = {.prescribed = prescribed, .torque_range = {INFINITY, -INFINITY}};
    cf_status status = cf_ideal_run(forward, &o, compare_sample, &c, NULL, NULL, NULL, NULL, &err);
    if (status != CF_OK)
        fprintf(stderr, "%s\n", err.message);
    CHECK(status == CF_OK);
    CHECK(c.samples == 1201);
    printf("forward run driven by the inverse torque (%.3g..%.3g N m): "
           "max speed error %.3g relative, max angle error %.3g rad\n",
           c.torque_range[0], c.torque_range[1], c.worst_speed, c.worst_angle);
    CHECK(c.torque_range[1] - c.torque_range[0] > 1.0);   /* a real torque swing */
    CHECK(c.worst_speed <= 1e-7);
    CHECK(c.worst_angle <= 1e-7);

    /* The prescribed run itself ends where the table says after a number of
     * revolutions, and reports a table that runs out. */
    cf_run_options_default(&o);
    o.revolutions = 2;
    cf_run_end end;
    CHECK(cf_ideal_run(prescribed, &o, NULL, NULL, NULL, NULL, NULL, &end, &err) == CF_OK);
    CHECK_NEAR(end.revolutions, 2.0, 1e-12);
    o.revolutions = 1000;
    status = cf_ideal_run(prescribed, &o, NULL, NULL, NULL, NULL, NULL, &end, &err);
    CHECK(status == CF_ERR_TABLE);
    CHECK_CONTAINS(err.message, "speed table ends");
    CHECK_NEAR(end.t, 0.3, 1e-9);

    cf_ideal_free(forward);
    cf_ideal_free(prescribed);
    cf_table_free(table);
    return check_finish("test_inverse");
}

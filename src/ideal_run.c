/*
 * Time integration of the ideal slider–crank with CVODES (ideal.h).
 *
 * State: y = (theta, omega) for a free crank, y = (theta) for a prescribed
 * one (theta' = omega(t)), so one driver serves both.  The work of the
 * drive, the damping and the slider load are CVODES quadratures, included
 * in the error test, so the energy balance closes to the tolerance.
 *
 * The driver steps CVODE one internal step at a time and places output
 * samples on the grid by interpolating CVODE's own polynomial (CVodeGetDky),
 * so the output grid never constrains the step size.  A crank-angle grid
 * point is found by solving theta(t) = theta_k on that polynomial.  The end
 * of a run after some revolutions is a root of theta - theta_end located by
 * CVODE, and a crank that stops turning where the run needs it to turn is a
 * root of omega.
 */
#include "crankfilm/ideal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

enum { QUAD_DRIVE, QUAD_DAMPING, QUAD_LOAD, QUAD_COUNT };
enum { ROOT_END, ROOT_STOPPED };

typedef struct {
    cf_ideal *model;
    const cf_run_options *options;
    int prescribed;
    double theta0, theta_end;
    int root_of_end;          /* index of the end root, or -1 */
    int root_of_stop;         /* index of the omega root, or -1 */
    char cvode_message[512];
} run_context;

static double wall_clock(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void capture_cvode_error(int error_code, const char *module,
                                const char *function, char *msg, void *user)
{
    run_context *run = user;
    snprintf(run->cvode_message, sizeof run->cvode_message, "%s (%s, code %d)",
             msg, function, error_code);
}

/* State and speed at (t, y): omega is the prescribed one for a prescribed
 * drive.  Returns 0, or 1 (recoverable: CVODE retries a smaller step) when
 * the state is not finite or outside the mechanism's range. */
static int state_at(const run_context *run, double t, const double *y,
                    double *theta, double *omega)
{
    *theta = y[0];
    if (run->prescribed) {
        double theta_p, alpha;
        if (cf_ideal_prescribed(run->model, t, &theta_p, omega, &alpha, NULL) != CF_OK)
            return 1;
    } else {
        *omega = y[1];
    }
    return (isfinite(*theta) && isfinite(*omega)) ? 0 : 1;
}

static int rhs(double t, N_Vector yv, N_Vector ydotv, void *user)
{
    run_context *run = user;
    double *y = N_VGetArrayPointer(yv), *ydot = N_VGetArrayPointer(ydotv);
    double theta, omega;
    if (state_at(run, t, y, &theta, &omega))
        return 1;
    ydot[0] = omega;
    if (!run->prescribed) {
        cf_ideal_sample s;
        if (cf_ideal_evaluate(run->model, t, theta, omega, &s, NULL) != CF_OK)
            return 1;
        ydot[1] = s.kin.alpha;
        if (!isfinite(ydot[1]))
            return 1;
    }
    return 0;
}

static int quadrature_rhs(double t, N_Vector yv, N_Vector qdotv, void *user)
{
    run_context *run = user;
    double *y = N_VGetArrayPointer(yv), *qdot = N_VGetArrayPointer(qdotv);
    double theta, omega;
    if (state_at(run, t, y, &theta, &omega))
        return 1;
    cf_ideal_sample s;
    if (cf_ideal_evaluate(run->model, t, theta, omega, &s, NULL) != CF_OK)
        return 1;
    double damping = cf_ideal_mechanism(run->model)->crank_damping;
    qdot[QUAD_DRIVE] = s.drive_torque * omega;
    qdot[QUAD_DAMPING] = damping * omega * omega;
    qdot[QUAD_LOAD] = s.load_force * s.kin.x_dot;
    return 0;
}

static int roots(double t, N_Vector yv, double *g, void *user)
{
    run_context *run = user;
    double *y = N_VGetArrayPointer(yv);
    double theta, omega;
    if (state_at(run, t, y, &theta, &omega))
        return 1;
    if (run->root_of_end >= 0)
        g[run->root_of_end] = theta - run->theta_end;
    if (run->root_of_stop >= 0)
        g[run->root_of_stop] = omega;
    return 0;
}

/* ------------------------------------------------------------ the driver */

typedef struct {
    void *cvode;
    SUNContext context;
    N_Vector y, quad;
    SUNMatrix matrix;
    SUNLinearSolver solver;
} cvode_workspace;

static void workspace_free(cvode_workspace *w)
{
    if (w->cvode)
        CVodeFree(&w->cvode);
    if (w->solver)
        SUNLinSolFree(w->solver);
    if (w->matrix)
        SUNMatDestroy(w->matrix);
    if (w->y)
        N_VDestroy(w->y);
    if (w->quad)
        N_VDestroy(w->quad);
    if (w->context)
        SUNContext_Free(&w->context);
}

/* Describes a CVODE failure flag in words, with CVODE's own last message. */
static cf_status cvode_failure(const run_context *run, int flag, const char *what,
                               double t, cf_error *err)
{
    char *name = CVodeGetReturnFlagName(flag);
    cf_status status = cf_error_set(err, CF_ERR_INTEGRATOR,
                                    "CVODE failed in %s at t = %.9g s: %s%s%s", what, t,
                                    name ? name : "unknown flag",
                                    run->cvode_message[0] ? ": " : "",
                                    run->cvode_message);
    free(name);
    return status;
}

static cf_status workspace_init(cvode_workspace *w, run_context *run, double t0,
                                const double *y0, int n, cf_error *err)
{
    const cf_run_options *o = run->options;
    int flag;
    if (SUNContext_Create(NULL, &w->context) != 0)
        return cf_error_set(err, CF_ERR_NOMEM, "could not create a SUNDIALS context");
    w->y = N_VNew_Serial(n, w->context);
    w->quad = N_VNew_Serial(QUAD_COUNT, w->context);
    w->matrix = SUNDenseMatrix(n, n, w->context);
    w->cvode = CVodeCreate(CV_BDF, w->context);
    if (!w->y || !w->quad || !w->matrix || !w->cvode)
        return cf_error_set(err, CF_ERR_NOMEM, "out of memory for the integrator");
    w->solver = SUNLinSol_Dense(w->y, w->matrix, w->context);
    if (!w->solver)
        return cf_error_set(err, CF_ERR_NOMEM, "out of memory for the linear solver");
    for (int i = 0; i < n; ++i)
        NV_Ith_S(w->y, i) = y0[i];
    N_VConst(0.0, w->quad);

    CVodeSetErrHandlerFn(w->cvode, capture_cvode_error, run);
    if ((flag = CVodeInit(w->cvode, rhs, t0, w->y)) != CV_SUCCESS)
        return cvode_failure(run, flag, "CVodeInit", t0, err);
    if ((flag = CVodeSetUserData(w->cvode, run)) != CV_SUCCESS ||
        (flag = CVodeSStolerances(w->cvode, o->rtol, o->atol)) != CV_SUCCESS ||
        (flag = CVodeSetLinearSolver(w->cvode, w->solver, w->matrix)) != CV_SUCCESS)
        return cvode_failure(run, flag, "setting up", t0, err);
    if ((flag = CVodeQuadInit(w->cvode, quadrature_rhs, w->quad)) != CV_SUCCESS ||
        (flag = CVodeQuadSStolerances(w->cvode, o->rtol, o->atol)) != CV_SUCCESS ||
        (flag = CVodeSetQuadErrCon(w->cvode, SUNTRUE)) != CV_SUCCESS)
        return cvode_failure(run, flag, "setting up the work quadratures", t0, err);
    if (o->max_step > 0 && (flag = CVodeSetMaxStep(w->cvode, o->max_step)) != CV_SUCCESS)
        return cvode_failure(run, flag, "setting max_step", t0, err);

    int nroots = 0;
    int directions[2];
    run->root_of_end = run->root_of_stop = -1;
    if (o->end_type == CF_END_REVOLUTIONS) {
        run->root_of_end = nroots;
        directions[nroots++] = +1;
    }
    if (o->end_type == CF_END_REVOLUTIONS || o->grid_type == CF_GRID_ANGLE) {
        run->root_of_stop = nroots;
        directions[nroots++] = -1;
    }
    if (nroots > 0 &&
        ((flag = CVodeRootInit(w->cvode, nroots, roots)) != CV_SUCCESS ||
         (flag = CVodeSetRootDirection(w->cvode, directions)) != CV_SUCCESS ||
         (flag = CVodeSetNoInactiveRootWarn(w->cvode)) != CV_SUCCESS))
        return cvode_failure(run, flag, "setting up root finding", t0, err);

    /* Never step past the end of the run or of a speed table. */
    double stop = INFINITY;
    if (o->end_type == CF_END_TIME)
        stop = o->end_time;
    const cf_drive *d = cf_ideal_drive(run->model);
    if (d->type == CF_DRIVE_SPEED_TABLE && cf_table_last(d->speed_table) < stop)
        stop = cf_table_last(d->speed_table);
    if (isfinite(stop) && (flag = CVodeSetStopTime(w->cvode, stop)) != CV_SUCCESS)
        return cvode_failure(run, flag, "setting the stop time", t0, err);
    return CF_OK;
}

/* What the emitter needs between steps. */
typedef struct {
    run_context *run;
    cvode_workspace *w;
    cf_sample_fn on_sample;
    void *sample_user;
    long next_index;          /* next grid point: k in t_k = k dt or theta0 + k dtheta */
    long samples;
    double last_t;            /* time of the last emitted sample */
    cf_ideal_sample last;     /* the last emitted sample */
} emitter;

/* Emits the sample at (t, y, work integrals q). */
static cf_status emit_state(emitter *e, double t, const double *y, const double *q,
                            int use_theta, double theta_exact, cf_error *err)
{
    run_context *run = e->run;
    double theta, omega;
    if (state_at(run, t, y, &theta, &omega))
        return cf_error_set(err, CF_ERR_NONFINITE,
                            "the state is not finite at t = %.9g s", t);
    if (use_theta)
        theta = theta_exact;
    cf_ideal_sample s;
    cf_status status = cf_ideal_evaluate(run->model, t, theta, omega, &s, err);
    if (status != CF_OK)
        return status;
    s.work_drive = q[QUAD_DRIVE];
    s.work_damping = q[QUAD_DAMPING];
    s.work_load = q[QUAD_LOAD];
    e->last = s;
    e->last_t = t;
    ++e->samples;
    if (e->on_sample && e->on_sample(&s, e->sample_user))
        return cf_error_set(err, CF_STOPPED_BY_CALLER,
                            "the output stopped the run at t = %.9g s", t);
    return CF_OK;
}

/* Emits the sample at time t, interpolated from CVODE's last step.  For an
 * angle grid theta_exact replaces the interpolated angle (they agree to the
 * root solve's tolerance) so the grid is exact in the output. */
static cf_status emit_at(emitter *e, double t, int use_theta, double theta_exact,
                         cf_error *err)
{
    int n = e->run->prescribed ? 1 : 2;
    double ybuf[2], q[QUAD_COUNT];
    N_Vector yv = N_VMake_Serial(n, ybuf, e->w->context);
    N_Vector qv = N_VMake_Serial(QUAD_COUNT, q, e->w->context);
    int flag = (yv && qv) ? CVodeGetDky(e->w->cvode, t, 0, yv) : CV_MEM_FAIL;
    if (flag == CV_SUCCESS)
        flag = CVodeGetQuadDky(e->w->cvode, t, 0, qv);
    if (yv)
        N_VDestroy(yv);
    if (qv)
        N_VDestroy(qv);
    if (flag != CV_SUCCESS)
        return cvode_failure(e->run, flag, "interpolating the output", t, err);
    return emit_state(e, t, ybuf, q, use_theta, theta_exact, err);
}

/* theta on CVODE's interpolating polynomial at t. */
static int theta_on_step(cvode_workspace *w, double t, double *theta)
{
    double ybuf[2];
    N_Vector yv = N_VMake_Serial(N_VGetLength(w->y), ybuf, w->context);
    if (!yv)
        return -1;
    int flag = CVodeGetDky(w->cvode, t, 0, yv);
    N_VDestroy(yv);
    *theta = ybuf[0];
    return flag;
}

/* Solves theta(t) = target for t in [a, b] with theta(a) < target <= theta(b)
 * on the step's polynomial, by the Illinois variant of regula falsi: it
 * keeps the bracket and converges superlinearly. */
static int time_of_angle(cvode_workspace *w, double a, double b, double fa,
                         double fb, double target, double *t)
{
    int side = 0;
    for (int iter = 0; iter < 100; ++iter) {
        double c = (fb != fa) ? b - fb * (b - a) / (fb - fa) : 0.5 * (a + b);
        if (!(c > a && c < b))
            c = 0.5 * (a + b);
        double theta;
        if (theta_on_step(w, c, &theta) != CV_SUCCESS)
            return -1;
        double fc = theta - target;
        if (fc == 0.0 || (b - a) <= 4e-16 * fabs(b) + 1e-300) {
            *t = c;
            return 0;
        }
        if (fc < 0) {
            a = c;
            fa = fc;
            if (side == -1)
                fb *= 0.5;
            side = -1;
        } else {
            b = c;
            fb = fc;
            if (side == +1)
                fa *= 0.5;
            side = +1;
        }
        if (fabs(fc) <= 1e-15 * fabs(target) + 1e-300) {
            *t = c;
            return 0;
        }
    }
    *t = 0.5 * (a + b);
    return 0;
}

/* Emits every grid point in (t_prev, t_cur], or, when `final`, every grid
 * point before the end at t_cur (the end sample follows separately). */
static cf_status emit_grid(emitter *e, double t_prev, double theta_prev, double t_cur,
                           int final, cf_error *err)
{
    const cf_run_options *o = e->run->options;
    const double eps = 1e-9;   /* fraction of a grid step that counts as the end */
    double theta_cur;
    if (theta_on_step(e->w, t_cur, &theta_cur) != CV_SUCCESS)
        return cvode_failure(e->run, -1, "interpolating the output", t_cur, err);
    for (;;) {
        cf_status status;
        if (o->grid_type == CF_GRID_TIME) {
            double tk = (double)e->next_index * o->grid_step;
            double limit = final ? t_cur - eps * o->grid_step : t_cur;
            if (!(tk <= limit))
                return CF_OK;
            status = emit_at(e, tk, 0, 0.0, err);
        } else {
            double theta_k = e->run->theta0 + (double)e->next_index * o->grid_step;
            double limit = final ? theta_cur - eps * o->grid_step : theta_cur;
            if (!(theta_k <= limit))
                return CF_OK;
            double tk;
            if (theta_k >= theta_cur)
                tk = t_cur;
            else if (time_of_angle(e->w, t_prev, t_cur, theta_prev - theta_k,
                                   theta_cur - theta_k, theta_k, &tk) != 0)
                return cvode_failure(e->run, -1, "locating an output angle", t_cur, err);
            status = emit_at(e, tk, 1, theta_k, err);
        }
        if (status != CF_OK)
            return status;
        ++e->next_index;
    }
}

static void fill_stats(void *cvode, const emitter *e, double wall0, cf_run_stats *stats)
{
    if (!stats)
        return;
    memset(stats, 0, sizeof *stats);
    if (cvode) {
        CVodeGetNumSteps(cvode, &stats->steps);
        CVodeGetNumRhsEvals(cvode, &stats->rhs_evals);
        CVodeGetNumJacEvals(cvode, &stats->jac_evals);
        CVodeGetNumLinSolvSetups(cvode, &stats->lin_setups);
        CVodeGetNumNonlinSolvIters(cvode, &stats->nonlin_iters);
        CVodeGetNumNonlinSolvConvFails(cvode, &stats->nonlin_conv_fails);
        CVodeGetNumErrTestFails(cvode, &stats->err_test_fails);
        CVodeGetNumGEvals(cvode, &stats->root_evals);
    }
    stats->samples = e->samples;
    stats->wall_seconds = wall_clock() - wall0;
}

cf_status cf_ideal_run(cf_ideal *model, const cf_run_options *options,
                       cf_sample_fn on_sample, void *sample_user,
                       cf_monitor_fn monitor, void *monitor_user,
                       cf_run_stats *stats, cf_run_end *end, cf_error *err)
{
    double wall0 = wall_clock();
    run_context run = {.model = model, .options = options};
    cvode_workspace w = {0};
    emitter e = {.run = &run, .w = &w, .on_sample = on_sample,
                 .sample_user = sample_user, .next_index = 1};
    const cf_drive *d = cf_ideal_drive(model);
    const double two_pi = 2.0 * CF_PI;
    double t = 0.0, theta_now;
    cf_status status = cf_run_options_check(options, err);

    run.prescribed = cf_drive_is_prescribed(d);
    double y0[2], omega0, alpha0;
    if (run.prescribed) {
        if (status == CF_OK)
            status = cf_ideal_prescribed(model, 0.0, &y0[0], &omega0, &alpha0, err);
    } else {
        y0[0] = d->initial_angle;
        y0[1] = omega0 = d->initial_speed;
    }
    run.theta0 = theta_now = y0[0];
    run.theta_end = run.theta0 + options->revolutions * two_pi;
    if (end)
        *end = (cf_run_end){.t = 0.0, .theta = run.theta0, .revolutions = 0.0};

    /* An angle grid or an end after revolutions counts crank angle forward. */
    if (status == CF_OK &&
        (options->end_type == CF_END_REVOLUTIONS || options->grid_type == CF_GRID_ANGLE) &&
        !(omega0 > 0.0))
        status = cf_error_set(err, CF_ERR_CRANK_REVERSED,
                              "the crank speed at t = 0 is %.9g rad/s: a run that "
                              "ends after revolutions or samples on a crank-angle "
                              "grid needs the crank turning forward (speed > 0); "
                              "use duration and time_step otherwise", omega0);
    if (status == CF_OK)
        status = workspace_init(&w, &run, 0.0, y0, run.prescribed ? 1 : 2, err);
    if (status == CF_OK) {
        const double no_work[QUAD_COUNT] = {0.0, 0.0, 0.0};
        status = emit_state(&e, 0.0, y0, no_work, 0, 0.0, err);
    }

    double t_prev = 0.0, theta_prev = run.theta0;
    int stepped = 0;          /* the last CVode call succeeded */
    while (status == CF_OK) {
        stepped = 0;
        int flag = CVode(w.cvode, t_prev + 1.0, w.y, &t, CV_ONE_STEP);
        if (flag < 0) {
            status = cvode_failure(&run, flag, "a time step", t_prev, err);
            break;
        }
        theta_now = NV_Ith_S(w.y, 0);
        stepped = 1;
        int at_root = flag == CV_ROOT_RETURN, at_stop = flag == CV_TSTOP_RETURN;
        int root_info[2] = {0, 0};
        if (at_root)
            CVodeGetRootInfo(w.cvode, root_info);
        int ended = (at_root && run.root_of_end >= 0 && root_info[run.root_of_end]) ||
                    (at_stop && options->end_type == CF_END_TIME &&
                     t >= options->end_time * (1 - 1e-15));
        int stopped = at_root && run.root_of_stop >= 0 && root_info[run.root_of_stop];
        int table_ran_out = at_stop && !ended;

        status = emit_grid(&e, t_prev, theta_prev, t, ended, err);
        if (status != CF_OK)
            break;
        if (ended) {
            if (options->end_type == CF_END_REVOLUTIONS)
                status = emit_at(&e, t, 1, run.theta_end, err);
            else
                status = emit_at(&e, t, 0, 0.0, err);
            break;
        }
        if (stopped) {
            status = cf_error_set(err, CF_ERR_CRANK_REVERSED,
                                  "the crank stopped turning at t = %.9g s, crank "
                                  "angle %.6g deg, %.6g revolutions into the run; "
                                  "a run on a crank-angle grid or to a number of "
                                  "revolutions cannot follow it back (use duration "
                                  "and time_step)", t, theta_now * 180.0 / CF_PI,
                                  (theta_now - run.theta0) / two_pi);
            break;
        }
        if (table_ran_out) {
            status = cf_error_set(err, CF_ERR_TABLE,
                                  "the speed table ends at t = %.9g s, before the "
                                  "run's end (%.6g of %.6g revolutions done)", t,
                                  (theta_now - run.theta0) / two_pi,
                                  options->revolutions);
            break;
        }
        long steps = 0;
        CVodeGetNumSteps(w.cvode, &steps);
        if (options->max_steps > 0 && steps >= options->max_steps) {
            status = cf_error_set(err, CF_ERR_INTEGRATOR,
                                  "gave up after max_steps = %ld time steps at t = "
                                  "%.9g s", options->max_steps, t);
            break;
        }
        double fraction = options->end_type == CF_END_TIME
                              ? t / options->end_time
                              : (theta_now - run.theta0) / (run.theta_end - run.theta0);
        if (monitor && monitor(fraction, t, monitor_user)) {
            status = cf_error_set(err, CF_INTERRUPTED,
                                  "interrupted at t = %.9g s, %.6g revolutions into "
                                  "the run", t, (theta_now - run.theta0) / two_pi);
            break;
        }
        t_prev = t;
        theta_prev = theta_now;
    }

    /* A run stopped after a good step (interrupted, crank stopped, table
     * ran out, too many steps) gets a last row where it stopped; if even
     * that fails, the rows before it stand and the first reason is kept. */
    if (status != CF_OK && status != CF_STOPPED_BY_CALLER && stepped && e.last_t < t)
        (void)emit_at(&e, t, 0, 0.0, NULL);
    if (end) {
        end->t = stepped ? t : t_prev;
        end->theta = stepped ? theta_now : theta_prev;
        end->revolutions = (end->theta - run.theta0) / two_pi;
    }
    fill_stats(w.cvode, &e, wall0, stats);
    workspace_free(&w);
    return status;
}

/*
 * `crankfilm run` for a case with a clearance joint (cli.h): the ideal
 * model first, then the joint model, on the same mechanism, drive, load and
 * run options, so that both sample on the same output grid.  The library
 * writes the files (output.h, output_joint.h); this file only wires the
 * callbacks to the writers and talks to the terminal.
 *
 * Files, in DIR: timeseries-ideal.csv, timeseries.csv (the joint),
 * switches.csv, summary.json, and with [output] fields = yes fields.h5,
 * midplane.csv and snapshot-K.csv.  Ctrl-C in either run keeps what was
 * computed; summary.json says which run stopped and where.
 */
#define _POSIX_C_SOURCE 200809L   /* isatty */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "crankfilm/config.h"
#include "crankfilm/ideal.h"
#include "crankfilm/joint.h"
#include "crankfilm/output.h"
#include "crankfilm/output_joint.h"

typedef struct {
    /* ideal run */
    cf_atomic_file *ideal_csv;
    cf_ideal_summary ideal_summary;
    cf_ideal_trace *trace;
    /* joint run */
    cf_atomic_file *csv, *switch_csv;
    cf_joint_summary summary;
    cf_field_recorder *fields;
    /* the first writer failure stops the run; its error says why */
    cf_error write_err;
    int write_failed;
    double theta0, revolutions;
    long samples;
    cli_progress progress;
} joint_context;

static int writer_failed(joint_context *ctx)
{
    ctx->write_failed = 1;
    return 1;
}

static void track_revolutions(joint_context *ctx, double theta)
{
    if (ctx->samples == 0)
        ctx->theta0 = theta;
    ctx->revolutions = (theta - ctx->theta0) / (2 * CF_PI);
    ++ctx->samples;
}

static int on_ideal_sample(const cf_ideal_sample *s, void *user)
{
    joint_context *ctx = user;
    track_revolutions(ctx, s->kin.theta);
    cf_ideal_summary_add(&ctx->ideal_summary, s);
    if (cf_timeseries_write_sample(ctx->ideal_csv, s, &ctx->write_err) != CF_OK ||
        cf_ideal_trace_add(ctx->trace, s, &ctx->write_err) != CF_OK)
        return writer_failed(ctx);
    return 0;
}

static int on_joint_sample(const cf_joint_sample *s, void *user)
{
    joint_context *ctx = user;
    track_revolutions(ctx, s->theta);
    cf_joint_summary_add(&ctx->summary, s, ctx->trace);
    if (cf_joint_timeseries_write_sample(ctx->csv, s, &ctx->write_err) != CF_OK ||
        (ctx->fields && cf_field_recorder_add(ctx->fields, s, &ctx->write_err) != CF_OK))
        return writer_failed(ctx);
    return 0;
}

static int on_switch(const cf_switch_event *ev, void *user)
{
    joint_context *ctx = user;
    cf_joint_summary_add_switch(&ctx->summary, ev);
    if (cf_switch_log_write_event(ctx->switch_csv, ev, &ctx->write_err) != CF_OK)
        return writer_failed(ctx);
    return 0;
}

static int on_step(double fraction, double t, double theta, void *user)
{
    joint_context *ctx = user;
    if (cli_stop_requested())
        return 1;
    if (ctx->samples > 0)
        ctx->revolutions = (theta - ctx->theta0) / (2 * CF_PI);
    cli_progress_update(&ctx->progress, fraction, t, ctx->revolutions);
    return 0;
}

/* A run's outcome: the writer's error says more than "stopped by the
 * callback".  Then the file is committed (the rows so far are kept) and a
 * failure to commit becomes the outcome if nothing worse happened. */
static cf_status settle(cf_status st, const cf_error *run_err, joint_context *ctx, cf_error *why)
{
    if (ctx->write_failed) {
        *why = ctx->write_err;
        return ctx->write_err.status;
    }
    if (st != CF_OK)
        *why = *run_err;
    else
        cf_error_clear(why);
    return st;
}

static void commit(cf_atomic_file **file, cf_status *outcome, cf_error *why)
{
    cf_error err;
    cf_error_clear(&err);
    if (!*file)
        return;
    cf_status st = cf_atomic_commit(*file, &err);
    *file = NULL;
    if (st != CF_OK) {
        fprintf(stderr, "crankfilm: %s\n", err.message);
        if (*outcome == CF_OK || *outcome == CF_INTERRUPTED) {
            *outcome = st;
            *why = err;
        }
    }
}

/* Keeps the first failure as the outcome, reporting every one. */
static void note_failure(cf_status st, const cf_error *err, cf_status *outcome, cf_error *why)
{
    if (st == CF_OK)
        return;
    fprintf(stderr, "crankfilm: %s\n", err->message);
    if (*outcome == CF_OK || *outcome == CF_INTERRUPTED) {
        *outcome = st;
        *why = *err;
    }
}

static void print_run_stats(const char *what, const cf_run_stats *s)
{
    char b[32];
    printf("integrator statistics, %s (CVODE, BDF):\n"
           "  steps              %ld\n"
           "  rhs evaluations    %ld\n"
           "  jacobian evals     %ld\n"
           "  linear setups      %ld\n"
           "  nonlinear iters    %ld\n"
           "  nonlinear failures %ld\n"
           "  error test fails   %ld\n"
           "  root evaluations   %ld\n"
           "  samples            %ld\n"
           "  wall time          %s s\n",
           what, s->steps, s->rhs_evals, s->jac_evals, s->lin_setups, s->nonlin_iters, s->nonlin_conv_fails,
           s->err_test_fails, s->root_evals, s->samples, cli_num(b, sizeof b, s->wall_seconds, 4));
}

static void print_summary(const char *dir, const cf_case *c, const joint_context *ctx, const cf_run_end *end,
                          const cf_joint_stats *stats)
{
    char b1[32], b2[32], b3[32];
    const cf_joint_summary *m = &ctx->summary;
    double duration = m->mechanism.t_last - m->mechanism.t_first;
    printf("%s revolutions, %s s simulated; %s joint, %s film\n", cli_num(b1, sizeof b1, end->revolutions, 6),
           cli_num(b2, sizeof b2, end->t, 6), c->joint.model == CF_JOINT_HYBRID ? "hybrid" : "lubricated",
           c->film_type->name);
    printf("  film: h_min %s um at %s deg (alpha %s deg)", cli_num(b1, sizeof b1, m->h_min.value * 1e6, 4),
           cli_num(b2, sizeof b2, m->h_min.theta_deg, 4), cli_num(b3, sizeof b3, m->h_min.alpha_deg, 4));
    printf(", peak pressure %s MPa at %s deg\n", cli_num(b1, sizeof b1, m->p_max.value * 1e-6, 4),
           cli_num(b2, sizeof b2, m->p_max.theta_deg, 4));
    printf("  contact: %s %% of the time, %ld switches, %s J lost at them\n",
           cli_num(b1, sizeof b1, duration > 0 ? 100.0 * stats->time_in_contact / duration : NAN, 4),
           m->switches, cli_num(b2, sizeof b2, m->switch_energy_lost, 4));
    printf("  friction: %s J per revolution (%s W mean)\n",
           cli_num(b1, sizeof b1, m->has_last_revolution ? m->friction_last_revolution : m->friction_per_revolution,
                   4),
           cli_num(b2, sizeof b2,
                   m->has_last_revolution ? m->friction_power_last_revolution : m->friction_power_mean, 4));
    const cf_comparison *cmp = m->has_last_revolution ? &m->compare_last_revolution : &m->compare_run;
    printf("  slider acceleration vs ideal%s: largest difference %s m/s^2 at %s deg (ideal peak %s m/s^2)\n",
           m->has_last_revolution ? " (last revolution)" : "", cli_num(b1, sizeof b1, cmp->x_ddot.value, 5),
           cli_num(b2, sizeof b2, cmp->x_ddot.theta_deg, 4), cli_num(b3, sizeof b3, cmp->ideal_x_ddot_peak, 5));
    printf("  drive torque: peak |T| %s N.m (ideal %s N.m)\n",
           cli_num(b1, sizeof b1, m->mechanism.drive_torque_peak.value, 5),
           cli_num(b2, sizeof b2, ctx->ideal_summary.drive_torque_peak.value, 5));
    printf("  results in %s/\n", dir);
}

int cli_run_joint(const char *path, const char *dir, const cf_case *c, int quiet, int verbose)
{
    joint_context ctx;
    cf_ideal *ideal = NULL;
    cf_joint *joint = NULL;
    cf_error err, why;
    cf_run_stats ideal_stats;
    cf_joint_stats stats;
    cf_run_end ideal_end, end;
    cf_status outcome = CF_OK;
    const char *stopped_in = NULL;
    int joint_ran = 0, code = CLI_EXIT_RUN_FAILED;
    char tb[32], rb[32];

    memset(&ctx, 0, sizeof ctx);
    memset(&ideal_stats, 0, sizeof ideal_stats);
    memset(&stats, 0, sizeof stats);
    memset(&ideal_end, 0, sizeof ideal_end);
    memset(&end, 0, sizeof end);
    cf_error_clear(&err);
    cf_error_clear(&why);
    cf_ideal_summary_init(&ctx.ideal_summary);
    cf_joint_summary_init(&ctx.summary);
    cf_error_clear(&ctx.write_err);

    /* Everything that can fail before a run is bad input: exit code 2. */
    if (cf_ideal_create(&c->mechanism, &c->drive, &c->load, &ideal, &err) != CF_OK ||
        cf_joint_create(&c->mechanism, &c->drive, &c->load, &c->bearing, c->film_type, &c->film, &c->joint,
                        &joint, &err) != CF_OK) {
        fprintf(stderr, "crankfilm: %s: %s\n", path, err.message);
        code = CLI_EXIT_USAGE;
        goto done;
    }
    if (cf_ideal_trace_create(&ctx.trace, &err) != CF_OK ||
        (c->fields.enabled && cf_field_recorder_create(&c->bearing, c->film.n_alpha, c->film.n_z,
                                                       c->fields.snapshots, c->fields.n_snapshots, &ctx.fields,
                                                       &err) != CF_OK) ||
        cf_atomic_open(dir, "timeseries-ideal.csv", &ctx.ideal_csv, &err) != CF_OK ||
        cf_timeseries_write_header(ctx.ideal_csv, &err) != CF_OK ||
        cf_atomic_open(dir, "timeseries.csv", &ctx.csv, &err) != CF_OK ||
        cf_joint_timeseries_write_header(ctx.csv, &err) != CF_OK ||
        cf_atomic_open(dir, "switches.csv", &ctx.switch_csv, &err) != CF_OK ||
        cf_switch_log_write_header(ctx.switch_csv, &err) != CF_OK) {
        fprintf(stderr, "crankfilm: %s\n", err.message);
        code = CLI_EXIT_USAGE;
        goto done;
    }
    cli_install_stop_handlers();

    /* The ideal run. */
    cli_progress_init(&ctx.progress, !quiet && isatty(STDERR_FILENO));
    ctx.progress.label = "ideal ";
    cf_status st = cf_ideal_run(ideal, &c->run, on_ideal_sample, &ctx, on_step, &ctx, &ideal_stats, &ideal_end,
                                &err);
    cli_progress_clear(&ctx.progress);
    cf_ideal_summary_finish(&ctx.ideal_summary);
    cf_status ideal_outcome = settle(st, &err, &ctx, &why);
    cf_error ideal_why = why;
    commit(&ctx.ideal_csv, &ideal_outcome, &ideal_why);
    outcome = ideal_outcome;
    why = ideal_why;

    if (outcome == CF_OK) {
        /* The joint run, on the same inputs and grid. */
        ctx.samples = 0;
        ctx.revolutions = 0;
        cli_progress_init(&ctx.progress, !quiet && isatty(STDERR_FILENO));
        ctx.progress.label = c->joint.model == CF_JOINT_HYBRID ? "hybrid" : "lubric";
        cf_error_clear(&err);
        joint_ran = 1;
        st = cf_joint_run(joint, &c->run, on_joint_sample, &ctx, on_switch, &ctx, on_step, &ctx, &stats, &end,
                          &err);
        cli_progress_clear(&ctx.progress);
        cf_joint_summary_finish(&ctx.summary);
        outcome = settle(st, &err, &ctx, &why);
        if (outcome != CF_OK)
            stopped_in = "joint";
    } else {
        stopped_in = "ideal";
    }
    commit(&ctx.csv, &outcome, &why);
    commit(&ctx.switch_csv, &outcome, &why);

    /* The fields computed so far, whatever happened. */
    if (ctx.fields && joint_ran) {
        cf_field_file_info info = {c->film_type->name, cf_cavitation_name(c->film.cavitation)};
        cf_error_clear(&err);
        note_failure(cf_field_recorder_write_hdf5(ctx.fields, &info, dir, "fields.h5", &err), &err, &outcome, &why);
        cf_error_clear(&err);
        note_failure(cf_field_recorder_write_midplane_csv(ctx.fields, dir, "midplane.csv", &err), &err, &outcome,
                     &why);
        cf_error_clear(&err);
        note_failure(cf_field_recorder_write_snapshot_csvs(ctx.fields, dir, &err), &err, &outcome, &why);
    }
    if (outcome != CF_OK && !stopped_in)
        stopped_in = "joint";   /* a file after the joint run failed */

    cf_summary_info ideal_info = {
        .case_file = c->source_path ? c->source_path : path,
        .title = c->title,
        .status = ideal_outcome,
        .message = ideal_outcome == CF_OK ? "" : ideal_why.message,
        .end = &ideal_end,
        .stats = &ideal_stats,
    };
    cf_joint_summary_info info = {
        .case_file = c->source_path ? c->source_path : path,
        .title = c->title,
        .joint_model = c->joint.model == CF_JOINT_HYBRID ? "hybrid" : "lubricated",
        .critical_eccentricity = c->joint.model == CF_JOINT_HYBRID ? c->joint.critical_eccentricity : NAN,
        .bearing = &c->bearing,
        .film_model = c->film_type->name,
        .cavitation = cf_cavitation_name(c->film.cavitation),
        .n_alpha = c->film.n_alpha,
        .n_z = c->film.n_z,
        .status = outcome,
        .message = outcome == CF_OK ? "" : why.message,
        .stopped_in = stopped_in,
        .joint_ran = joint_ran,
        .end = &end,
        .stats = &stats,
        .ideal = &ctx.ideal_summary,
        .ideal_info = &ideal_info,
    };
    cf_error json_err;
    cf_error_clear(&json_err);
    cf_status jst = cf_joint_summary_write_json(&ctx.summary, &info, dir, "summary.json", &json_err);
    if (jst != CF_OK)
        fprintf(stderr, "crankfilm: %s\n", json_err.message);

    const cf_run_end *where = joint_ran ? &end : &ideal_end;
    const char *which = joint_ran ? "the joint run" : "the ideal run (the joint run did not start)";
    if (outcome == CF_INTERRUPTED) {
        fprintf(stderr, "crankfilm: %s: interrupted in %s at t = %s s (%s revolutions); results so far in %s/\n",
                path, which, cli_num(tb, sizeof tb, where->t, 6), cli_num(rb, sizeof rb, where->revolutions, 6),
                dir);
    } else if (outcome != CF_OK) {
        fprintf(stderr, "crankfilm: %s: %s failed at t = %s s: %s (%s); results so far in %s/\n", path,
                joint_ran ? "the joint run" : "the ideal run", cli_num(tb, sizeof tb, where->t, 6), why.message,
                cf_status_name(outcome), dir);
    } else if (!quiet && jst == CF_OK) {
        print_summary(dir, c, &ctx, &end, &stats);
    }
    if (verbose) {
        print_run_stats("ideal model", &ideal_stats);
        if (joint_ran) {
            char b[32];
            print_run_stats(c->joint.model == CF_JOINT_HYBRID ? "hybrid joint" : "lubricated joint",
                            &stats.integrator);
            printf("joint statistics:\n"
                   "  film solves        %ld\n"
                   "  switches           %ld\n"
                   "  chatter episodes   %ld\n"
                   "  time in contact    %s s\n",
                   stats.film_solves, stats.switches, stats.chatter_episodes,
                   cli_num(b, sizeof b, stats.time_in_contact, 6));
        }
    }
    code = (outcome == CF_OK && jst == CF_OK) ? CLI_EXIT_OK : CLI_EXIT_RUN_FAILED;
    if (fflush(stdout) != 0 && code == CLI_EXIT_OK)
        code = CLI_EXIT_RUN_FAILED;

done:
    cf_atomic_discard(ctx.ideal_csv);
    cf_atomic_discard(ctx.csv);
    cf_atomic_discard(ctx.switch_csv);
    cf_field_recorder_free(ctx.fields);
    cf_ideal_trace_free(ctx.trace);
    cf_joint_free(joint);
    cf_ideal_free(ideal);
    return code;
}

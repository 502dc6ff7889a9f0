/*
 * crankfilm — result files: atomic files, the time-series CSV, the run
 * summary and its JSON form.  docs/output.md describes every column and key.
 *
 * The output module knows nothing of the physics beyond cf_ideal_sample and
 * the run's end and statistics: data flows one way, simulation -> sample
 * stream -> writers.  Every write is checked, so a full disk ends in an
 * error naming the file, never in a silently truncated result.
 */
#ifndef CRANKFILM_OUTPUT_H
#define CRANKFILM_OUTPUT_H

#include <stddef.h>
#include <stdio.h>
#include "crankfilm/ideal.h"
#include "crankfilm/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------------ directories */

/* Creates `path` and any missing parents (mkdir -p).  An existing directory
 * is fine; an existing non-directory is CF_ERR_IO. */
cf_status cf_output_make_directory(const char *path, cf_error *err);

/* ----------------------------------------------------------- atomic files */

/* A file that appears under its name only once it is complete: it is
 * written as DIR/NAME.partial and renamed to DIR/NAME on commit, so a
 * reader never sees half a file and a crash leaves only the .partial. */
typedef struct cf_atomic_file cf_atomic_file;

cf_status cf_atomic_open(const char *directory, const char *name,
                         cf_atomic_file **file, cf_error *err);

/* The stream to write to.  Writers should check their own calls; commit
 * checks the stream's error flag as well, so nothing slips through. */
FILE *cf_atomic_stream(cf_atomic_file *file);

/* The final path (DIR/NAME) and the temporary one (DIR/NAME.partial), for
 * messages. */
const char *cf_atomic_path(const cf_atomic_file *file);
const char *cf_atomic_partial_path(const cf_atomic_file *file);

/* fflush + fclose + rename.  Frees `file` whatever happens; on failure the
 * .partial is removed and err names the file and the system's reason. */
cf_status cf_atomic_commit(cf_atomic_file *file, cf_error *err);

/* Closes and removes the .partial, frees `file`.  NULL is allowed. */
void cf_atomic_discard(cf_atomic_file *file);

/* ---------------------------------------------------------- time series */

/* Columns of the time-series CSV, each "name [unit]" (docs/output.md).
 * The order is that of cf_timeseries_write_sample. */
size_t cf_timeseries_column_count(void);
const char *cf_timeseries_column(size_t index);   /* NULL past the end */

/* One header line, then one line per sample, values "%.10g", separated by
 * commas.  A non-finite value is refused (CF_ERR_NONFINITE, naming the
 * column and the time): the CSV never holds a NaN. */
cf_status cf_timeseries_write_header(cf_atomic_file *file, cf_error *err);
cf_status cf_timeseries_write_sample(cf_atomic_file *file,
                                     const cf_ideal_sample *sample,
                                     cf_error *err);

/* -------------------------------------------------------------- summary */

/* The largest magnitude of a quantity, and where: crank angle mod 360 and
 * time.  All NaN until a sample has been added. */
typedef struct {
    double value;       /* in the quantity's SI unit, >= 0 */
    double theta_deg;   /* crank angle where, in [0, 360) [deg] */
    double t;           /* [s] */
} cf_peak;

/* Crank speed statistics over an interval; means are time means. */
typedef struct {
    double min, max, mean;   /* [rad/s] */
    double fluctuation;      /* (max - min) / mean; NaN when mean <= 0 */
} cf_speed_stats;

/* What the summary reports of a run (docs/output.md, "summary.json").
 * Means are time means, by the trapezoid rule on the samples.  A
 * revolution is the crank's travel from theta(0) + 2 pi k to
 * theta(0) + 2 pi (k + 1); it runs from the first sample at or past its
 * start to the first sample at or past its end (exact on an angle grid). */
typedef struct {
    long samples;
    double t_first, t_last;             /* [s] */

    cf_peak drive_torque_peak;          /* |T_drive| [N m] */
    double drive_torque_min, drive_torque_max, drive_torque_mean;  /* [N m] */
    double drive_power_mean;            /* work_drive / duration [W] */

    cf_peak reaction_o_peak, reaction_a_peak, reaction_b_peak;  /* |R| [N] */
    cf_peak guide_normal_peak;          /* |N| [N] */
    cf_peak slider_acceleration_peak;   /* |x_ddot| [m/s^2] */

    cf_speed_stats speed;               /* whole run */
    int has_last_revolution;            /* a revolution was completed */
    long last_revolution_index;         /* 0 for the first */
    double last_revolution_t_start, last_revolution_t_end;   /* [s] */
    cf_speed_stats last_revolution_speed;

    /* max |(T + V) - (T + V)_0 - (work_drive - work_damping + work_load)|,
     * the works taken relative to the first sample, and when. */
    double energy_residual_max;         /* [J] */
    double energy_residual_t;           /* [s] */
    double kinetic_max;                 /* largest T, a scale for it [J] */

    /* Working state of the accumulator: read the fields above instead. */
    struct {
        cf_ideal_sample prev;
        double theta0, energy0, work0;
        double torque_integral, speed_integral;
        long revolution;                /* index of the current revolution */
        double rev_t_start, rev_min, rev_max, rev_speed_integral;
        double work_drive_first;
        int has_origin, partial;        /* cf_ideal_summary_set_origin */
        double origin;
    } acc;
} cf_ideal_summary;

void cf_ideal_summary_init(cf_ideal_summary *summary);
/* Revolutions count from theta0 instead of the first sample's angle: a run
 * continued from a saved state (whose first sample is where the saved run
 * stopped) counts them from the original start, and a revolution it
 * enters part way is not a complete one.  Call after init, before the
 * first sample. */
void cf_ideal_summary_set_origin(cf_ideal_summary *summary, double theta0);
void cf_ideal_summary_add(cf_ideal_summary *summary,
                          const cf_ideal_sample *sample);
/* Turns the integrals into means.  Call once, after the last sample. */
void cf_ideal_summary_finish(cf_ideal_summary *summary);

/* "completed" for CF_OK, "interrupted" for CF_INTERRUPTED, else "failed". */
const char *cf_run_outcome_name(cf_status status);

/* A run to the periodic steady state (CF_END_STEADY): how it ended. */
typedef struct {
    int converged;                /* 0: max_revolutions ran out first */
    long revolutions;             /* whole revolutions run, from t = 0 */
    long max_revolutions;
    double tolerance;
    /* The last cycle-to-cycle changes (cf_run_end); NaN (null) for what
     * was not watched: the ideal model watches the crank speed only. */
    double speed, eccentricity, film_thickness, pressure;
} cf_steady_report;

/* A run continued from a state file (crankfilm run --restart). */
typedef struct {
    const char *file;
    double t, theta, revolutions;  /* where it continued from */
} cf_restart_report;

/* What summary.json records besides the summary itself.  Strings may be
 * NULL (written as null); end and stats may be NULL (written as null). */
typedef struct {
    const char *case_file;
    const char *title;
    cf_status status;            /* what cf_ideal_run returned */
    const char *message;         /* why it stopped; "" or NULL when it completed */
    const cf_run_end *end;
    const cf_run_stats *stats;
    const cf_steady_report *steady;     /* NULL: not a steady-state run */
    const cf_restart_report *restart;   /* NULL: not continued */
    /* NULL: the summary is of the whole run ("results_span": "whole_run").
     * Otherwise the summary is of the last revolution (a steady run's
     * converged cycle, "results_span": "last_revolution") and this is the
     * whole run's, written as "whole_run". */
    const cf_ideal_summary *whole_run;
} cf_summary_info;

/* The summary as JSON text (malloc'd, caller frees with free()). */
cf_status cf_ideal_summary_to_json(const cf_ideal_summary *summary,
                                   const cf_summary_info *info, char **text,
                                   cf_error *err);

/* Writes it atomically to DIR/NAME. */
cf_status cf_ideal_summary_write_json(const cf_ideal_summary *summary,
                                      const cf_summary_info *info,
                                      const char *directory, const char *name,
                                      cf_error *err);

#ifdef __cplusplus
}
#endif
#endif

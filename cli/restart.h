/*
 * crankfilm run --restart FILE and DIR/state.h5 (restart.c): reading a
 * state file and checking that it belongs to the case, placing the two
 * models' starts, and saving where a run stopped.  docs/output.md,
 * "state.h5", says what the file holds and how a restart continues.
 */
#ifndef CRANKFILM_CLI_RESTART_H
#define CRANKFILM_CLI_RESTART_H

#include "crankfilm/config.h"
#include "crankfilm/ideal.h"
#include "crankfilm/joint.h"
#include "crankfilm/output.h"
#include "crankfilm/output_state.h"
#include "crankfilm/state.h"

/* A state file read and checked against the case it continues. */
typedef struct cli_restart_s {
    const char *path;          /* as given on the command line */
    cf_saved_run saved;
    cf_restart_report report;  /* for summary.json: where it continues from */
} cli_restart;

/* Reads the state file `path` and compares the case it was saved with
 * (its resolved.ini and tables) with the case about to run, whose
 * resolved.ini and tables are in dir: the same but for the [simulation]
 * keys of the run's end (until, revolutions, duration, max_revolutions,
 * steady_tolerance) and the [case] title.  A case with ideal joints needs
 * /ideal; a clearance joint's case takes /joint (absent: the saved run
 * stopped before the joint model started, which then starts at t = 0).
 * Prints what is wrong and returns -1 (exit code 2: nothing was run). */
int cli_restart_load(const char *path, const char *dir, const cf_case *c, cli_restart **restart);
void cli_restart_free(cli_restart *restart);

/* Writes dir/state.h5: the states (either may be NULL) with the case's
 * fingerprint from dir/resolved.ini and its tables.  Prints and returns
 * the failure. */
cf_status cli_state_save(const char *dir, const cf_case *c, const cf_run_state *ideal,
                         const cf_run_state *joint, cf_error *err);

/* The ideal model's start for a clearance joint's run that continues from
 * `joint_start` (NULL: from t = 0): the saved ideal state if it is at the
 * same point of the run, otherwise the ideal model run, silently, from the
 * saved ideal state (if it is behind) or from t = 0 up to that point.  A
 * state the caller frees in *start (NULL for t = 0).  Returns the status
 * of that run (CF_INTERRUPTED if a stop was requested). */
cf_status cli_ideal_start_at(cf_ideal *ideal, const cf_run_options *options,
                             const cf_run_state *saved_ideal, const cf_run_state *joint_start,
                             cf_run_state **start, cf_error *err);

/* Where two states are in the run, by the measure the run's end counts
 * (time for CF_END_TIME, crank angle otherwise): <0, 0, >0. */
int cli_state_compare(const cf_run_state *a, const cf_run_state *b, const cf_run_options *options);

#endif

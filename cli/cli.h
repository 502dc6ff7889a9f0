/*
 * The crankfilm command-line program: what its parts share.
 * main.c parses the command line and runs `run` and `check`; plot.c writes
 * and runs the gnuplot scripts; progress.c draws the progress bar and
 * formats numbers for the terminal.
 */
#ifndef CRANKFILM_CLI_H
#define CRANKFILM_CLI_H

#include <stddef.h>

#include "crankfilm/config.h"

/* Exit codes (README.md, "Exit codes"). */
enum {
    CLI_EXIT_OK = 0,
    CLI_EXIT_RUN_FAILED = 1,   /* run failed or was interrupted; results kept */
    CLI_EXIT_USAGE = 2         /* bad input or usage; nothing was run */
};

/* %.*g of v, or "n/a" when v is not finite: the terminal never shows NaN. */
const char *cli_num(char *buf, size_t size, double v, int digits);

/* The default output folder of a case: out/<case file name without .ini>
 * followed by suffix ("" for run, "-sweep" for sweep); malloc'ed, NULL if
 * out of memory. */
char *cli_default_dir(const char *case_path, const char *suffix);

/* ---------------------------------------------------------- progress bar */

typedef struct {
    int enabled;          /* stderr is a terminal and not --quiet */
    int drawn;            /* something is on the line to clear */
    double start_wall;    /* monotonic clock at the start [s] */
    double last_wall;     /* when the bar was last drawn [s] */
    size_t width;         /* characters last drawn */
    const char *label;    /* which run, before the bar ("ideal"); may be NULL */
} cli_progress;

double cli_wall_seconds(void);
void cli_progress_init(cli_progress *p, int enabled);
/* Redraws at most every 0.1 s of wall time. */
void cli_progress_update(cli_progress *p, double fraction, double t,
                         double revolutions);
/* Erases the bar so that the next message starts on a clean line. */
void cli_progress_clear(cli_progress *p);

/* ------------------------------------------------------------ stopping */

/* Ctrl-C and SIGTERM set a flag (main.c, the program's one static) that
 * the runs' monitor callbacks poll; a second signal kills the program. */
void cli_install_stop_handlers(void);
int cli_stop_requested(void);

/* ------------------------------------------------------------- one run */

/* `crankfilm run` once the case is loaded (main.c): makes dir, writes
 * resolved.ini, runs the ideal model or (with a clearance joint)
 * cli_run_joint, writes every file.  Returns an exit code.  The sweep's
 * workers call it for each case, so a case runs exactly as `run` runs it. */
int cli_run_case(const char *case_path, const char *dir, const cf_case *c, int quiet,
                 int verbose);
/* The same, continuing from the state file restart_path (--restart; NULL:
 * from t = 0), which must belong to the case (restart.h). */
int cli_run_case_from(const char *case_path, const char *dir, const cf_case *c, int quiet,
                      int verbose, const char *restart_path);

/* --------------------------------------------------------------- the runs */

struct cli_restart_s;

/* `crankfilm run` for a case with ideal joints (run_ideal.c), and for a
 * case with a clearance joint (run_joint.c: the ideal model, then the
 * joint model, on the same inputs; with until = steady the joint first);
 * each writes everything but resolved.ini (already written) into dir,
 * state.h5 included, continuing from restart if not NULL.  Return an exit
 * code. */
int cli_run_ideal(const char *case_path, const char *dir, const cf_case *c, int quiet,
                  int verbose, const struct cli_restart_s *restart);
int cli_run_joint(const char *case_path, const char *dir, const cf_case *c, int quiet,
                  int verbose, const struct cli_restart_s *restart);

/* ------------------------------------------------------------------ plot */

/* `crankfilm plot DIR`: returns an exit code. */
int cli_plot(const char *directory, int quiet);

/* Runs `gnuplot script` in folder (plot.c): gnuplot's exit status, 127 if
 * it could not be started, 126 if the folder cannot be entered, -1 if fork
 * or wait failed. */
int cli_run_gnuplot(const char *folder, const char *script);

/* ----------------------------------------------------------------- sweep */

/* If the command line's command is `sweep` (or `help sweep`), runs it
 * (cli/sweep.c), sets *handled and returns its exit code; else returns 0
 * with *handled = 0. */
int cli_sweep_command(int argc, char **argv, int *handled);

#endif

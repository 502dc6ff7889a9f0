/*
 * The crankfilm command-line program: what its parts share.
 * main.c parses the command line and runs `run` and `check`; plot.c writes
 * and runs the gnuplot scripts; progress.c draws the progress bar and
 * formats numbers for the terminal.
 */
#ifndef CRANKFILM_CLI_H
#define CRANKFILM_CLI_H

#include <stddef.h>

/* Exit codes (README.md, "Exit codes"). */
enum {
    CLI_EXIT_OK = 0,
    CLI_EXIT_RUN_FAILED = 1,   /* run failed or was interrupted; results kept */
    CLI_EXIT_USAGE = 2         /* bad input or usage; nothing was run */
};

/* %.*g of v, or "n/a" when v is not finite: the terminal never shows NaN. */
const char *cli_num(char *buf, size_t size, double v, int digits);

/* ---------------------------------------------------------- progress bar */

typedef struct {
    int enabled;          /* stderr is a terminal and not --quiet */
    int drawn;            /* something is on the line to clear */
    double start_wall;    /* monotonic clock at the start [s] */
    double last_wall;     /* when the bar was last drawn [s] */
    size_t width;         /* characters last drawn */
} cli_progress;

double cli_wall_seconds(void);
void cli_progress_init(cli_progress *p, int enabled);
/* Redraws at most every 0.1 s of wall time. */
void cli_progress_update(cli_progress *p, double fraction, double t,
                         double revolutions);
/* Erases the bar so that the next message starts on a clean line. */
void cli_progress_clear(cli_progress *p);

/* ------------------------------------------------------------------ plot */

/* `crankfilm plot DIR`: returns an exit code. */
int cli_plot(const char *directory, int quiet);

#endif

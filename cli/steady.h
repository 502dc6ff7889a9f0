/*
 * until = steady on the command line (steady.c): the summary of the last
 * complete revolution (the converged cycle of a steady run), and the
 * steady-state report of summary.json.
 */
#ifndef CRANKFILM_CLI_STEADY_H
#define CRANKFILM_CLI_STEADY_H

#include "crankfilm/ideal.h"
#include "crankfilm/output.h"

/* The revolution a crank angle is in, counted from theta0 (a sample a
 * rounding error short of a boundary closes its revolution, as the
 * summaries count). */
long cli_revolution_of(double theta, double theta0);

/* The ideal summary of the last complete revolution, as samples stream
 * by: a revolution runs from the sample at its start to the sample at its
 * end (both in it), and one entered part way (the first of a continued
 * run) does not count. */
typedef struct {
    double theta0;
    int started, partial, has_last;
    long revolution;
    cf_ideal_summary current, last;
} cli_revolution_window;

/* theta0 NaN: the first sample's angle. */
void cli_window_init(cli_revolution_window *w, double theta0);
void cli_window_add(cli_revolution_window *w, const cf_ideal_sample *s);
/* The last complete revolution's summary (finished), or NULL if none. */
const cf_ideal_summary *cli_window_last(const cli_revolution_window *w);

/* The report of a run that ended (options->end_type == CF_END_STEADY);
 * joint: whether eccentricity, film and pressure were watched. */
void cli_steady_report(const cf_run_options *options, const cf_run_end *end, int joint,
                       cf_steady_report *report);

/* "crankfilm: CASE: not steady after N revolutions (max_revolutions): ..."
 * on stderr, for a steady run that ran out of revolutions. */
void cli_steady_warn(const char *path, const cf_steady_report *report, int joint);

#endif

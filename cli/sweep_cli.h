/*
 * `crankfilm sweep` (cli/sweep.c: arguments, workers, MPI, the table;
 * cli/sweep_plot.c: the plots).
 */
#ifndef CRANKFILM_SWEEP_CLI_H
#define CRANKFILM_SWEEP_CLI_H

#include "crankfilm/sweep.h"

extern const char cli_sweep_usage[];

/* DIR/plots: gnuplot scripts and PNGs of the summary figures against the
 * varied parameter (one varies), as maps (two numbers vary), or as points
 * against the first varied number (more vary); figures no case has are
 * left out.  0, or 1 if gnuplot is missing or failed (reported). */
int cli_sweep_plot(const char *dir, const cf_sweep *sweep, const cf_sweep_result *results, int quiet);

#endif

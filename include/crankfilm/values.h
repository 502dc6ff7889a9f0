/*
 * crankfilm — lists and ranges of values with units.
 *
 * Where one input stands for many cases (the eccentricity ratios of a
 * bearing chart, the values of a sweep), it is written as
 *
 *     0.1,0.2,0.5                 a list
 *     10um..100um:10              a linear range: 10 values, both ends included
 *     1e-3Pa.s..1Pa.s:log:7       a logarithmic range: 7 values, both ends included
 *
 * Each number takes a unit as in cf_units_parse() (none: SI).  A single
 * value is a list of one.
 */
#ifndef CRANKFILM_VALUES_H
#define CRANKFILM_VALUES_H

#include <stddef.h>
#include "crankfilm/status.h"
#include "crankfilm/units.h"

#ifdef __cplusplus
extern "C" {
#endif

/* At most this many values from one list or range: more is a typo (a
 * missing ':'), not a study. */
#define CF_VALUES_MAX 100000

/* Parses `text` into a malloc'ed array of values in `si_unit` (free() it).
 * On error *values is NULL, *count 0, and err says what was wrong with which
 * part (not where the text came from: the caller adds that). */
cf_status cf_values_parse(const cf_units *units, const char *text, const char *si_unit,
                          double **values, size_t *count, cf_error *err);

#ifdef __cplusplus
}
#endif
#endif

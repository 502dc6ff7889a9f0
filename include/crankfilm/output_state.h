/*
 * crankfilm — the state file: where a run stopped, to continue it
 * (docs/output.md, "state.h5").
 *
 * An HDF5 file with the flat form of each model's final state
 * (cf_run_state_values: mechanism state, mode, work integrals, the film's
 * memory, the bookkeeping of events and of the steady-state watch) as the
 * datasets /ideal and /joint, and the case it belongs to: the text of the
 * resolved case file and of the tables copied beside it.  Whoever restarts
 * from the file compares those texts with its own case, so that a state is
 * never continued under another case.  Like fields.h5, the file is built in
 * memory and written through a cf_atomic_file.
 */
#ifndef CRANKFILM_OUTPUT_STATE_H
#define CRANKFILM_OUTPUT_STATE_H

#include "crankfilm/state.h"
#include "crankfilm/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* What a state file holds.  Any pointer may be NULL: no such dataset (a
 * case with ideal joints has no /joint; a run interrupted before a model
 * started may have neither). */
typedef struct {
    const cf_run_state *ideal, *joint;
    const char *resolved_case;     /* resolved.ini, the case's fingerprint */
    const char *speed_table;       /* speed-table.csv beside it, or NULL */
    const char *load_table;        /* load-table.csv beside it, or NULL */
} cf_state_file;

/* Writes DIR/NAME atomically. */
cf_status cf_state_file_write(const cf_state_file *contents, const char *directory,
                              const char *name, cf_error *err);

/* What cf_state_file_read gives back: every member malloc'd (or NULL when
 * the file has none); free with cf_saved_run_free. */
typedef struct {
    cf_run_state *ideal, *joint;
    char *version;                 /* crankfilm_version of the writer */
    char *resolved_case, *speed_table, *load_table;
} cf_saved_run;

/* Reads a state file.  Anything that is not a crankfilm state file (not
 * HDF5, damaged, another kind of HDF5 file, a state whose flat form fails
 * cf_run_state_from_values) is CF_ERR_IO or CF_ERR_INVALID naming the file
 * and what is wrong; *saved is then empty. */
cf_status cf_state_file_read(const char *path, cf_saved_run *saved, cf_error *err);
void cf_saved_run_free(cf_saved_run *saved);

#ifdef __cplusplus
}
#endif
#endif

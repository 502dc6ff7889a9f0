/*
 * HDF5 pieces the output files share (private; output_fields.c for
 * fields.h5, output_state.c for state.h5).
 */
#ifndef CRANKFILM_OUTPUT_H5_H
#define CRANKFILM_OUTPUT_H5_H

#include <hdf5.h>
#include "crankfilm/status.h"

/* The file being written, for messages, and the first failure. */
typedef struct {
    const char *path;
    cf_error *err;
    cf_status status;
} h5_context;

/* Records "writing PATH failed: HDF5 could not WHAT" (the first only);
 * returns -1. */
int cf_h5_write_fail(h5_context *h, const char *what);

/* A variable-length UTF-8 string type (h5py reads it as str, MATLAB's
 * h5readatt as char); -1 on failure. */
hid_t cf_h5_string_type(void);

/* Scalar attributes; 0, or -1 with the failure recorded. */
int cf_h5_string_attribute(h5_context *h, hid_t object, const char *name, const char *value);
int cf_h5_double_attribute(h5_context *h, hid_t object, const char *name, double value);

#endif

/*
 * HDF5 pieces the output files share (output_h5.h).
 */
#include "output_h5.h"

int cf_h5_write_fail(h5_context *h, const char *what)
{
    if (h->status == CF_OK)
        h->status = cf_error_set(h->err, CF_ERR_IO, "writing %s failed: HDF5 could not %s",
                                 h->path, what);
    return -1;
}

hid_t cf_h5_string_type(void)
{
    hid_t type = H5Tcopy(H5T_C_S1);
    if (type >= 0 && (H5Tset_size(type, H5T_VARIABLE) < 0 || H5Tset_cset(type, H5T_CSET_UTF8) < 0)) {
        H5Tclose(type);
        return -1;
    }
    return type;
}

int cf_h5_string_attribute(h5_context *h, hid_t object, const char *name, const char *value)
{
    hid_t type = cf_h5_string_type(), space = -1, attr = -1;
    int ok = type >= 0 && (space = H5Screate(H5S_SCALAR)) >= 0 &&
             (attr = H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT)) >= 0 &&
             H5Awrite(attr, type, &value) >= 0;
    if (attr >= 0 && H5Aclose(attr) < 0)
        ok = 0;
    if (space >= 0)
        H5Sclose(space);
    if (type >= 0)
        H5Tclose(type);
    return ok ? 0 : cf_h5_write_fail(h, "write an attribute");
}

int cf_h5_double_attribute(h5_context *h, hid_t object, const char *name, double value)
{
    hid_t space = H5Screate(H5S_SCALAR), attr = -1;
    int ok = space >= 0 &&
             (attr = H5Acreate2(object, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT)) >= 0 &&
             H5Awrite(attr, H5T_NATIVE_DOUBLE, &value) >= 0;
    if (attr >= 0 && H5Aclose(attr) < 0)
        ok = 0;
    if (space >= 0)
        H5Sclose(space);
    return ok ? 0 : cf_h5_write_fail(h, "write an attribute");
}

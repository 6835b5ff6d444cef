/* archive_dims.c - dimension scales (HDF5's H5DS, hdf5_hl) laid out as
 * netCDF-4 reads them (archive_int.h): a dimension is a dataset that is a
 * scale; one whose NAME attribute starts "This is a netCDF dimension but
 * not a netCDF variable." has no values, any other is the coordinate
 * variable of the dimension its link names.  Variables list their
 * dimensions in DIMENSION_LIST (H5DSattach_scale). */
#include "archive_int.h"

#include <hdf5_hl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#define NC_DIM_WITHOUT_VARIABLE \
    "This is a netCDF dimension but not a netCDF variable."

hid_t ar_dim_create(hid_t loc, const char *name, hsize_t len)
{
    hid_t s = H5Screate_simple(1, &len, NULL);
    hid_t p = ar_dcpl(0, 1, NULL);
    hid_t d = -1;
    if (s >= 0 && p >= 0)
        d = H5Dcreate2(loc, name, H5T_IEEE_F32LE, s, H5P_DEFAULT, p,
                       H5P_DEFAULT); /* never written: no storage */
    if (s >= 0)
        H5Sclose(s);
    if (p >= 0)
        H5Pclose(p);
    char label[96];
    snprintf(label, sizeof label, "%s%10lu", NC_DIM_WITHOUT_VARIABLE,
             (unsigned long)len);
    if (d >= 0 && H5DSset_scale(d, label) < 0) {
        H5Dclose(d);
        d = -1;
    }
    return d;
}

hid_t ar_dim_coord(hid_t loc, const char *name, size_t n, double x0,
                   double dx, const char *long_name, const char *units)
{
    if (!isfinite(x0) || !isfinite(dx)) /* a discrete mat: no grid */
        return ar_dim_create(loc, name, n);
    hsize_t len = n, chunk = n ? n : 1;
    double *x = malloc((n ? n : 1) * sizeof *x);
    hid_t s = H5Screate_simple(1, &len, NULL);
    hid_t p = ar_dcpl(1, 1, &chunk);
    hid_t d = -1;
    for (size_t i = 0; x != NULL && i < n; i++)
        x[i] = x0 + ((double)i + 0.5) * dx;
    if (x != NULL && s >= 0 && p >= 0)
        d = H5Dcreate2(loc, name, H5T_IEEE_F64LE, s, H5P_DEFAULT, p,
                       H5P_DEFAULT);
    if (d >= 0 &&
        (H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, x) < 0 ||
         ar_attr_str(d, "long_name", long_name) < 0 ||
         ar_attr_str(d, "units", units) < 0 || ar_dim_self(d, name) < 0)) {
        H5Dclose(d);
        d = -1;
    }
    free(x);
    if (s >= 0)
        H5Sclose(s);
    if (p >= 0)
        H5Pclose(p);
    return d;
}

int ar_dim_self(hid_t d, const char *name)
{
    return H5DSset_scale(d, name) < 0 ? -1 : 0;
}

int ar_dim_attach(hid_t d, hid_t scale, unsigned idx)
{
    return H5DSattach_scale(d, scale, idx) < 0 ? -1 : 0;
}

/* test_map_zip.c - maps compressed on the archive's threads (ar_zip,
 * libdeflate, H5Dwrite_chunk) against the same maps written through
 * H5Dwrite, where HDF5's own filter pipeline does the deflate (zlib) and
 * Fletcher32: the same values cell by cell (NaN, -0 and subnormals
 * included), the same filters and chunk shape, every stored chunk a zlib
 * stream that zlib's own uncompress turns back into the map's bytes, with
 * HDF5's Fletcher32 of those compressed bytes after it (HDF5 checks it on
 * every read above), and the project's reader (fmt_archive_map_read)
 * gives the maps back.  A large
 * grid (a map of more than AR_ROWS * 8 bytes) and more maps than the
 * threads have slots make the slots grow and be reused. */
#include <hdf5.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <zlib.h>

#include "archive.h"
#include "archive_maps.h"
#include "check.h"
#include "tmpdir_util.h"

/* Cell i of map m: varied bits, with NaN, -0, a subnormal and zeros. */
static float cell(int m, size_t i)
{
    switch ((i + (size_t)m) % 97) {
    case 0: return NAN;
    case 1: return -0.0f;
    case 2: return 1e-41f;
    case 3: case 4: case 5: return 0.0f;
    default: break;
    }
    unsigned x = (unsigned)(i * 2654435761u) ^ (unsigned)(m * 40503u);
    return (float)(x % 100000u) * 0.37f + (float)m;
}

static void fill(float *cells, size_t n, int m)
{
    for (size_t i = 0; i < n; i++)
        cells[i] = cell(m, i);
}

/* Write n_maps maps of grid g to path through ar_maps_put, compressing in
 * z's threads (z != NULL) or in H5Dwrite (z == NULL). */
static void write_maps(const char *path, struct ar_zip *z,
                       const struct map_grid *g, int n_maps)
{
    struct err e = ERR_INIT;
    size_t n = g->nu * g->nv;
    float *cells = malloc(n * sizeof *cells);
    hid_t fcpl = H5Pcreate(H5P_FILE_CREATE);
    H5Pset_link_creation_order(fcpl, H5P_CRT_ORDER_TRACKED |
                                         H5P_CRT_ORDER_INDEXED);
    hid_t f = H5Fcreate(path, H5F_ACC_TRUNC, fcpl, H5P_DEFAULT);
    H5Pclose(fcpl);
    CHECK(cells != NULL && f >= 0);
    struct ar_maps m;
    ar_maps_init(&m);
    m.zip = z;
    for (int k = 0; k < n_maps; k++) {
        char id[32];
        snprintf(id, sizeof id, "c%03d", k);
        fill(cells, n, k);
        CHECK(ar_maps_put(&m, f, id, g, cells, &e) == 0);
    }
    CHECK(ar_maps_finish(&m, &e) == 0);
    if (z != NULL)
        CHECK(ar_zip_drain(z) == 0);
    ar_maps_fini(&m);
    CHECK(H5Fclose(f) >= 0);
    free(cells);
}

/* The filters of d as text ("id:flags:cd0,cd1,...;" each). */
static void filters_of(hid_t d, char *out, size_t cap)
{
    hid_t p = H5Dget_create_plist(d);
    int nf = H5Pget_nfilters(p);
    size_t len = 0;
    out[0] = 0;
    for (int i = 0; i < nf && len < cap; i++) {
        unsigned flags, cd[8];
        size_t ncd = 8;
        char name[64];
        H5Z_filter_t id = H5Pget_filter2(p, (unsigned)i, &flags, &ncd, cd,
                                         sizeof name, name, NULL);
        len += (size_t)snprintf(out + len, cap - len, "%d:%u:", (int)id, flags);
        for (size_t j = 0; j < ncd && j < 8 && len < cap; j++)
            len += (size_t)snprintf(out + len, cap - len, "%u,", cd[j]);
        if (len < cap)
            len += (size_t)snprintf(out + len, cap - len, ";");
    }
    H5Pclose(p);
}

/* /maps/pressure of plain (H5Dwrite) and zipped (threads): the same. */
static void compare(const char *plain, const char *zipped,
                    const struct map_grid *g, int n_maps)
{
    size_t n = g->nu * g->nv;
    hid_t fa = H5Fopen(plain, H5F_ACC_RDONLY, H5P_DEFAULT);
    hid_t fb = H5Fopen(zipped, H5F_ACC_RDONLY, H5P_DEFAULT);
    hid_t da = H5Dopen2(fa, "maps/pressure", H5P_DEFAULT);
    hid_t db = H5Dopen2(fb, "maps/pressure", H5P_DEFAULT);
    CHECK(da >= 0 && db >= 0);
    /* the filter pipeline: deflate at AR_DEFLATE, Fletcher32 */
    char fla[512], flb[512], want[128];
    filters_of(da, fla, sizeof fla);
    filters_of(db, flb, sizeof flb);
    CHECK(strcmp(fla, flb) == 0);
    hid_t p = H5Dget_create_plist(db);
    CHECK(H5Pget_nfilters(p) == 2);
    hsize_t chunk[3] = {0, 0, 0};
    CHECK(H5Pget_chunk(p, 3, chunk) == 3);
    CHECK(chunk[0] == 1 && chunk[1] == g->nv && chunk[2] == g->nu);
    H5Pclose(p);
    snprintf(want, sizeof want, "%d:1:%d,;%d:", H5Z_FILTER_DEFLATE,
             AR_DEFLATE, H5Z_FILTER_FLETCHER32);
    CHECK(strncmp(flb, want, strlen(want)) == 0);
    /* the values, bit for bit, and the input's */
    hid_t s = H5Dget_space(db);
    hsize_t dims[3] = {0, 0, 0};
    H5Sget_simple_extent_dims(s, dims, NULL);
    H5Sclose(s);
    CHECK(dims[0] == (hsize_t)n_maps && dims[1] == g->nv && dims[2] == g->nu);
    float *a = malloc((size_t)n_maps * n * sizeof *a);
    float *b = malloc((size_t)n_maps * n * sizeof *b);
    float *in = malloc(n * sizeof *in);
    CHECK(H5Dread(da, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, a) >= 0);
    CHECK(H5Dread(db, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, b) >= 0);
    CHECK(memcmp(a, b, (size_t)n_maps * n * sizeof *a) == 0);
    int same_input = 1;
    for (int k = 0; k < n_maps; k++) {
        fill(in, n, k);
        same_input &= memcmp(in, b + (size_t)k * n, n * sizeof *in) == 0;
    }
    CHECK(same_input);
    /* the stored chunks: every filter applied (mask 0), a zlib stream of
     * the map's own bytes then 4 bytes of checksum, and no larger than
     * zlib's at the same level give or take a tenth */
    size_t cap = n * sizeof(float) * 2 + 1024;
    unsigned char *ca = malloc(cap), *cb = malloc(cap);
    int chunks_ok = 1;
    double bytes_a = 0, bytes_b = 0;
    for (int k = 0; k < n_maps; k++) {
        hsize_t off[3] = {(hsize_t)k, 0, 0}, sa = 0, sb = 0;
        uint32_t ma = 1, mb = 1;
        uLongf got = (uLongf)cap;
        fill(in, n, k);
        if (H5Dget_chunk_storage_size(da, off, &sa) < 0 ||
            H5Dget_chunk_storage_size(db, off, &sb) < 0 || sb < 6 ||
            sa > cap || sb > cap ||
            H5Dread_chunk(da, H5P_DEFAULT, off, &ma, ca) < 0 ||
            H5Dread_chunk(db, H5P_DEFAULT, off, &mb, cb) < 0 || ma != 0 ||
            mb != 0 ||
            uncompress(ca, &got, cb, (uLong)(sb - 4)) != Z_OK ||
            got != n * sizeof(float) || memcmp(ca, in, got) != 0)
            chunks_ok = 0;
        bytes_a += (double)sa;
        bytes_b += (double)sb;
    }
    CHECK(chunks_ok);
    CHECK(bytes_b <= 1.1 * bytes_a);
    free(ca);
    free(cb);
    free(a);
    free(b);
    free(in);
    H5Dclose(da);
    H5Dclose(db);
    H5Fclose(fa);
    H5Fclose(fb);
}

static void both_ways(const struct map_grid *g, int n_maps, const char *tag)
{
    char plain[64], zipped[64];
    snprintf(plain, sizeof plain, "plain-%s.h5", tag);
    snprintf(zipped, sizeof zipped, "zip-%s.h5", tag);
    const char *pa = path_in(plain), *pb = path_in(zipped);
    struct ar_zip *z = ar_zip_new();
    CHECK(z != NULL); /* threads start and the machine is little-endian */
    if (z == NULL)
        return;
    write_maps(pa, NULL, g, n_maps);
    write_maps(pb, z, g, n_maps);
    ar_zip_free(z);
    compare(pa, pb, g, n_maps);
}

static void test_small_grid(void)
{
    struct map_grid g = {-0.2, 0.01, 4, 0, 0.02, 3};
    both_ways(&g, 5, "small");
}

static void test_large_grid(void)
{
    /* 250 x 160 float32 = 160 000 bytes a map, more than AR_ROWS * 8 */
    struct map_grid g = {-0.4, 0.005, 160, 0, 0.002, 250};
    both_ways(&g, 13, "large");
}

static void test_5mm_grid(void)
{
    /* the default 5 mm grid of the economy seat: 100 x 88 */
    struct map_grid g = {-0.22, 0.005, 88, 0, 0.005, 100};
    both_ways(&g, 40, "5mm");
}

/* Through the archive (fmt_archive_put_map, its threads) and back through
 * the project's reader, with map-sized and column-sized chunks sharing
 * the slots. */
static void test_archive_reader(void)
{
    struct err e = ERR_INIT;
    struct fmt_archive *ar;
    struct fmt_archive_info info = {"test", "0", "", 0, NULL};
    const char *p = path_in("reader.h5");
    struct map_grid g = {-0.4, 0.005, 160, 0, 0.002, 250};
    size_t n = g.nu * g.nv;
    int n_maps = 9;
    float *cells = malloc(n * sizeof *cells), *back = malloc(n * sizeof *back);
    CHECK(fmt_archive_create(&ar, p, &info, &e) == 0);
    for (int k = 0; k < n_maps; k++) {
        char id[32];
        snprintf(id, sizeof id, "c%03d", k);
        fill(cells, n, k);
        CHECK(fmt_archive_put_map(ar, id, &g, cells, &e) == 0);
    }
    CHECK(fmt_archive_commit(ar, &e) == 0);
    struct fmt_archive_reader *rd;
    CHECK(fmt_archive_open(&rd, p, &e) == 0);
    CHECK(fmt_archive_map_count(rd) == (size_t)n_maps);
    int same = 1;
    for (int k = 0; k < n_maps; k++) {
        char id[16], want[16];
        struct map_grid gb;
        snprintf(want, sizeof want, "c%03d", k);
        fill(cells, n, k);
        if (fmt_archive_map_read(rd, (size_t)k, id, sizeof id, &gb, back,
                                 &e) != 0 ||
            strcmp(id, want) != 0 || gb.nu != g.nu || gb.nv != g.nv ||
            memcmp(cells, back, n * sizeof *back) != 0)
            same = 0;
    }
    CHECK(same);
    fmt_archive_close(rd);
    free(cells);
    free(back);
}

int main(void)
{
    if (temp_dir_make("test_map_zip") != 0)
        return 1;
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    RUN(test_small_grid());
    RUN(test_large_grid());
    RUN(test_5mm_grid());
    RUN(test_archive_reader());
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    (void)system(cmd);
    return check_done();
}

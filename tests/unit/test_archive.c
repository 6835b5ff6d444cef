/* test_archive.c - the HDF5 archive (formats/archive.h): round trip of
 * records and comments, typed columns and their units, missing values,
 * text with commas and quotes, unknown kinds, header changes, the struct
 * fast path against the text path, maps and frames, the temporary name,
 * and damaged files. */
#include <hdf5.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <zlib.h>

#include "archive.h"
#include "check.h"
#include "tmpdir_util.h"
#include "schema.h"
#include "stream.h"

static int exists(const char *p)
{
    return access(p, F_OK) == 0;
}

/* Write every record of text into a new archive at path; 0 or the error. */
static int stream_to_archive(const char *text, const char *path,
                             struct err *e)
{
    FILE *f = fmemopen((void *)text, strlen(text), "r");
    struct fmt_reader *rd = NULL;
    struct fmt_archive *ar = NULL;
    struct fmt_archive_info info = {"test_archive", "0", "test", 0, NULL};
    int rc = fmt_reader_open(&rd, f, "<mem>", e);
    if (rc == 0)
        rc = fmt_archive_create(&ar, path, &info, e);
    const struct fmt_record *rec;
    int r = 0;
    while (rc == 0 && (r = fmt_reader_next(rd, &rec, e)) == 1)
        rc = fmt_archive_put_record(ar, rec, e);
    if (rc == 0 && r < 0)
        rc = e->code;
    if (ar != NULL) {
        if (rc == 0)
            rc = fmt_archive_commit(ar, e);
        else
            fmt_archive_abort(ar);
    }
    fmt_reader_close(rd);
    fclose(f);
    return rc;
}

/* The archive at path printed as a stream into buf (size n). */
static int archive_to_text(const char *path, char *buf, size_t n,
                           struct err *e)
{
    FILE *f = fmemopen(buf, n, "w");
    struct fmt_archive_reader *rd = NULL;
    struct fmt_writer *wr = NULL;
    int rc = fmt_archive_open(&rd, path, e);
    if (rc == 0)
        rc = fmt_writer_open(&wr, f, "<mem>", e);
    const struct fmt_record *rec;
    int r = 0;
    while (rc == 0 && (r = fmt_archive_next(rd, &rec, e)) == 1)
        rc = fmt_writer_record(wr, rec, e);
    if (rc == 0 && r < 0)
        rc = e->code;
    if (wr != NULL)
        fmt_writer_flush(wr, e);
    fmt_writer_close(wr);
    fmt_archive_close(rd);
    fclose(f);
    return rc;
}

/* Two fields are equal as text, or (both numbers) as doubles. */
static int field_same(const char *a, const char *b)
{
    if (a == NULL || b == NULL)
        return a == b;
    if (strcmp(a, b) == 0)
        return 1;
    char *ea, *eb;
    double x = strtod(a, &ea), y = strtod(b, &eb);
    return *ea == '\0' && *eb == '\0' && ea != a && eb != b && x == y;
}

/* Record-for-record comparison of two streams. */
static int streams_same(const char *s1, const char *s2)
{
    FILE *f1 = fmemopen((void *)s1, strlen(s1), "r");
    FILE *f2 = fmemopen((void *)s2, strlen(s2), "r");
    struct fmt_reader *r1, *r2;
    struct err e = ERR_INIT;
    fmt_reader_open(&r1, f1, "a", &e);
    fmt_reader_open(&r2, f2, "b", &e);
    int same = 1, n1, n2;
    const struct fmt_record *a, *b;
    for (;;) {
        n1 = fmt_reader_next(r1, &a, &e);
        n2 = fmt_reader_next(r2, &b, &e);
        if (n1 != 1 || n2 != 1)
            break;
        if (a->is_comment != b->is_comment) {
            same = 0;
            break;
        }
        if (a->is_comment) {
            same &= strcmp(a->comment, b->comment) == 0;
            continue;
        }
        same &= strcmp(a->kind, b->kind) == 0 && a->n_fields == b->n_fields;
        for (size_t i = 0; same && i < a->n_fields; i++)
            same &= strcmp(a->header->cols[i], b->header->cols[i]) == 0 &&
                    field_same(a->fields[i], b->fields[i]);
        if (!same)
            break;
    }
    same &= n1 == 0 && n2 == 0;
    fmt_reader_close(r1);
    fmt_reader_close(r2);
    fclose(f1);
    fclose(f2);
    return same;
}

static const char sample[] =
    "## seat-segment 0.1.0 --recline 110\n"
    "#case,id,posture,recline_deg,stature_m,mass_kg,tilt,friction,seat\n"
    "case,c1,normal,110,1.75,85.0,0.5,0.3,eco\n"
    "#segment,case,seg,name,mass_kg,length_m,x0_m,z0_m,x1_m,z1_m,"
    "joint_deg,com_m,contact,note\n"
    "segment,c1,4,pelvis,12.5,0.2,0.1,-0,1e-300,0.2,10,0.1,1,\"a, \"\"b\"\"\"\n"
    "segment,c1,5,lumbar,1.50,0.2,0.1,0,0.15,0.2,,0.1,0,\n"
    "#mystery,x,y\n"
    "mystery,\"1,2\",\n"
    "## second comment, with a comma\n"
    "#segment,case,seg,name,mass_kg,length_m,x0_m,z0_m,x1_m,z1_m,"
    "joint_deg,com_m,contact,lateral_m\n"
    "segment,c1,6,thoracic2,3,0.1,0,0,0,0,0,0,0,0.25\n"
    "case,c2,erected,1e2,1.75,85,0.5,0.3,eco\n"
    "mystery,,tail\n";

static void test_round_trip(void)
{
    struct err e = ERR_INIT;
    const char *p = path_in("rt.h5");
    char out[8192];
    CHECK(stream_to_archive(sample, p, &e) == 0);
    CHECK(archive_to_text(p, out, sizeof out, &e) == 0);
    CHECK(streams_same(sample, out));
    /* byte-identical on the second pass: the archive's own form is stable */
    char out2[8192];
    CHECK(stream_to_archive(out, path_in("rt2.h5"), &e) == 0);
    CHECK(archive_to_text(path_in("rt2.h5"), out2, sizeof out2, &e) == 0);
    CHECK(strcmp(out, out2) == 0);
    /* what was written differently comes back in the shortest form */
    CHECK(strstr(out, "lumbar,1.5,") != NULL);
    CHECK(strstr(out, "case,c2,erected,100,") != NULL);
    /* -0 keeps its sign; 1e-300 reads back to the same double */
    CHECK(strstr(out, "pelvis,12.5,0.2,0.1,-0,1e-300,") != NULL);
    /* the field with a comma and quotes is quoted again */
    CHECK(strstr(out, "\"a, \"\"b\"\"\"") != NULL);
    CHECK(strstr(out, "## second comment, with a comma\n") != NULL);
}

static int attr_text(hid_t loc, const char *obj, const char *name, char *buf,
                     size_t n)
{
    hid_t a = H5Aopen_by_name(loc, obj, name, H5P_DEFAULT, H5P_DEFAULT);
    if (a < 0)
        return -1;
    hid_t t = H5Aget_type(a);
    int rc = -1;
    if (H5Tis_variable_str(t) > 0) {
        char *s = NULL;
        if (H5Aread(a, t, &s) >= 0 && s) {
            snprintf(buf, n, "%s", s);
            H5free_memory(s);
            rc = 0;
        }
    }
    H5Tclose(t);
    H5Aclose(a);
    return rc;
}

static void test_units_and_layout(void)
{
    struct err e = ERR_INIT;
    const char *p = path_in("rt.h5");
    hid_t f = H5Fopen(p, H5F_ACC_RDONLY, H5P_DEFAULT);
    CHECK(f >= 0);
    char u[64] = "";
    CHECK(attr_text(f, "records/segment/mass_kg", "units", u, sizeof u) == 0 &&
          strcmp(u, "kg") == 0);
    CHECK(attr_text(f, "records/case/recline_deg", "units", u, sizeof u) == 0 &&
          strcmp(u, "degree") == 0);
    CHECK(attr_text(f, "records/segment/seg", "units", u, sizeof u) == 0 &&
          strcmp(u, "1") == 0);
    /* text has no unit; a column of an unknown kind is text */
    CHECK(H5Aexists_by_name(f, "records/segment/name", "units",
                            H5P_DEFAULT) == 0);
    hid_t d = H5Dopen2(f, "records/mystery/x", H5P_DEFAULT);
    hid_t t = H5Dget_type(d);
    CHECK(H5Tget_class(t) == H5T_STRING);
    H5Tclose(t);
    H5Dclose(d);
    /* a numeric column: float64, chunked, deflated and checksummed (no
     * shuffle: README, "Benchmark") */
    d = H5Dopen2(f, "records/segment/mass_kg", H5P_DEFAULT);
    t = H5Dget_type(d);
    CHECK(H5Tget_class(t) == H5T_FLOAT && H5Tget_size(t) == 8);
    hid_t dcpl = H5Dget_create_plist(d);
    CHECK(H5Pget_layout(dcpl) == H5D_CHUNKED);
    int deflate = 0, shuffle = 0, fletcher = 0;
    for (int i = 0; i < H5Pget_nfilters(dcpl); i++) {
        unsigned flags, cd[4];
        size_t ncd = 4;
        H5Z_filter_t fl = H5Pget_filter2(dcpl, (unsigned)i, &flags, &ncd, cd,
                                         0, NULL, NULL);
        deflate |= fl == H5Z_FILTER_DEFLATE;
        shuffle |= fl == H5Z_FILTER_SHUFFLE;
        fletcher |= fl == H5Z_FILTER_FLETCHER32;
    }
    CHECK(deflate && fletcher && !shuffle);
    /* three segment rows: the second header's lateral_m is NaN (missing)
     * for the first two, and note missing for the third */
    hsize_t dims = 0;
    hid_t s = H5Dget_space(d);
    H5Sget_simple_extent_dims(s, &dims, NULL);
    CHECK(dims == 3);
    H5Sclose(s);
    H5Pclose(dcpl);
    H5Tclose(t);
    H5Dclose(d);
    double extra[3];
    d = H5Dopen2(f, "records/segment/lateral_m", H5P_DEFAULT);
    CHECK(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                  extra) >= 0);
    CHECK(isnan(extra[0]) && isnan(extra[1]) && extra[2] == 0.25);
    H5Dclose(d);
    /* the root attributes */
    CHECK(attr_text(f, ".", "format", u, sizeof u) == 0 &&
          strcmp(u, "seatsim-archive") == 0);
    CHECK(attr_text(f, ".", "created", u, sizeof u) == 0 &&
          strlen(u) == 20 && u[10] == 'T' && u[19] == 'Z');
    CHECK(H5Aexists(f, "format_version") > 0);
    H5Fclose(f);
    (void)e;
}

static void test_bad_numbers(void)
{
    static const char *const bad[] = {"abc", "nan", "inf", "-inf", "1e999",
                                      "1.5x", "0x"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        char text[512];
        snprintf(text, sizeof text,
                 "#case,id,posture,recline_deg,stature_m,mass_kg,tilt,"
                 "friction,seat\ncase,c1,normal,%s,1.75,85,0.5,0.3,eco\n",
                 bad[i]);
        struct err e = ERR_INIT;
        const char *p = path_in("bad.h5");
        CHECK(stream_to_archive(text, p, &e) == ERR_DATA);
        CHECK(e.line == 2);
        CHECK(strstr(e.msg, "recline_deg") != NULL);
        CHECK(!exists(p));
    }
    /* an integer column takes integers only */
    struct err e = ERR_INIT;
    CHECK(stream_to_archive("#force,case,seg,contact,delta_deg,fn_N,ft_N,"
                            "ff_N,fd_N\nforce,c,4.5,1,0,0,0,0,0\n",
                            path_in("bad.h5"), &e) == ERR_DATA);
    /* a required column missing from a known kind's header */
    err_clear(&e);
    CHECK(stream_to_archive("#case,id,posture\ncase,c1,normal\n",
                            path_in("bad.h5"), &e) == ERR_DATA);
    CHECK(strstr(e.msg, "required") != NULL);
    /* an unknown kind takes anything */
    err_clear(&e);
    CHECK(stream_to_archive("#other,recline_deg\nother,nan\n",
                            path_in("ok.h5"), &e) == 0);
}

/* put_struct gives what put_record of fmt_schema_write's text gives. */
static void test_struct_path(void)
{
    struct err e = ERR_INIT;
    struct seat_segment g = {5, 1.25, 0.2, 0.1, -0.0, 1.0 / 3, 0.2, NAN,
                             0.1, 1, 0.05, 0.3, 0.1, 0.12, NAN};
    struct seat_ellipse el = {4, 'L', 0.05, 0.1, 0, 20, 10, 12, 0.8, 0.03,
                              0.02, 3000, 1e5, 2e5, 0};
    struct seat_case c = {"c7", "normal", "", "eco", 120, 1.75, 85, NAN, NAN,
                          0.5, 0.3};
    c.sitting_height_m = c.hip_breadth_m = NAN; /* not measured */
    c.buttock_popliteal_m = c.popliteal_height_m = NAN;
    /* via text */
    char text[4096];
    FILE *f = fmemopen(text, sizeof text, "w");
    struct fmt_writer *wr;
    fmt_writer_open(&wr, f, "<mem>", &e);
    fmt_schema_write(wr, &fmt_case_schema, NULL, &c, 0, NULL, NULL, &e);
    fmt_schema_write(wr, &fmt_segment_schema, "c7", &g, 0, NULL, NULL, &e);
    fmt_schema_write(wr, &fmt_ellipse_schema, "c7", &el, 0, NULL, NULL, &e);
    fmt_writer_flush(wr, &e);
    fmt_writer_close(wr);
    fclose(f);
    CHECK(stream_to_archive(text, path_in("a.h5"), &e) == 0);
    /* via structs */
    struct fmt_archive *ar;
    struct fmt_archive_info info = {"test", "0", "", 0, NULL};
    CHECK(fmt_archive_create(&ar, path_in("b.h5"), &info, &e) == 0);
    CHECK(fmt_archive_put_struct(ar, &fmt_case_schema, NULL, &c, &e) == 0);
    CHECK(fmt_archive_put_struct(ar, &fmt_segment_schema, "c7", &g, &e) == 0);
    CHECK(fmt_archive_put_struct(ar, &fmt_ellipse_schema, "c7", &el, &e) == 0);
    /* an infinite double is a data error, and leaves the columns aligned */
    struct seat_segment bad = g;
    bad.length_m = INFINITY;
    CHECK(fmt_archive_put_struct(ar, &fmt_segment_schema, "c7", &bad, &e) ==
          ERR_DATA);
    CHECK(fmt_archive_commit(ar, &e) == 0);
    char a[4096], b[4096];
    CHECK(archive_to_text(path_in("a.h5"), a, sizeof a, &e) == 0);
    CHECK(archive_to_text(path_in("b.h5"), b, sizeof b, &e) == 0);
    CHECK(strcmp(a, b) == 0);
    /* NaN is missing: an empty field; the empty body string too */
    CHECK(strstr(b, "case,c7,normal,120,1.75,85,0.5,0.3,eco,,,,,,,,\n") != NULL);
    CHECK(strstr(b, ",L,") != NULL);
}

/* Strings that grow after the first flush widen the dataset. */
static void test_long_and_many(void)
{
    struct err e = ERR_INIT;
    struct fmt_archive *ar;
    struct fmt_archive_info info = {"test", "0", "", 0, NULL};
    const char *p = path_in("many.h5");
    CHECK(fmt_archive_create(&ar, p, &info, &e) == 0);
    static const char *const cols[] = {"s", "n"};
    struct fmt_header h = {"kind", 2, (char **)cols};
    char s[3000], n[32];
    const char *fields[2] = {s, n};
    struct fmt_record rec = {0, NULL, "kind", 2, (char **)fields, &h, 1};
    long total = 70000 * 2 + 5;
    int ok = 1;
    for (long i = 0; i < total; i++) {
        size_t len = i == 100000 ? 2999 : (size_t)(i % 7);
        memset(s, 'a' + (int)(i % 26), len);
        s[len] = '\0';
        fields[0] = len ? s : NULL;
        snprintf(n, sizeof n, "%ld", i);
        ok &= fmt_archive_put_record(ar, &rec, &e) == 0;
    }
    CHECK(ok);
    CHECK(fmt_archive_commit(ar, &e) == 0);
    struct fmt_archive_reader *rd;
    CHECK(fmt_archive_open(&rd, p, &e) == 0);
    const struct fmt_record *r;
    long i = 0;
    ok = 1;
    while (fmt_archive_next(rd, &r, &e) == 1) {
        size_t len = i == 100000 ? 2999 : (size_t)(i % 7);
        snprintf(n, sizeof n, "%ld", i);
        ok &= (len == 0 ? r->fields[0] == NULL
                        : strlen(r->fields[0]) == len &&
                              r->fields[0][0] == 'a' + (int)(i % 26)) &&
              strcmp(r->fields[1], n) == 0 && r->line == i + 1;
        i++;
    }
    CHECK(ok);
    CHECK(i == total);
    fmt_archive_close(rd);
}

/* Many rows through the struct path: whole chunks compressed in threads
 * and written directly, then the partial last one; every value comes back
 * (each is a function of its row, so it is known without the program). */
static void test_many_structs(void)
{
    struct err e = ERR_INIT;
    struct fmt_archive *ar;
    struct fmt_archive_info info = {"test", "0", "", 0, NULL};
    const char *p = path_in("structs.h5");
    long n = 3 * 16384 + 7;
    CHECK(fmt_archive_create(&ar, p, &info, &e) == 0);
    int ok = 1;
    for (long i = 0; i < n; i++) {
        struct seat_force f = {(int)(i % 9) + 1, (int)(i & 1), 0, i * 0.5,
                               i / 3.0, -(double)i, NAN, 1e300, 0, 0};
        char id[32];
        snprintf(id, sizeof id, "c%ld", i / 9);
        ok &= fmt_archive_put_struct(ar, &fmt_force_schema, id, &f, &e) == 0;
        if (i % 1000 == 0)
            ok &= fmt_archive_put_record(ar, &(struct fmt_record){1, "c", 0,
                                                                  0, 0, 0, 0},
                                         &e) == 0;
    }
    CHECK(ok);
    CHECK(fmt_archive_commit(ar, &e) == 0);
    struct fmt_archive_reader *rd;
    CHECK(fmt_archive_open(&rd, p, &e) == 0);
    const struct fmt_record *r;
    long i = 0, comments = 0;
    ok = 1;
    while (fmt_archive_next(rd, &r, &e) == 1) {
        if (r->is_comment) {
            comments++;
            ok &= strcmp(r->comment, "c") == 0;
            continue;
        }
        char want[32];
        ok &= atoi(r->fields[1]) == (int)(i % 9) + 1;
        ok &= strtod(r->fields[4], NULL) == i * 0.5;
        ok &= strtod(r->fields[5], NULL) == i / 3.0;
        ok &= strtod(r->fields[6], NULL) == -(double)i;
        ok &= r->fields[7] == NULL; /* NaN: missing */
        ok &= strcmp(r->fields[8], "1e+300") == 0;
        snprintf(want, sizeof want, "c%ld", i / 9);
        ok &= strcmp(r->fields[0], want) == 0;
        i++;
    }
    CHECK(ok);
    CHECK(i == n);
    CHECK(comments == (n + 999) / 1000);
    fmt_archive_close(rd);
}

static void test_temp_name_and_abort(void)
{
    struct err e = ERR_INIT;
    struct fmt_archive *ar;
    struct fmt_archive_info info = {"test", "0", "", 0, NULL};
    const char *p = path_in("tmp.h5");
    char tmp[600];
    snprintf(tmp, sizeof tmp, "%s/.tmp.h5.tmp.%ld", dir, (long)getpid());
    CHECK(fmt_archive_create(&ar, p, &info, &e) == 0);
    CHECK(!exists(p) && exists(tmp));
    fmt_archive_abort(ar);
    CHECK(!exists(p) && !exists(tmp));
    CHECK(fmt_archive_create(&ar, p, &info, &e) == 0);
    CHECK(fmt_archive_commit(ar, &e) == 0);
    CHECK(exists(p) && !exists(tmp));
    /* an archive with nothing in it reads back as nothing */
    struct fmt_archive_reader *rd;
    const struct fmt_record *r;
    CHECK(fmt_archive_open(&rd, p, &e) == 0);
    CHECK(fmt_archive_next(rd, &r, &e) == 0);
    CHECK(fmt_archive_map_count(rd) == 0);
    fmt_archive_close(rd);
    /* a folder that does not exist */
    err_clear(&e);
    CHECK(fmt_archive_create(&ar, "/nonexistent/dir/x.h5", &info, &e) ==
          ERR_CANTCREAT);
}

static void test_checksums(void)
{
    /* CRC-32 of "123456789" is 0xCBF43926, the standard check value */
    const char *in = path_in("input.csv");
    FILE *f = fopen(in, "w");
    fputs("123456789", f);
    fclose(f);
    const char *inputs[] = {in};
    struct fmt_archive_info info = {"test", "0", "test -x", 1, inputs};
    struct fmt_archive *ar;
    struct err e = ERR_INIT;
    const char *p = path_in("crc.h5");
    CHECK(fmt_archive_create(&ar, p, &info, &e) == 0);
    CHECK(fmt_archive_commit(ar, &e) == 0);
    hid_t h = H5Fopen(p, H5F_ACC_RDONLY, H5P_DEFAULT);
    unsigned crc = 0;
    hid_t a = H5Aopen(h, "input_crc32", H5P_DEFAULT);
    CHECK(a >= 0 && H5Aread(a, H5T_NATIVE_UINT, &crc) >= 0);
    CHECK(crc == 0xCBF43926u);
    H5Aclose(a);
    char cl[64];
    CHECK(attr_text(h, ".", "command_line", cl, sizeof cl) == 0 &&
          strcmp(cl, "test -x") == 0);
    H5Fclose(h);
    /* a missing input is ERR_NOINPUT at create */
    const char *missing[] = {path_in("nope.csv")};
    struct fmt_archive_info bad = {"test", "0", "", 1, missing};
    CHECK(fmt_archive_create(&ar, p, &bad, &e) == ERR_NOINPUT);
}

static void test_maps_and_frames(void)
{
    struct err e = ERR_INIT;
    struct fmt_archive *ar;
    struct fmt_archive_info info = {"test", "0", "", 0, NULL};
    const char *p = path_in("maps.h5");
    struct map_grid g = {-0.2, 0.01, 4, 0, 0.02, 3};
    float cells[12], back[12];
    CHECK(fmt_archive_create(&ar, p, &info, &e) == 0);
    for (int m = 0; m < 3; m++) {
        for (int i = 0; i < 12; i++)
            cells[i] = (float)(m * 100 + i);
        char id[32];
        snprintf(id, sizeof id, "c%d", m);
        CHECK(fmt_archive_put_map(ar, id, &g, cells, &e) == 0);
    }
    struct map_grid other = g;
    other.nu = 5;
    CHECK(fmt_archive_put_map(ar, "cx", &other, cells, &e) == ERR_DATA);
    float fr[6] = {1, 2, NAN, 4, 5, 6};
    struct fmt_archive_frame frame = {"/data/run1.csv", 7, "", 2, 3, -0.1,
                                      0, 0.05, 0.05, "mmHg", fr};
    CHECK(fmt_archive_put_frame(ar, &frame, &e) == 0);
    frame.frame = 8;
    CHECK(fmt_archive_put_frame(ar, &frame, &e) == 0);
    CHECK(fmt_archive_commit(ar, &e) == 0);
    struct fmt_archive_reader *rd;
    CHECK(fmt_archive_open(&rd, p, &e) == 0);
    CHECK(fmt_archive_map_count(rd) == 3);
    char id[16];
    struct map_grid gb;
    CHECK(fmt_archive_map_read(rd, 2, id, sizeof id, &gb, NULL, &e) == 0);
    CHECK(strcmp(id, "c2") == 0);
    CHECK(gb.nu == 4 && gb.nv == 3 && gb.u0_m == -0.2 && gb.dv_m == 0.02);
    CHECK(fmt_archive_map_read(rd, 2, id, sizeof id, &gb, back, &e) == 0);
    CHECK(back[0] == 200 && back[11] == 211);
    fmt_archive_close(rd);
    hid_t h = H5Fopen(p, H5F_ACC_RDONLY, H5P_DEFAULT);
    hid_t d = H5Dopen2(h, "sensor/run1.csv/frames", H5P_DEFAULT);
    CHECK(d >= 0);
    hid_t s = H5Dget_space(d);
    hsize_t dims[3];
    CHECK(H5Sget_simple_extent_ndims(s) == 3);
    H5Sget_simple_extent_dims(s, dims, NULL);
    CHECK(dims[0] == 2 && dims[1] == 2 && dims[2] == 3);
    H5Sclose(s);
    H5Dclose(d);
    long long nums[2];
    d = H5Dopen2(h, "sensor/run1.csv/frame", H5P_DEFAULT);
    CHECK(H5Dread(d, H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                  nums) >= 0 && nums[0] == 7 && nums[1] == 8);
    H5Dclose(d);
    H5Fclose(h);
}

static void test_damaged(void)
{
    struct err e = ERR_INIT;
    struct fmt_archive_reader *rd = NULL;
    /* not HDF5 at all */
    const char *p = path_in("text.h5");
    FILE *f = fopen(p, "w");
    fputs("#case,id\n", f);
    fclose(f);
    CHECK(fmt_archive_open(&rd, p, &e) == ERR_DATA);
    CHECK(strcmp(e.file, p) == 0);
    /* truncated to half */
    const char *src = path_in("rt.h5"), *half = path_in("half.h5");
    f = fopen(src, "rb");
    static char buf[1 << 20];
    size_t n = fread(buf, 1, sizeof buf, f);
    fclose(f);
    f = fopen(half, "wb");
    fwrite(buf, 1, n / 2, f);
    fclose(f);
    err_clear(&e);
    int rc = fmt_archive_open(&rd, half, &e);
    if (rc == 0) { /* the damage may only show when reading */
        const struct fmt_record *r;
        int k;
        while ((k = fmt_archive_next(rd, &r, &e)) == 1)
            ;
        rc = k < 0 ? e.code : 0;
        fmt_archive_close(rd);
    }
    CHECK(rc == ERR_DATA);
    /* HDF5, but not ours */
    const char *other = path_in("other.h5");
    hid_t h = H5Fcreate(other, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    H5Fclose(h);
    err_clear(&e);
    CHECK(fmt_archive_open(&rd, other, &e) == ERR_DATA);
    CHECK(strstr(e.msg, "not a seatsim archive") != NULL);
}

int main(void)
{
    if (temp_dir_make("test_archive") != 0)
        return 1;
    char cmd[600];
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    RUN(test_round_trip());
    RUN(test_units_and_layout());
    RUN(test_bad_numbers());
    RUN(test_struct_path());
    RUN(test_long_and_many());
    RUN(test_many_structs());
    RUN(test_temp_name_and_abort());
    RUN(test_checksums());
    RUN(test_maps_and_frames());
    RUN(test_damaged());
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    (void)system(cmd);
    return check_done();
}

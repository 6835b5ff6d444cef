/* test_gnuplot.c - the gnuplot runner (formats/gnuplot.h): the PNG
 * completeness check on a PNG built here with zlib (independently of
 * gnuplot) and on one gnuplot drew, cut at every length; strings quoted
 * as data; hostile titles and TMPDIR never run a command; a failing
 * script leaves nothing at the final name and no temporary anywhere. */
#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include "check.h"
#include "gnuplot.h"
#include "palette.h"
#include "png_check.h"

static char work[] = "/tmp/test_gnuplot-XXXXXX";

static size_t put_chunk(unsigned char *at, const char *type,
                        const unsigned char *data, uint32_t len)
{
    at[0] = (unsigned char)(len >> 24);
    at[1] = (unsigned char)(len >> 16);
    at[2] = (unsigned char)(len >> 8);
    at[3] = (unsigned char)len;
    memcpy(at + 4, type, 4);
    if (len > 0)
        memcpy(at + 8, data, len);
    uLong crc = crc32(crc32(0L, Z_NULL, 0), at + 4, len + 4);
    for (int i = 0; i < 4; i++)
        at[8 + len + i] = (unsigned char)(crc >> (24 - 8 * i));
    return 12 + len;
}

/* A 2x2 grey PNG by the PNG specification: signature, IHDR, IDAT, IEND. */
static size_t tiny_png(unsigned char *png)
{
    static const unsigned char sig[8] = {0x89, 'P', 'N', 'G',
                                         '\r', '\n', 0x1a, '\n'};
    static const unsigned char ihdr[13] = {0, 0, 0, 2, 0, 0, 0, 2,
                                           8, 0, 0, 0, 0};
    unsigned char raw[6] = {0, 0x00, 0xff, 0, 0xff, 0x00}, z[64];
    uLongf zn = sizeof z;
    CHECK(compress(z, &zn, raw, sizeof raw) == Z_OK);
    size_t n = 8;
    memcpy(png, sig, 8);
    n += put_chunk(png + n, "IHDR", ihdr, 13);
    n += put_chunk(png + n, "IDAT", z, (uint32_t)zn);
    n += put_chunk(png + n, "IEND", NULL, 0);
    return n;
}

static void check_built_png(void)
{
    unsigned char png[256];
    struct err e = ERR_INIT;
    size_t n = tiny_png(png);
    CHECK(fmt_png_check(png, n, &e) == 0);
    /* the IEND chunk is always these 12 bytes */
    CHECK(memcmp(png + n - 12, "\0\0\0\0IEND\xae\x42\x60\x82", 12) == 0);
    int cut_ok = 1;
    for (size_t k = 0; k < n; k++)
        if (fmt_png_check(png, k, &e) != ERR_IO)
            cut_ok = 0;
    CHECK(cut_ok);
    CHECK(strstr(e.msg, "truncated") != NULL);
    png[8 + 25 + 8 + 1] ^= 1; /* a bit of IDAT's data */
    CHECK(fmt_png_check(png, n, &e) == ERR_IO);
    CHECK(strstr(e.msg, "IDAT") && strstr(e.msg, "CRC"));
    png[8 + 25 + 8 + 1] ^= 1;
    png[n] = 0; /* a byte after IEND */
    CHECK(fmt_png_check(png, n + 1, &e) == ERR_IO);
    png[1] = 'Q';
    CHECK(fmt_png_check(png, n, &e) == ERR_IO);
    CHECK(strstr(e.msg, "signature") != NULL);
}

static void quoting(void)
{
    char buf[256] = "";
    FILE *f = fmemopen(buf, sizeof buf, "w");
    fmt_gp_str(f, "it's `id` @x\nsystem(\"id\")\t\\");
    fputc(' ', f);
    fmt_gp_str(f, NULL);
    fputc(' ', f);
    fmt_gp_str(f, "''a'");
    fclose(f);
    CHECK(strcmp(buf, "'it'.sprintf('%c',39).'s `id` @x system(\"id\") \\' "
                      "'' sprintf('%c',39).sprintf('%c',39).'a'."
                      "sprintf('%c',39)") == 0);
}

static int exists(const char *path)
{
    struct stat sb;
    return stat(path, &sb) == 0;
}

static size_t count_in(const char *dir)
{
    size_t n = 0;
    DIR *d = opendir(dir);
    for (struct dirent *de; d && (de = readdir(d)) != NULL;)
        n += strcmp(de->d_name, ".") != 0 && strcmp(de->d_name, "..") != 0;
    if (d)
        closedir(d);
    return d ? n : (size_t)-1;
}

/* Draw a figure titled `title` into work/png with the runner. */
static int draw(const char *title, const char *script_tail, const char *png,
                struct err *e)
{
    struct fmt_gp g;
    char path[512], dir[FMT_GP_DIR_LEN];
    snprintf(path, sizeof path, "%s/%s", work, png);
    int rc = fmt_gp_open(&g, "t", 300, 200, e);
    if (rc == 0) {
        FILE *d;
        if ((rc = fmt_gp_data(&g, "t.dat", &d, e)) == 0) {
            fputs("0 0\n1 1\n", d);
            rc = fmt_gp_data_close(d, e);
        }
    }
    if (rc == 0) {
        fputs("set title ", g.script);
        fmt_gp_str(g.script, title);
        fputs("\nplot 't.dat' using 1:2 with lines title ", g.script);
        fmt_gp_str(g.script, title);
        fprintf(g.script, "\n%s", script_tail);
        rc = fmt_gp_draw(&g, path, e);
    }
    snprintf(dir, sizeof dir, "%s", g.dir);
    fmt_gp_close(&g);
    CHECK(dir[0] == '\0' || !exists(dir)); /* the folder is gone */
    return rc;
}

static void read_file(const char *path, unsigned char **buf, size_t *n)
{
    FILE *f = fopen(path, "rb");
    *buf = malloc(1 << 20);
    *n = f && *buf ? fread(*buf, 1, 1 << 20, f) : 0;
    if (f)
        fclose(f);
}

static void gnuplot_figures(void)
{
    char canary[600], title[2000], path[600], cut[600];
    struct err e = ERR_INIT;
    snprintf(canary, sizeof canary, "%s/CANARY", work);
    snprintf(title, sizeof title, "a`touch %s` b system(\"touch %s\") "
             "c' d'' e\\ f\n@g 'h''' . system(\"touch %s\") . '", canary,
             canary, canary);
    CHECK(draw(title, "", "fig.png", &e) == 0);
    CHECK(!exists(canary));
    CHECK(count_in(work) == 1); /* fig.png only */

    /* the check on a figure gnuplot drew, cut at every length */
    snprintf(path, sizeof path, "%s/fig.png", work);
    unsigned char *png;
    size_t n;
    read_file(path, &png, &n);
    CHECK(n > 100 && fmt_png_check(png, n, &e) == 0);
    int cut_ok = 1;
    for (size_t k = 0; k < n; k++)
        if (fmt_png_check(png, k, &e) != ERR_IO)
            cut_ok = 0;
    CHECK(cut_ok);
    /* and one cut file on disk, as a full disk leaves it */
    snprintf(cut, sizeof cut, "%s/cut.png", work);
    FILE *f = fopen(cut, "wb");
    CHECK(f && fwrite(png, 1, n * 5 / 6, f) == n * 5 / 6);
    if (f)
        fclose(f);
    free(png);
    read_file(cut, &png, &n);
    CHECK(fmt_png_check(png, n, &e) == ERR_IO);
    free(png);
    unlink(cut);

    /* a hostile TMPDIR: only where the private folder is made */
    char tmpdir[700];
    setenv("SEAT_CANARY", canary, 1); /* a shell would expand it */
    snprintf(tmpdir, sizeof tmpdir, "%s/t`touch $SEAT_CANARY`'x\"y", work);
    CHECK(mkdir(tmpdir, 0700) == 0);
    setenv("TMPDIR", tmpdir, 1);
    CHECK(draw("plain", "", "fig2.png", &e) == 0);
    CHECK(!exists(canary));
    CHECK(count_in(tmpdir) == 0);
    setenv("TMPDIR", "/nonexistent/dir", 1);
    CHECK(draw("plain", "", "fig3.png", &e) == ERR_IO);
    CHECK(strstr(e.msg, "temporary folder in $TMPDIR") != NULL);
    unsetenv("TMPDIR");
    rmdir(tmpdir);

    /* a script error: gnuplot's message, nothing at the final name */
    CHECK(draw("x", "plot 'no-such.dat'\n", "fig4.png", &e) ==
          ERR_INTERNAL);
    CHECK(strstr(e.msg, "no-such.dat") != NULL);
    /* a warning is a failure too: the figure would lack a curve */
    CHECK(draw("x", "plot 't.dat' using 1:2, 't.dat' using 1:5\n",
               "fig5.png", &e) == ERR_INTERNAL);
    CHECK(strstr(e.msg, "no valid points") != NULL);
    snprintf(path, sizeof path, "%s/fig4.png", work);
    CHECK(!exists(path));
    /* a name that cannot be created: 73 before gnuplot runs */
    CHECK(draw("x", "", "no/such/dir.png", &e) == ERR_CANTCREAT);
    unlink(path);
    snprintf(path, sizeof path, "%s/fig.png", work);
    unlink(path);
    snprintf(path, sizeof path, "%s/fig2.png", work);
    unlink(path);
    snprintf(path, sizeof path, "%s/fig5.png", work);
    unlink(path);
    CHECK(count_in(work) == 0);
}

static void names_refused(void)
{
    struct fmt_gp g;
    struct err e = ERR_INIT;
    CHECK(fmt_gp_open(&g, "../x", 10, 10, &e) == ERR_INTERNAL);
    fmt_gp_close(&g);
    CHECK(fmt_gp_open(&g, "ok", 10, 10, &e) == 0);
    FILE *f;
    CHECK(fmt_gp_data(&g, "a'b.dat", &f, &e) == ERR_INTERNAL && f == NULL);
    CHECK(fmt_gp_data(&g, ".hidden", &f, &e) == ERR_INTERNAL);
    fmt_gp_close(&g);
}

static void palette_ends(void)
{
    int rgb[3];
    fmt_viridis_rgb(0, rgb);
    CHECK(rgb[0] == 0x44 && rgb[1] == 0x01 && rgb[2] == 0x54);
    fmt_viridis_rgb(1, rgb);
    CHECK(rgb[0] == 0xfd && rgb[1] == 0xe7 && rgb[2] == 0x25);
    /* halfway between stops 4 and 5 is their mean */
    fmt_viridis_rgb(4.5 / 9, rgb);
    CHECK(rgb[1] == (0x82 + 0x9e) / 2);
}

int main(void)
{
    CHECK(mkdtemp(work) != NULL);
    RUN(check_built_png());
    RUN(quoting());
    RUN(names_refused());
    RUN(palette_ends());
    if (system("command -v gnuplot >/dev/null 2>&1") == 0)
        RUN(gnuplot_figures());
    else
        printf("no gnuplot: figure tests skipped\n");
    rmdir(work);
    return check_done();
}

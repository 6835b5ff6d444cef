/* gnuplot.c - the one gnuplot runner (gnuplot.h). */
#include "gnuplot.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "atomic.h"
#include "palette.h"
#include "png_check.h"

#define GP_LOG ".gnuplot-output" /* gnuplot's stdout and stderr */
#define GP_PNG_MAX ((size_t)1 << 28)
#define GP_PATH_LEN (FMT_GP_DIR_LEN + 264) /* a d_name fits */

/* A name the program chose: a letter or digit, then [A-Za-z0-9._-]. */
static int safe_name(const char *s)
{
    size_t n = strlen(s);
    if (n == 0 || n >= FMT_GP_NAME_LEN - 4 ||
        !strchr("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                "0123456789", s[0]))
        return 0;
    return strspn(s, "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                     "0123456789._-") == n;
}

/* dir/file into buf (sized GP_PATH_LEN). */
static void in_dir(char *buf, const struct fmt_gp *g, const char *file,
                   const char *ext)
{
    snprintf(buf, GP_PATH_LEN, "%s/%s%s", g->dir, file, ext);
}

/* A quote is not doubled inside the quotes: gnuplot 5.4's scanner ends a
 * string early at a doubled quote that begins it or follows another one
 * ('''a' and 'a''''b' are errors).  Nor is it written as "'": the macro
 * expander counts that quote as one more single quote and expands @NAME
 * in the text after it.  It is sprintf('%c',39), joined on with the '.'
 * operator (o'neil is 'o'.sprintf('%c',39).'neil'), so every quote on
 * the line belongs to a pair and the text stays inside single quotes. */
void fmt_gp_str(FILE *script, const char *s)
{
    int open = 0, first = 1;
    for (; s && *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '\'') {
            if (open)
                fputc('\'', script);
            fputs(first ? "sprintf('%c',39)" : ".sprintf('%c',39)", script);
            open = first = 0;
            continue;
        }
        if (!open)
            fputs(first ? "'" : ".'", script);
        open = 1;
        first = 0;
        fputc(c < 0x20 || c == 0x7f ? ' ' : c, script);
    }
    if (open)
        fputc('\'', script);
    if (first)
        fputs("''", script);
}

/* The viridis stops, zero (no pressure) white like the TUI's blank. */
static void write_palette(FILE *f)
{
    fputs("set palette defined (0 '#ffffff'", f);
    for (int k = 0; k < FMT_VIRIDIS_N; k++)
        fprintf(f, ", %.6g '#%02x%02x%02x'",
                k ? (double)k / (FMT_VIRIDIS_N - 1) : 1e-6,
                fmt_viridis[k][0], fmt_viridis[k][1], fmt_viridis[k][2]);
    fputs(")\n", f);
}

void fmt_gp_palette_viridis(FILE *script)
{
    write_palette(script);
}

int fmt_gp_open(struct fmt_gp *g, const char *name, int width_px,
                int height_px, struct err *e)
{
    memset(g, 0, sizeof *g);
    if (!safe_name(name))
        return err_set(e, ERR_INTERNAL, "figure name '%s' is not a plain "
                       "file name", name);
    snprintf(g->name, sizeof g->name, "%s", name);
    const char *base = getenv("TMPDIR");
    const char *where = base && *base ? "$TMPDIR" : "/tmp";
    base = base && *base ? base : "/tmp";
    char dir[FMT_GP_DIR_LEN];
    if (snprintf(dir, sizeof dir, "%s/seat-figure.XXXXXX", base) >=
        (int)sizeof dir)
        return err_set(e, ERR_IO, "cannot make a temporary folder in %s: "
                       "name too long", where);
    if (mkdtemp(dir) == NULL)
        return err_set(e, ERR_IO, "cannot make a temporary folder in %s: %s",
                       where, strerror(errno));
    memcpy(g->dir, dir, sizeof dir);
    char path[GP_PATH_LEN];
    in_dir(path, g, name, ".gp");
    int fd = open(path, O_WRONLY | O_CREAT | O_EXCL, 0600);
    if (fd < 0 || (g->script = fdopen(fd, "w")) == NULL) {
        int saved = errno;
        if (fd >= 0)
            close(fd);
        return err_set(e, ERR_IO, "cannot write a temporary file in %s: %s",
                       where, strerror(saved));
    }
    fprintf(g->script, "# %s.gp - run in its folder: gnuplot %s.gp draws "
            "%s.png\n", name, name, name);
    fprintf(g->script, "set terminal pngcairo noenhanced size %d,%d "
            "font 'Sans,11'\nset output '%s.png'\n", width_px, height_px,
            name);
    write_palette(g->script);
    return 0;
}

int fmt_gp_data(struct fmt_gp *g, const char *file, FILE **f, struct err *e)
{
    *f = NULL;
    if (!safe_name(file))
        return err_set(e, ERR_INTERNAL, "data file name '%s' is not a plain "
                       "file name", file);
    char path[GP_PATH_LEN];
    in_dir(path, g, file, "");
    int fd = open(path, O_WRONLY | O_CREAT | O_EXCL, 0600);
    if (fd >= 0 && (*f = fdopen(fd, "w")) != NULL)
        return 0;
    int saved = errno;
    if (fd >= 0)
        close(fd);
    return err_set(e, ERR_IO, "cannot write a temporary figure file %s: %s",
                   file, strerror(saved));
}

int fmt_gp_data_close(FILE *f, struct err *e)
{
    int bad = fflush(f) != 0 || ferror(f);
    int saved = errno;
    if (fclose(f) != 0 && !bad) {
        bad = 1;
        saved = errno;
    }
    if (bad)
        return err_set(e, ERR_IO, "cannot write a temporary figure file: %s",
                       strerror(saved));
    return 0;
}

/* What gnuplot said about the script ("NAME.gp" line N: ...): its first
 * and its last such line, else its last non-blank line; "" if nothing.
 * Returns 1 if it said anything about the script. */
static int log_message(const struct fmt_gp *g, char *msg, size_t size)
{
    char path[GP_PATH_LEN], line[256], first[256] = "", last[256] = "";
    char about[FMT_GP_NAME_LEN + 8];
    in_dir(path, g, GP_LOG, "");
    snprintf(about, sizeof about, "\"%s.gp\"", g->name);
    msg[0] = '\0';
    FILE *f = fopen(path, "r");
    if (f == NULL)
        return 0;
    while (fgets(line, sizeof line, f)) {
        line[strcspn(line, "\r\n")] = '\0';
        const char *s = line + strspn(line, " \t");
        if (strncmp(s, about, strlen(about)) == 0) {
            if (!first[0])
                snprintf(first, sizeof first, "%s", s);
            snprintf(last, sizeof last, "%s", s);
        } else if (*s && !first[0]) {
            snprintf(msg, size, "%s", s);
        }
    }
    fclose(f);
    if (!first[0])
        return 0;
    int both = strcmp(first, last) != 0;
    if (snprintf(msg, size, "%s%s%s", first, both ? "; " : "",
                 both ? last : "") >= (int)size)
        msg[size - 1] = '\0'; /* cut: the start says most */
    return 1;
}

/* Run gnuplot -d NAME.gp in the folder; 0 when it exits 0 and says
 * nothing about the script. */
static int run_gnuplot(const struct fmt_gp *g, struct err *e)
{
    char script[FMT_GP_NAME_LEN + 4], msg[512];
    snprintf(script, sizeof script, "%s.gp", g->name);
    char *argv[] = {"gnuplot", "-d", script, NULL};
    fflush(NULL);
    pid_t pid = fork();
    if (pid < 0)
        return err_set(e, ERR_INTERNAL, "cannot start gnuplot: %s",
                       strerror(errno));
    if (pid == 0) {
        int in = open("/dev/null", O_RDONLY);
        int log = chdir(g->dir) == 0
                      ? open(GP_LOG, O_WRONLY | O_CREAT | O_TRUNC, 0600) : -1;
        if (in < 0 || log < 0 || dup2(in, 0) < 0 || dup2(log, 1) < 0 ||
            dup2(log, 2) < 0)
            _exit(126);
        execvp("gnuplot", argv);
        _exit(127);
    }
    int st;
    while (waitpid(pid, &st, 0) < 0)
        if (errno != EINTR)
            return err_set(e, ERR_INTERNAL, "waiting for gnuplot: %s",
                           strerror(errno));
    int about_script = log_message(g, msg, sizeof msg);
    if (WIFEXITED(st) && WEXITSTATUS(st) == 127)
        return err_set(e, ERR_INTERNAL, "cannot run gnuplot (is the package "
                       "gnuplot-nox installed?)");
    if (!WIFEXITED(st) || WEXITSTATUS(st) != 0)
        return err_set(e, ERR_INTERNAL, "gnuplot failed (%s %d)%s%s",
                       WIFEXITED(st) ? "status" : "signal",
                       WIFEXITED(st) ? WEXITSTATUS(st) : WTERMSIG(st),
                       msg[0] ? ": " : "", msg);
    if (about_script)
        return err_set(e, ERR_INTERNAL, "gnuplot: %s", msg);
    return 0;
}

/* The figure gnuplot wrote, read whole; caller frees *png. */
static int read_figure(const struct fmt_gp *g, unsigned char **png,
                       size_t *n, struct err *e)
{
    char path[GP_PATH_LEN];
    struct stat sb;
    in_dir(path, g, g->name, ".png");
    *png = NULL;
    *n = 0;
    FILE *f = fopen(path, "rb");
    if (f == NULL)
        return err_set(e, ERR_INTERNAL, "gnuplot wrote no figure: %s",
                       strerror(errno));
    if (fstat(fileno(f), &sb) != 0 || !S_ISREG(sb.st_mode) ||
        (size_t)sb.st_size > GP_PNG_MAX) {
        fclose(f);
        return err_set(e, ERR_INTERNAL, "gnuplot's figure is not a regular "
                       "file of at most %zu bytes", GP_PNG_MAX);
    }
    /* one byte more than its size: a file still growing shows */
    size_t want = (size_t)sb.st_size + 1;
    if ((*png = malloc(want)) == NULL) {
        fclose(f);
        return err_set(e, ERR_NOMEM, "out of memory reading the figure");
    }
    *n = fread(*png, 1, want, f);
    int bad = ferror(f);
    fclose(f);
    if (bad)
        return err_set(e, ERR_IO, "cannot read gnuplot's figure back");
    return 0;
}

int fmt_gp_draw(struct fmt_gp *g, const char *png_path, struct err *e)
{
    struct fmt_atomic a;
    unsigned char *png = NULL;
    size_t n = 0;
    int rc = 0;
    if (g->script != NULL) {
        rc = fmt_gp_data_close(g->script, e);
        g->script = NULL;
        if (rc != 0)
            return rc;
    }
    if ((rc = fmt_atomic_open(&a, png_path, e)) != 0)
        return rc;
    if ((rc = run_gnuplot(g, e)) == 0 &&
        (rc = read_figure(g, &png, &n, e)) == 0) {
        struct err why = ERR_INIT;
        if (fmt_png_check(png, n, &why) != 0)
            rc = err_set(e, ERR_IO, "%s: the figure gnuplot wrote is "
                         "incomplete (is the temporary folder's disk full?): "
                         "%s", png_path, why.msg);
    }
    if (rc == 0) {
        fwrite(png, 1, n, a.f);
        rc = fmt_atomic_commit(&a, e);
    } else {
        fmt_atomic_abort(&a);
    }
    free(png);
    return rc;
}

/* Copy folder file src to path through atomic.h. */
static int copy_file(const char *src, const char *path, struct err *e)
{
    struct fmt_atomic a;
    char buf[65536];
    size_t got;
    FILE *in = fopen(src, "rb");
    if (in == NULL)
        return err_set(e, ERR_IO, "cannot read %s: %s", src, strerror(errno));
    int rc = fmt_atomic_open(&a, path, e);
    while (rc == 0 && (got = fread(buf, 1, sizeof buf, in)) > 0)
        if (fwrite(buf, 1, got, a.f) != got)
            break;
    if (rc == 0 && ferror(in)) {
        fmt_atomic_abort(&a);
        rc = err_set(e, ERR_IO, "cannot read %s", src);
    }
    if (rc == 0)
        rc = fmt_atomic_commit(&a, e);
    fclose(in);
    return rc;
}

int fmt_gp_keep(const struct fmt_gp *g, const char *dir, struct err *e)
{
    char png[FMT_GP_NAME_LEN + 4];
    snprintf(png, sizeof png, "%s.png", g->name);
    DIR *d = opendir(g->dir);
    if (d == NULL)
        return err_set(e, ERR_IO, "cannot read the temporary folder: %s",
                       strerror(errno));
    int rc = 0;
    for (struct dirent *de; rc == 0 && (de = readdir(d)) != NULL;) {
        if (!safe_name(de->d_name) || strcmp(de->d_name, png) == 0)
            continue;
        char src[GP_PATH_LEN];
        in_dir(src, g, de->d_name, "");
        size_t len = strlen(dir) + strlen(de->d_name) + 2;
        char *dst = malloc(len);
        if (dst == NULL) {
            rc = err_set(e, ERR_NOMEM, "out of memory");
            break;
        }
        snprintf(dst, len, "%s/%s", dir, de->d_name);
        rc = copy_file(src, dst, e);
        free(dst);
    }
    closedir(d);
    return rc;
}

void fmt_gp_close(struct fmt_gp *g)
{
    if (g->script != NULL)
        fclose(g->script);
    g->script = NULL;
    if (g->dir[0] == '\0')
        return;
    DIR *d = opendir(g->dir);
    if (d != NULL) {
        for (struct dirent *de; (de = readdir(d)) != NULL;) {
            if (strcmp(de->d_name, ".") == 0 || strcmp(de->d_name, "..") == 0)
                continue;
            char path[GP_PATH_LEN];
            in_dir(path, g, de->d_name, "");
            unlink(path);
        }
        closedir(d);
    }
    rmdir(g->dir);
    g->dir[0] = '\0';
}

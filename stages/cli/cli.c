/* cli.c - glue for programs' main(): messages, options, exit statuses. */
#include "cli.h"
#include "input.h"
#include "numtext.h"

#include <ctype.h>
#include <errno.h>
#include <getopt.h>
#include <gsl/gsl_errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const char *prog = "seat";

void cli_init(const char *argv0)
{
    const char *slash = strrchr(argv0, '/');
    prog = slash ? slash + 1 : argv0;
    opterr = 0; /* getopt's messages carry the full argv[0]; ours don't */
    gsl_set_error_handler_off();
}

const char *cli_prog(void)
{
    return prog;
}

/* "PROG: " fmt's text, then tail, on standard error. */
static void say(const char *tail, const char *fmt, va_list ap)
{
    fprintf(stderr, "%s: ", prog);
    vfprintf(stderr, fmt, ap);
    fputs(tail, stderr);
}

void cli_usage_error(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    say(" (see --help)\n", fmt, ap);
    va_end(ap);
    exit(64);
}

double cli_opt_double(const char *arg, const char *opt, double lo, double hi)
{
    double v;
    enum num_status st = num_parse(arg, &v);
    if (st == NUM_SYNTAX)
        cli_usage_error("%s: '%s' is not a number", opt, arg);
    if (st != NUM_OK)
        cli_usage_error("%s: '%s' %s; the range is [%g, %g]", opt, arg,
                        num_status_text(st), lo, hi);
    if (!(v >= lo && v <= hi))
        cli_usage_error("%s: %s is outside [%g, %g]", opt, arg, lo, hi);
    return v;
}

long cli_opt_long(const char *arg, const char *opt, long lo, long hi)
{
    char *end;
    errno = 0;
    long v = strtol(arg, &end, 10);
    if (end == arg || *end != '\0' || isspace((unsigned char)*arg))
        cli_usage_error("%s: '%s' is not an integer", opt, arg);
    if (errno == ERANGE)
        cli_usage_error("%s: '%s' is out of range: too large for an integer; "
                        "the range is [%ld, %ld]", opt, arg, lo, hi);
    if (v < lo || v > hi)
        cli_usage_error("%s: %s is outside [%ld, %ld]", opt, arg, lo, hi);
    return v;
}

void cli_opt_range(const char *arg, const char *opt, long *first, long *last)
{
    char *end;
    errno = 0;
    *first = strtol(arg, &end, 10);
    *last = *first;
    if (end != arg && *end == ':') {
        const char *p = end + 1;
        *last = strtol(p, &end, 10);
        if (end == p)
            end = (char *)"x";
    }
    if (end == arg || *end != '\0' || errno == ERANGE || *last < *first)
        cli_usage_error("%s: '%s' is not A or A:B with A <= B", opt, arg);
}

int cli_report(const struct err *e)
{
    /* a usage error keeps the one form of cli_usage_error */
    const char *tail = e->code == ERR_USAGE ? " (see --help)" : "";
    if (e->file[0] != '\0' && e->line > 0)
        fprintf(stderr, "%s: %s:%ld: %s%s\n", prog, e->file, e->line, e->msg,
                tail);
    else if (e->file[0] != '\0')
        fprintf(stderr, "%s: %s: %s%s\n", prog, e->file, e->msg, tail);
    else
        fprintf(stderr, "%s: %s%s\n", prog,
                e->msg[0] ? e->msg : err_text(e->code), tail);
    int st = err_status(e->code);
    return st ? st : 70;
}

void cli_report_cb(void *ctx, const struct err *e)
{
    (void)ctx;
    cli_report(e);
}

/* The one form of an option-parsing error: "PROG: what (see --help)". */
static _Noreturn void option_error(const char *before, const char *name,
                                   int name_len, const char *after)
{
    cli_usage_error("%s'%.*s'%s", before, name_len, name, after);
}

void cli_bad_option(int c, char *const argv[])
{
    const char *arg = argv[optind - 1];
    char shortopt[3] = {'-', (char)optopt, '\0'};
    /* A long option is argv[optind - 1] up to any '='; a short one (or one
     * inside a cluster such as -ax, where optind has not moved on) is
     * optopt. */
    int is_long = strncmp(arg, "--", 2) == 0 &&
                  (optopt == 0 || c == ':' || strchr(arg, '=') != NULL);
    const char *name = is_long ? arg : shortopt;
    int len = (int)(is_long ? strcspn(arg, "=") : strlen(shortopt));
    if (c == ':')
        option_error("option ", name, len, " needs a value");
    if (is_long && optopt != 0) /* --help=x: a value it does not take */
        option_error("option ", name, len, " takes no value");
    option_error("unknown option ", name, len, "");
}

void cli_bad_argument(const char *arg)
{
    option_error("unexpected argument ", arg, (int)strlen(arg), "");
}

void cli_no_arguments(int argc, char *const argv[])
{
    if (optind < argc)
        cli_bad_argument(argv[optind]);
}

void cli_warn(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    say("\n", fmt, ap);
    va_end(ap);
}

int cli_close_stdout(void)
{
    int bad = fflush(stdout) != 0 || ferror(stdout);
    int saved = errno;
    if (fclose(stdout) != 0 && !bad) {
        bad = 1;
        saved = errno;
    }
    if (bad) {
        fprintf(stderr, "%s: error writing standard output: %s\n", prog,
                strerror(saved));
        return 74;
    }
    return 0;
}

int cli_version(void)
{
    printf("%s (seatsim) %s\n", prog, SEAT_VERSION);
    return cli_close_stdout();
}

FILE *cli_open_in(const char *path, const char **name_out, struct err *e)
{
    *name_out = path == NULL || strcmp(path, "-") == 0 ? "<stdin>" : path;
    return fmt_input_open(path, e);
}

int cli_is_hdf5(const char *path)
{
    return fmt_input_is_hdf5(path);
}

int cli_is_h5_name(const char *path)
{
    if (path == NULL)
        return 0;
    size_t n = strlen(path);
    return (n > 3 && strcmp(path + n - 3, ".h5") == 0) ||
           (n > 5 && strcmp(path + n - 5, ".hdf5") == 0);
}

#ifndef SEAT_DATADIR
#define SEAT_DATADIR "/usr/local/share/seatsim"
#endif

const char *cli_datasets_dir(void)
{
    static char dir[PATH_MAX];
    const char *env = getenv("SEAT_DATASETS");
    if (env != NULL && *env != '\0')
        return env;
    if (dir[0] != '\0')
        return dir;
    char exe[PATH_MAX];
    ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (n > 0) {
        exe[n] = '\0';
        char *slash = strrchr(exe, '/');
        if (slash != NULL) {
            *slash = '\0';
            static const char *const beside[] = {"../datasets",
                                                 "../share/seatsim"};
            for (size_t i = 0; i < sizeof beside / sizeof beside[0]; i++) {
                snprintf(dir, sizeof dir, "%.*s/%s", PATH_MAX - 32, exe,
                         beside[i]);
                char probe[PATH_MAX + 32];
                snprintf(probe, sizeof probe, "%s/bodies.csv", dir);
                if (access(probe, R_OK) == 0)
                    return dir;
            }
        }
    }
    snprintf(dir, sizeof dir, "%s", SEAT_DATADIR);
    return dir;
}

char *cli_dataset_path(const char *rel, char *buf, size_t n)
{
    snprintf(buf, n, "%s/%s", cli_datasets_dir(), rel);
    return buf;
}

char *cli_command_line(int argc, char *const argv[], char *buf, size_t n)
{
    size_t len = 0;
    buf[0] = '\0';
    for (int i = 0; i < argc && len + 1 < n; i++) {
        int w = snprintf(buf + len, n - len, "%s%s", i ? " " : "", argv[i]);
        if (w < 0)
            break;
        len += (size_t)w;
    }
    return buf;
}

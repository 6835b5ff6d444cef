/* pl_pipes.c - the run through the stage programs (see pl_pipes.h). */
#include "pl_pipes.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "archive.h"
#include "cli.h"
#include "pl_ingest.h"
#include "pl_progress.h"
#include "pl_signal.h"

#define MAX_STAGES 4
#define MAX_ARGS (PL_SWEEP_MAX_ARGS + CLI_SENSOR_MAX_ARGS + 8)

struct stage {
    const char *name;
    char *argv[MAX_ARGS];
    int argc;
    pid_t pid;
};

static void add(struct stage *st, const char *arg)
{
    if (st->argc < MAX_ARGS - 1)
        st->argv[st->argc++] = (char *)arg;
    st->argv[st->argc] = NULL;
}

/* The stages for o; returns their number.  Option names are kept in
 * static storage ("--" + name). */
static int build(const struct pl_opts *o, const struct pl_sensor *sn,
                 struct stage st[MAX_STAGES])
{
    static char optbuf[PL_SWEEP_MAX_ARGS][40];
    static char frames[64];
    int n = 0;

    memset(st, 0, sizeof(struct stage) * MAX_STAGES);
    st[n].name = "seat-segment";
    add(&st[n], "seat-segment");
    for (int i = 0; i + 1 < o->sweep.argc; i += 2) {
        snprintf(optbuf[i], sizeof optbuf[i], "--%s", o->sweep.argv[i]);
        add(&st[n], optbuf[i]);
        add(&st[n], o->sweep.argv[i + 1]);
    }
    n++;
    st[n].name = "seat-forces";
    add(&st[n++], "seat-forces");
    st[n].name = "seat-contact";
    add(&st[n++], "seat-contact");
    if (o->sensor) {
        st[n].name = "seat-compare";
        add(&st[n], "seat-compare");
        add(&st[n], "--sensor");
        add(&st[n], o->sensor);
        /* the sensor options as given, the layout resolved, --frames
         * replaced by the frame the in-process run takes (below) */
        for (int i = 0; i < o->sn.argc; i++) {
            const char *a = o->sn.argv[i];
            if (strcmp(a, "--frames") == 0 || strcmp(a, "--layout") == 0)
                i++;
            if (strcmp(a, "--layout") == 0) {
                add(&st[n], a);
                add(&st[n], o->sensor_layout);
            } else if (strcmp(a, "--frames") != 0) {
                add(&st[n], a);
            }
        }
        if (sn) { /* the frame the in-process run takes */
            snprintf(frames, sizeof frames, "%ld:%ld", sn->frame, sn->frame);
            add(&st[n], "--frames");
            add(&st[n], frames);
        }
        add(&st[n], "--roi");
        add(&st[n], o->sn.roi_text);
        n++;
    }
    return n;
}

/* Quote s for sh when it holds anything but safe characters. */
static void put_word(const char *s)
{
    if (*s && strspn(s, "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                        "0123456789-_./:,=+@%") == strlen(s)) {
        fputs(s, stdout);
        return;
    }
    putchar('\'');
    for (; *s; s++) {
        if (*s == '\'')
            fputs("'\\''", stdout);
        else
            putchar(*s);
    }
    putchar('\'');
}

int pl_pipes_print(const struct pl_opts *o, const struct pl_sensor *sn)
{
    struct stage st[MAX_STAGES];
    int n = build(o, sn, st);
    char grid[64];

    if (o->datasets) {
        fputs("SEAT_DATASETS=", stdout);
        put_word(o->datasets);
        putchar(' ');
    }
    for (int i = 0; i < n; i++) {
        for (int k = 0; k < st[i].argc; k++) {
            if (k)
                putchar(' ');
            put_word(st[i].argv[k]);
        }
        fputs(" | ", stdout);
    }
    fputs("seat-pipeline ingest", stdout);
    if (o->no_maps) {
        fputs(" --no-maps", stdout);
    } else if (o->cell_mm != PL_DEFAULT_CELL_MM) {
        snprintf(grid, sizeof grid, "%.17g", o->cell_mm);
        fputs(" --grid-mm ", stdout);
        fputs(grid, stdout);
    }
    if (o->datasets) {
        fputs(" --datasets ", stdout);
        put_word(o->datasets);
    }
    fputs(" -o ", stdout);
    put_word(o->out_path ? o->out_path : "FILE.h5");
    putchar('\n');
    return cli_close_stdout();
}

/* The stage program beside our own executable if there is one (a build
 * tree's bin/), else the bare name for execvp's PATH search. */
static const char *program_path(const char *name, char *buf, size_t n)
{
    char self[PATH_MAX];
    ssize_t len = readlink("/proc/self/exe", self, sizeof self - 1);
    if (len > 0) {
        self[len] = 0;
        char *slash = strrchr(self, '/');
        if (slash) {
            *slash = 0;
            snprintf(buf, n, "%s/%s", self, name);
            if (access(buf, X_OK) == 0)
                return buf;
        }
    }
    return name;
}

/* Start the stages; returns the read end of the last one's stdout, or -1. */
static int start(struct stage *st, int n, struct err *e)
{
    int in = -1;
    char path[PATH_MAX + 64];

    for (int i = 0; i < n; i++) {
        int p[2];
        if (pipe(p) != 0) {
            err_set(e, ERR_INTERNAL, "pipe: %s", strerror(errno));
            return -1;
        }
        fflush(NULL);
        st[i].pid = fork();
        if (st[i].pid < 0) {
            err_set(e, ERR_NOMEM, "fork: %s", strerror(errno));
            return -1;
        }
        if (st[i].pid == 0) {
            signal(SIGINT, SIG_DFL);
            signal(SIGTERM, SIG_DFL);
            if (in >= 0) {
                dup2(in, 0);
                close(in);
            } else {
                int null = open("/dev/null", O_RDONLY);
                if (null >= 0) {
                    dup2(null, 0);
                    close(null);
                }
            }
            dup2(p[1], 1);
            close(p[0]);
            close(p[1]);
            const char *prog = program_path(st[i].name, path, sizeof path);
            execvp(prog, st[i].argv);
            fprintf(stderr, "%s: cannot run %s: %s\n", cli_prog(), prog,
                    strerror(errno));
            _exit(127);
        }
        if (in >= 0)
            close(in);
        close(p[1]);
        fcntl(p[0], F_SETFD, FD_CLOEXEC);
        in = p[0];
    }
    return in;
}

/* Wait for every child; the first failure in pipeline order that is not a
 * SIGPIPE is reported.  Returns the stage's status, or 0. */
static int reap(struct stage *st, int n, int kill_them)
{
    int first = 0;

    for (int i = 0; i < n; i++) {
        int ws = 0;
        if (st[i].pid <= 0)
            continue;
        if (kill_them)
            kill(st[i].pid, SIGTERM);
        while (waitpid(st[i].pid, &ws, 0) < 0 && errno == EINTR)
            ;
        int code = WIFEXITED(ws) ? WEXITSTATUS(ws)
                   : WIFSIGNALED(ws) ? 128 + WTERMSIG(ws) : 70;
        if (code == 0 || first)
            continue;
        if (WIFSIGNALED(ws) && WTERMSIG(ws) == SIGPIPE)
            continue;
        if (!kill_them) {
            if (WIFSIGNALED(ws))
                fprintf(stderr, "%s: stage %d (%s) killed by signal %d\n",
                        cli_prog(), i + 1, st[i].name, WTERMSIG(ws));
            else
                fprintf(stderr, "%s: stage %d (%s) exited %d\n", cli_prog(),
                        i + 1, st[i].name, code);
        }
        first = code;
    }
    return first;
}

int pl_pipes_run(const struct pl_opts *o, struct pl_setup *s,
                 const struct pl_sensor *sn)
{
    struct stage st[MAX_STAGES];
    struct fmt_archive *ar = NULL;
    struct fmt_archive_info info;
    struct pl_ingest_stats ist;
    struct err e = ERR_INIT;
    int n = build(o, sn, st), fd, rc, stage_rc;
    FILE *in;

    double t0 = pl_now_s();
    if (o->datasets)
        setenv("SEAT_DATASETS", o->datasets, 1);
    memset(&info, 0, sizeof info);
    info.program = "seat-pipeline";
    info.version = SEAT_VERSION;
    info.command_line = o->command_line;
    info.n_inputs = s->n_inputs;
    info.input_paths = s->input_ptr;
    if (fmt_archive_create(&ar, o->out_path, &info, &e) != 0)
        return cli_report(&e);
    if (sn && pl_sensor_put_frame(ar, sn, &e) != 0) {
        fmt_archive_abort(ar);
        return cli_report(&e);
    }
    if ((fd = start(st, n, &e)) < 0 || !(in = fdopen(fd, "r"))) {
        fmt_archive_abort(ar);
        reap(st, n, 1);
        if (e.code == ERR_OK)
            err_set(&e, ERR_INTERNAL, "fdopen: %s", strerror(errno));
        return cli_report(&e);
    }
    rc = pl_ingest(in, "<pipe>", ar, s->m.want_maps ? &s->m : NULL,
                   &pl_signal_flag, &ist, &e);
    fclose(in);
    stage_rc = reap(st, n, rc != 0 || pl_signal_flag);
    if (pl_signal_flag || rc != 0) {
        fmt_archive_abort(ar);
        if (pl_signal_flag) {
            fprintf(stderr, "%s: interrupted by signal %d; no archive "
                    "written\n", cli_prog(), (int)pl_signal_flag);
            return pl_signal_exit();
        }
        int status = cli_report(&e);
        fprintf(stderr, "%s: no archive written\n", cli_prog());
        return status;
    }
    /* A stage that failed as a whole (not case by case) leaves a partial
     * stream: no archive.  A data error (65) with error records is a run
     * whose failed cases are recorded, as in process. */
    if (stage_rc != 0 && !(stage_rc == err_status(ERR_DATA) && ist.n_failed)) {
        fmt_archive_abort(ar);
        fprintf(stderr, "%s: no archive written\n", cli_prog());
        return stage_rc;
    }
    if (fmt_archive_commit(ar, &e) != 0) {
        fprintf(stderr, "%s: no archive written\n", cli_prog());
        return cli_report(&e);
    }
    if (o->stats)
        pl_stats_print(ist.n_cases, pl_now_s() - t0);
    if (ist.n_failed) {
        fprintf(stderr, "%s: %zu of %zu cases failed (error records in %s)\n",
                cli_prog(), ist.n_failed, ist.n_cases, o->out_path);
        return err_status(ERR_DATA);
    }
    return 0;
}

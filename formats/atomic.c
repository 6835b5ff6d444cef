/* atomic.c - outputs renamed into place when complete, written straight
 * into what cannot be renamed over, and temporaries removed on a fatal
 * signal (atomic.h). */
#include "atomic.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* --- what a path names ---------------------------------------------------- */

enum target { T_NEW, T_REGULAR, T_DIRECT, T_DIRECTORY };

#define MAX_LINKS 40 /* Linux's own limit on a chain of links */

static int starts_with(const char *s, const char *prefix)
{
    return strncmp(s, prefix, strlen(prefix)) == 0;
}

/* Follow path's symbolic links to what it names; real gets the last name of
 * the chain (the file to replace, or the new name to create), mode the
 * file's mode.  A link under /proc/ or /dev/fd/ (where /dev/stdout leads)
 * names an open file descriptor: T_DIRECT, real = path.  -1 with errno
 * when the chain cannot be followed. */
static int classify(const char *path, char *real, size_t n, mode_t *mode)
{
    char cur[FMT_ATOMIC_PATH_LEN], link[FMT_ATOMIC_PATH_LEN];
    *mode = 0;
    if (snprintf(cur, sizeof cur, "%s", path) >= (int)sizeof cur)
        return errno = ENAMETOOLONG, -1;
    for (int hops = 0; hops <= MAX_LINKS; hops++) {
        struct stat st;
        if (lstat(cur, &st) != 0) {
            if (errno != ENOENT)
                return -1;
            snprintf(real, n, "%s", cur);
            return T_NEW;
        }
        if (!S_ISLNK(st.st_mode)) {
            snprintf(real, n, "%s", cur);
            *mode = st.st_mode;
            return S_ISREG(st.st_mode)   ? T_REGULAR
                   : S_ISDIR(st.st_mode) ? T_DIRECTORY
                                         : T_DIRECT;
        }
        if (starts_with(cur, "/proc/") || starts_with(cur, "/dev/fd/")) {
            snprintf(real, n, "%s", path);
            struct stat to;
            *mode = stat(path, &to) == 0 ? to.st_mode : 0;
            return T_DIRECT;
        }
        ssize_t k = readlink(cur, link, sizeof link - 1);
        if (k < 0)
            return -1;
        link[k] = '\0';
        const char *slash = strrchr(cur, '/');
        int dir = link[0] == '/' || slash == NULL ? 0 : (int)(slash - cur + 1);
        char next[FMT_ATOMIC_PATH_LEN];
        if (snprintf(next, sizeof next, "%.*s%s", dir, cur, link) >=
            (int)sizeof next)
            return errno = ENAMETOOLONG, -1;
        memcpy(cur, next, sizeof cur);
    }
    return errno = ELOOP, -1;
}

static const char *describe(mode_t mode)
{
    return S_ISFIFO(mode)  ? "FIFO (a named pipe)"
           : S_ISCHR(mode) ? "character device"
           : S_ISBLK(mode) ? "block device"
           : S_ISSOCK(mode) ? "socket"
           : S_ISDIR(mode) ? "directory"
                           : "open file descriptor";
}

/* --- temporaries removed on a fatal signal ------------------------------- */

#define REG_SLOTS 64

/* state: 0 free, 2 being filled, 1 registered (the handler reads only 1). */
static struct reg_slot {
    atomic_int state;
    pid_t pid; /* a forked child that has not exec'd yet leaves it alone */
    char name[FMT_ATOMIC_PATH_LEN + 32];
} reg[REG_SLOTS];

static const int fatal_signals[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE,
                                    SIGXFSZ};
#define N_FATAL (sizeof fatal_signals / sizeof fatal_signals[0])

/* Async-signal-safe: unlink, getpid, sigaction and raise only. */
static void on_fatal_signal(int sig)
{
    int saved = errno;
    pid_t me = getpid();
    for (int i = 0; i < REG_SLOTS; i++)
        if (atomic_load(&reg[i].state) == 1 && reg[i].pid == me)
            unlink(reg[i].name);
    struct sigaction dfl;
    memset(&dfl, 0, sizeof dfl);
    dfl.sa_handler = SIG_DFL;
    sigemptyset(&dfl.sa_mask);
    sigaction(sig, &dfl, NULL);
    raise(sig); /* delivered, by the default action, when we return */
    errno = saved;
}

/* Each time a temporary is registered: a signal whose action is the
 * default (again) gets the handler. */
static void install_handlers(void)
{
    for (size_t i = 0; i < N_FATAL; i++) {
        struct sigaction old, sa;
        if (sigaction(fatal_signals[i], NULL, &old) != 0 ||
            (old.sa_flags & SA_SIGINFO) || old.sa_handler != SIG_DFL)
            continue; /* the program's own handler, or ignored: keep it */
        memset(&sa, 0, sizeof sa);
        sa.sa_handler = on_fatal_signal;
        sigfillset(&sa.sa_mask);
        sigaction(fatal_signals[i], &sa, NULL);
    }
}

/* Block the fatal signals in this thread while a temporary is created and
 * registered, so none lands in between; *old restores. */
static void block_fatal(sigset_t *old)
{
    sigset_t set;
    sigemptyset(&set);
    for (size_t i = 0; i < N_FATAL; i++)
        sigaddset(&set, fatal_signals[i]);
    pthread_sigmask(SIG_BLOCK, &set, old);
}

static int tmp_register(const char *name)
{
    install_handlers();
    pid_t me = getpid();
    for (int i = 0; i < REG_SLOTS; i++)
        if (atomic_load(&reg[i].state) == 1 && reg[i].pid == me &&
            strcmp(reg[i].name, name) == 0)
            return 0;
    for (int i = 0; i < REG_SLOTS; i++) {
        int free_slot = 0;
        if (atomic_compare_exchange_strong(&reg[i].state, &free_slot, 2)) {
            snprintf(reg[i].name, sizeof reg[i].name, "%s", name);
            reg[i].pid = me;
            atomic_store(&reg[i].state, 1);
            return 0;
        }
    }
    return -1;
}

static void tmp_unregister(const char *name)
{
    pid_t me = getpid();
    for (int i = 0; i < REG_SLOTS; i++)
        if (atomic_load(&reg[i].state) == 1 && reg[i].pid == me &&
            strcmp(reg[i].name, name) == 0)
            atomic_store(&reg[i].state, 0);
}

/* --- fmt_atomic ----------------------------------------------------------- */

/* Open a FIFO, device or descriptor link for writing: never created,
 * truncated or renamed over. */
static int open_direct(struct fmt_atomic *a, const char *shown,
                       struct err *e)
{
    int fd = open(a->path, O_WRONLY | O_APPEND | O_NOCTTY);
    if (fd < 0 || (a->f = fdopen(fd, "a")) == NULL) {
        int saved = errno;
        if (fd >= 0)
            close(fd);
        return err_set(e, ERR_CANTCREAT, "cannot open %s: %s", shown,
                       strerror(saved));
    }
    a->direct = 1;
    return 0;
}

/* mkstemp beside the real file; the replaced file's mode, or a new file's
 * under the umask (mkstemp's 0600 would survive the rename). */
static int open_temporary(struct fmt_atomic *a, mode_t old_mode,
                          const char *shown, struct err *e)
{
    const char *slash = strrchr(a->path, '/');
    int dir = slash ? (int)(slash - a->path + 1) : 0;
    snprintf(a->tmp, sizeof a->tmp, "%.*s.%s.tmp.XXXXXX", dir, a->path,
             a->path + dir);
    sigset_t old_mask;
    block_fatal(&old_mask);
    int fd = mkstemp(a->tmp);
    int saved = errno;
    if (fd >= 0 && tmp_register(a->tmp) != 0) {
        unlink(a->tmp);
        close(fd);
        fd = -1;
        saved = EMFILE;
    }
    pthread_sigmask(SIG_SETMASK, &old_mask, NULL);
    if (fd < 0) {
        a->tmp[0] = '\0';
        return err_set(e, ERR_CANTCREAT, "cannot create %s: %s", shown,
                       strerror(saved));
    }
    mode_t mode = old_mode & 0777;
    if (mode == 0) {
        mode_t mask = umask(0);
        umask(mask);
        mode = 0666 & ~mask;
    }
    if (fchmod(fd, mode) != 0 || (a->f = fdopen(fd, "w")) == NULL) {
        saved = errno;
        close(fd);
        fmt_atomic_abort(a);
        return err_set(e, ERR_CANTCREAT, "cannot create %s: %s", shown,
                       strerror(saved));
    }
    return 0;
}

int fmt_atomic_open(struct fmt_atomic *a, const char *path, struct err *e)
{
    memset(a, 0, sizeof *a);
    if (strlen(path) >= sizeof a->path)
        return err_set(e, ERR_CANTCREAT, "%s: path too long", path);
    mode_t mode;
    int kind = classify(path, a->path, sizeof a->path, &mode);
    if (kind < 0)
        return err_set(e, ERR_CANTCREAT, "cannot create %s: %s", path,
                       strerror(errno));
    switch (kind) {
    case T_DIRECTORY:
        return err_set(e, ERR_CANTCREAT, "cannot create %s: %s", path,
                       strerror(EISDIR));
    case T_DIRECT:
        return open_direct(a, path, e);
    case T_REGULAR:
        return open_temporary(a, mode, path, e);
    default:
        return open_temporary(a, 0, path, e);
    }
}

int fmt_atomic_commit(struct fmt_atomic *a, struct err *e)
{
    int rc = 0;
    if (a->f != NULL) {
        int bad = fflush(a->f) != 0 || ferror(a->f);
        int saved = errno;
        if (fclose(a->f) != 0 && !bad) {
            bad = 1;
            saved = errno;
        }
        a->f = NULL;
        if (bad)
            rc = err_set(e, ERR_IO, "error writing %s: %s", a->path,
                         strerror(saved));
    }
    if (rc == 0 && a->tmp[0] != '\0') {
        if (rename(a->tmp, a->path) != 0)
            rc = err_set(e, ERR_CANTCREAT, "cannot rename into %s: %s",
                         a->path, strerror(errno));
        else
            tmp_unregister(a->tmp);
    }
    if (rc != 0)
        fmt_atomic_abort(a);
    a->tmp[0] = '\0';
    a->direct = 0;
    return rc;
}

void fmt_atomic_abort(struct fmt_atomic *a)
{
    if (a->f != NULL)
        fclose(a->f);
    a->f = NULL;
    if (a->tmp[0] != '\0')
        fmt_tmp_remove(a->tmp);
    a->tmp[0] = '\0';
    a->direct = 0;
}

const char *fmt_atomic_name(const struct fmt_atomic *a)
{
    return a->direct ? a->path : a->tmp;
}

int fmt_atomic_need_file(const char *path, const char *what, struct err *e)
{
    char real[FMT_ATOMIC_PATH_LEN];
    mode_t mode;
    int kind = classify(path, real, sizeof real, &mode);
    if (kind < 0)
        return err_set(e, ERR_CANTCREAT, "cannot create %s: %s", path,
                       strerror(errno));
    if (kind == T_NEW || kind == T_REGULAR)
        return 0;
    return err_set(e, ERR_CANTCREAT,
                   "cannot write %s into %s: it is a %s, not a regular "
                   "file (name a file, and copy it there afterwards)",
                   what, path, describe(mode));
}

/* --- temporaries other libraries write ------------------------------------ */

/* The real file path names (a link followed), or path itself. */
static void real_target(const char *path, char *real, size_t n)
{
    mode_t mode;
    int kind = classify(path, real, n, &mode);
    if (kind != T_NEW && kind != T_REGULAR)
        snprintf(real, n, "%s", path);
}

char *fmt_tmp_name(const char *path)
{
    char real[FMT_ATOMIC_PATH_LEN];
    real_target(path, real, sizeof real);
    const char *slash = strrchr(real, '/');
    size_t dir = slash ? (size_t)(slash - real + 1) : 0;
    size_t n = strlen(real) + 32;
    char *t = malloc(n);
    if (t == NULL)
        return NULL;
    snprintf(t, n, "%.*s.%s.tmp.%ld", (int)dir, real, real + dir,
             (long)getpid());
    if (tmp_register(t) != 0) {
        free(t);
        return NULL;
    }
    return t;
}

int fmt_tmp_rename(const char *tmp, const char *path)
{
    char real[FMT_ATOMIC_PATH_LEN];
    real_target(path, real, sizeof real);
    int rc = rename(tmp, real);
    int saved = errno;
    tmp_unregister(tmp);
    errno = saved;
    return rc;
}

void fmt_tmp_remove(const char *tmp)
{
    unlink(tmp);
    tmp_unregister(tmp);
}

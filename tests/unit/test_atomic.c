/* test_atomic.c - atomic.h: what each kind of target becomes, and the
 * temporaries a fatal signal removes. */
#include <errno.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "atomic.h"
#include "check.h"

static char dir[] = "/tmp/test_atomic.XXXXXX";

static void at(char *buf, size_t n, const char *name)
{
    snprintf(buf, n, "%s/%s", dir, name);
}

static int any_temporaries(void)
{
    char cmd[256];
    snprintf(cmd, sizeof cmd, "ls -a '%s' | grep -c '\\.tmp\\.' >/dev/null",
             dir);
    return system(cmd) == 0; /* grep -c exits 0 when something matched */
}

static void read_back(const char *path, char *buf, size_t n)
{
    FILE *f = fopen(path, "r");
    size_t got = f ? fread(buf, 1, n - 1, f) : 0;
    buf[got] = '\0';
    if (f)
        fclose(f);
}

/* A regular file is replaced whole, with its own mode; until the commit
 * the old content stays under the name. */
static void regular_file_replaced_at_commit(void)
{
    char path[256], got[64];
    at(path, sizeof path, "reg.csv");
    FILE *f = fopen(path, "w");
    fputs("old\n", f);
    fclose(f);
    chmod(path, 0640);
    struct fmt_atomic a;
    struct err e = ERR_INIT;
    CHECK(fmt_atomic_open(&a, path, &e) == 0);
    CHECK(!a.direct);
    CHECK(strcmp(fmt_atomic_name(&a), a.tmp) == 0);
    fputs("new\n", a.f);
    read_back(path, got, sizeof got);
    CHECK(strcmp(got, "old\n") == 0);
    CHECK(fmt_atomic_commit(&a, &e) == 0);
    read_back(path, got, sizeof got);
    CHECK(strcmp(got, "new\n") == 0);
    struct stat st;
    CHECK(stat(path, &st) == 0 && (st.st_mode & 0777) == 0640);
    CHECK(!any_temporaries());
    /* abort leaves the old file */
    CHECK(fmt_atomic_open(&a, path, &e) == 0);
    fputs("lost\n", a.f);
    fmt_atomic_abort(&a);
    read_back(path, got, sizeof got);
    CHECK(strcmp(got, "new\n") == 0);
    CHECK(!any_temporaries());
}

/* A FIFO is written into and stays a FIFO. */
static void fifo_written_straight(void)
{
    char path[256];
    at(path, sizeof path, "fifo");
    CHECK(mkfifo(path, 0600) == 0);
    pid_t reader = fork();
    if (reader == 0) {
        char buf[64];
        read_back(path, buf, sizeof buf);
        _exit(strcmp(buf, "through\n") == 0 ? 0 : 1);
    }
    struct fmt_atomic a;
    struct err e = ERR_INIT;
    CHECK(fmt_atomic_open(&a, path, &e) == 0);
    CHECK(a.direct);
    CHECK(a.tmp[0] == '\0');
    CHECK(strcmp(fmt_atomic_name(&a), path) == 0);
    fputs("through\n", a.f);
    CHECK(fmt_atomic_commit(&a, &e) == 0);
    int ws = -1;
    waitpid(reader, &ws, 0);
    CHECK(WIFEXITED(ws) && WEXITSTATUS(ws) == 0);
    struct stat st;
    CHECK(lstat(path, &st) == 0 && S_ISFIFO(st.st_mode));
    e = (struct err)ERR_INIT;
    CHECK(fmt_atomic_need_file(path, "an archive", &e) == ERR_CANTCREAT);
    CHECK(strstr(e.msg, "FIFO") != NULL && strstr(e.msg, path) != NULL);
    unlink(path);
}

/* A link to a regular file in another folder: the file is replaced in its
 * folder, the link stays a link. */
static void link_followed(void)
{
    char sub[256], real[256], link[256], got[64];
    at(sub, sizeof sub, "sub");
    mkdir(sub, 0700);
    at(real, sizeof real, "sub/real.csv");
    at(link, sizeof link, "link.csv");
    FILE *f = fopen(real, "w");
    fputs("old\n", f);
    fclose(f);
    CHECK(symlink("sub/real.csv", link) == 0);
    struct fmt_atomic a;
    struct err e = ERR_INIT;
    CHECK(fmt_atomic_open(&a, link, &e) == 0);
    CHECK(strncmp(a.tmp, sub, strlen(sub)) == 0);
    fputs("new\n", a.f);
    CHECK(fmt_atomic_commit(&a, &e) == 0);
    struct stat st;
    CHECK(lstat(link, &st) == 0 && S_ISLNK(st.st_mode));
    read_back(real, got, sizeof got);
    CHECK(strcmp(got, "new\n") == 0);
    /* the HDF5 path: a name in the real file's folder, renamed onto it */
    char *tmp = fmt_tmp_name(link);
    CHECK(tmp != NULL && strncmp(tmp, sub, strlen(sub)) == 0);
    f = fopen(tmp, "w");
    fputs("h5\n", f);
    fclose(f);
    CHECK(fmt_tmp_rename(tmp, link) == 0);
    CHECK(lstat(link, &st) == 0 && S_ISLNK(st.st_mode));
    read_back(real, got, sizeof got);
    CHECK(strcmp(got, "h5\n") == 0);
    free(tmp);
    unlink(link);
    unlink(real);
    rmdir(sub);
}

/* A directory is refused. */
static void directory_refused(void)
{
    struct fmt_atomic a;
    struct err e = ERR_INIT;
    CHECK(fmt_atomic_open(&a, dir, &e) == ERR_CANTCREAT);
    CHECK(a.f == NULL);
}

/* A child with a registered temporary, killed by sig: the temporary is
 * gone and the child ended by that signal.  by_name: the fmt_tmp_name
 * path, else fmt_atomic_open. */
static void signal_removes(int sig, int by_name)
{
    char path[256], tmp[FMT_ATOMIC_PATH_LEN + 32] = "";
    at(path, sizeof path, "sig.out");
    int fds[2];
    CHECK(pipe(fds) == 0);
    pid_t child = fork();
    if (child == 0) {
        close(fds[0]);
        struct fmt_atomic a;
        struct err e = ERR_INIT;
        if (by_name) {
            char *t = fmt_tmp_name(path);
            FILE *f = t ? fopen(t, "w") : NULL;
            if (f == NULL)
                _exit(2);
            snprintf(a.tmp, sizeof a.tmp, "%s", t);
        } else if (fmt_atomic_open(&a, path, &e) != 0) {
            _exit(2);
        }
        if (write(fds[1], a.tmp, strlen(a.tmp) + 1) < 0)
            _exit(3);
        for (;;)
            pause();
    }
    close(fds[1]);
    ssize_t got = read(fds[0], tmp, sizeof tmp - 1);
    close(fds[0]);
    CHECK(got > 0);
    struct stat st;
    CHECK(stat(tmp, &st) == 0); /* it exists while the child runs */
    kill(child, sig);
    int ws = 0;
    waitpid(child, &ws, 0);
    CHECK(WIFSIGNALED(ws) && WTERMSIG(ws) == sig);
    errno = 0;
    CHECK(stat(tmp, &st) != 0 && errno == ENOENT);
    CHECK(stat(path, &st) != 0);
    unlink(tmp);
}

/* A handler the program installed itself is kept. */
static int own_handler_hits;
static void own_handler(int sig)
{
    (void)sig;
    own_handler_hits++;
}

static void own_handler_kept(void)
{
    signal(SIGHUP, own_handler);
    char path[256];
    at(path, sizeof path, "own.out");
    struct fmt_atomic a;
    struct err e = ERR_INIT;
    CHECK(fmt_atomic_open(&a, path, &e) == 0);
    raise(SIGHUP);
    CHECK(own_handler_hits == 1);
    struct stat st;
    CHECK(stat(a.tmp, &st) == 0);
    fmt_atomic_abort(&a);
    signal(SIGHUP, SIG_DFL);
}

int main(void)
{
    if (mkdtemp(dir) == NULL) {
        printf("mkdtemp: %s\n0 passed, 1 failed\n", strerror(errno));
        return 1;
    }
    RUN(own_handler_kept()); /* first: before any handler is installed */
    RUN(regular_file_replaced_at_commit());
    RUN(fifo_written_straight());
    RUN(link_followed());
    RUN(directory_refused());
    int sigs[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE};
    for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++) {
        RUN(signal_removes(sigs[i], 0));
        RUN(signal_removes(sigs[i], 1));
    }
    rmdir(dir);
    return check_done();
}

/* pl_signal.h - SIGINT and SIGTERM end a run cleanly: the handler only
 * records the signal; the writer sees pl_signal_flag, aborts the archive
 * (no file under the final name) and the program exits 128 + signal. */
#ifndef SEAT_PL_SIGNAL_H
#define SEAT_PL_SIGNAL_H

#include <signal.h>

/* The signal number received, 0 if none. */
extern volatile sig_atomic_t pl_signal_flag;

/* Install the handlers (no SA_RESTART: blocking reads return EINTR). */
void pl_signal_install(void);

/* The exit status for the signal received: 128 + signal (130 for SIGINT,
 * 143 for SIGTERM), the shell's convention. */
int pl_signal_exit(void);

#endif

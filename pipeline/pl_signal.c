/* pl_signal.c - SIGINT/SIGTERM handling for the driver (see pl_signal.h). */
#include "pl_signal.h"

#include <stdio.h>
#include <string.h>
#include <unistd.h>

volatile sig_atomic_t pl_signal_flag;

static void on_signal(int sig)
{
    pl_signal_flag = sig;
}

void pl_signal_install(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
}

int pl_signal_exit(void)
{
    int sig = pl_signal_flag;
    return 128 + sig;
}

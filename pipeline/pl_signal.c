/* pl_signal.c - SIGINT/SIGTERM handling for the driver (see pl_signal.h). */
#include "pl_signal.h"

#include "cli_signal.h"

volatile sig_atomic_t pl_signal_flag;

static void on_signal(int sig)
{
    pl_signal_flag = sig;
}

void pl_signal_install(void)
{
    cli_on_stop_signals(on_signal, 0);
}

int pl_signal_exit(void)
{
    int sig = pl_signal_flag;
    return 128 + sig;
}

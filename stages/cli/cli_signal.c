/* cli_signal.c - cli_on_stop_signals (cli_signal.h). */
#include "cli_signal.h"

#include <signal.h>
#include <string.h>

void cli_on_stop_signals(void (*on)(int), int hangup)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    if (hangup)
        sigaction(SIGHUP, &sa, NULL);
}

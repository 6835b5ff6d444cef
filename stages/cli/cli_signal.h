/* cli_signal.h - a program's handler for the signals that ask it to stop. */
#ifndef SEAT_CLI_SIGNAL_H
#define SEAT_CLI_SIGNAL_H

/* Install on (no SA_RESTART, nothing masked) for SIGINT and SIGTERM, and
 * for SIGHUP too when hangup is true (a terminal program whose terminal
 * goes away). */
void cli_on_stop_signals(void (*on)(int), int hangup);

#endif

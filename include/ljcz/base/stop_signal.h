#ifndef ljcz_base_stop_signal_h
#define ljcz_base_stop_signal_h

#include <string>

namespace ljcz
{
/**
 * SIGINT, SIGTERM and SIGHUP (the terminal closed) ask a run to stop: the handler only notes the signal (all a
 * handler may safely do), and the step loop, between steps, writes a checkpoint and
 * summary.json and ends the run with exit status 2.
 */
void
catch_stop_signals();

/// The signal that asked to stop, 0 if none came.
int
stop_signal();

/// "SIGINT", "SIGTERM", "SIGHUP" or "signal N".
std::string
signal_name(int signal);
} // namespace ljcz

#endif

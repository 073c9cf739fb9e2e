#include <ljcz/base/stop_signal.h>

#include <csignal>

namespace ljcz
{
namespace
{
volatile std::sig_atomic_t received = 0;

extern "C" void
note_signal(const int signal)
{
  received = signal;
}
} // namespace

void
catch_stop_signals()
{
  std::signal(SIGINT, note_signal);
  std::signal(SIGTERM, note_signal);
  std::signal(SIGHUP, note_signal);
}

int
stop_signal()
{
  return received;
}

std::string
signal_name(const int signal)
{
  switch (signal)
    {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    case SIGHUP:
      return "SIGHUP";
    default:
      return "signal " + std::to_string(signal);
    }
}
} // namespace ljcz

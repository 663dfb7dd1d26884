#include "cli/sigint_flag.h"

#include <csignal>

#include "transport/wire_channel.h"

namespace lblcheck::cli {
namespace {

// One process-wide flag: a signal handler can only reach globals.
std::atomic<bool> g_sigint{false};
struct sigaction g_previous {};

extern "C" void on_sigint(int) {
  g_sigint.store(true);
}

}  // namespace

SigintFlag::SigintFlag() {
  g_sigint = false;
  struct sigaction action {};
  action.sa_handler = on_sigint;
  // A second Ctrl-C is not caught: it ends the process at once.
  action.sa_flags = SA_RESETHAND;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &g_previous);
  wire::abandon_waits_when(&g_sigint);  // a hung estimator does not hold the stop
}

SigintFlag::~SigintFlag() {
  wire::abandon_waits_when(nullptr);
  sigaction(SIGINT, &g_previous, nullptr);
}

const std::atomic<bool>* SigintFlag::flag() const {
  return &g_sigint;
}

}  // namespace lblcheck::cli

#include "cli/sigint_flag.h"

#include <csignal>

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
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &g_previous);
}

SigintFlag::~SigintFlag() {
  sigaction(SIGINT, &g_previous, nullptr);
}

const std::atomic<bool>* SigintFlag::flag() const {
  return &g_sigint;
}

}  // namespace lblcheck::cli

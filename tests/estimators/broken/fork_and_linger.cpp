// Test plugin `fork_and_linger`: create() forks a "telemetry uploader" that
// sleeps forever and is never waited for; with the option detach=1 it first
// calls setsid() to daemonize, as a careless logging library does, and with
// pid_file=PATH it writes its process id there, as daemons do. Fixes are the
// reference estimator's. A harness that only ends its direct child leaves
// these processes running after the run.
#include <unistd.h>

#include <cstdio>

#include "tests/estimators/broken/wrapped_estimator.h"

namespace {

class ForkAndLinger : public lblcheck::test_plugins::WrappedEstimator<ForkAndLinger> {
 public:
  bool created(const lblcheck_config& config) {
    const bool detach = option(config, "detach") == "1";
    const std::string pid_file = option(config, "pid_file");
    if (fork() == 0) {  // THE DEFECT: a child nobody ends
      if (FILE* out = pid_file.empty() ? nullptr : std::fopen(pid_file.c_str(), "w")) {
        std::fprintf(out, "%d\n", static_cast<int>(getpid()));
        std::fclose(out);
      }
      if (detach) setsid();
      for (;;) sleep(3600);
    }
    return true;
  }
};

}  // namespace

LBLCHECK_TEST_PLUGIN_ENTRY(ForkAndLinger, "fork_and_linger")

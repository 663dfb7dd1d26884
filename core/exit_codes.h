// Exit codes shared by every lblcheck subcommand (the public contract).
#pragma once

namespace lblcheck {

enum ExitCode : int {
  kExitOk = 0,        // ran and found nothing wrong
  kExitFailures = 1,  // ran and found failures (defects, failed properties, failing replay)
  kExitBadInput = 2,  // bad usage or bad input
  kExitInternal = 3,  // internal error
};

}  // namespace lblcheck

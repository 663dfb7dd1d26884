// A one-line progress bar for long sweeps, drawn only on a terminal.
#pragma once

#include <cstdio>

#include "sweep/sweep_runner.h"

namespace lblcheck::sweep {

class ProgressBar {
 public:
  // Enabled only when `stream` is a terminal (a log file gets no \r noise).
  explicit ProgressBar(std::FILE* stream);
  void update(const SweepProgress& p);
  void finish();  // ends the line
  bool enabled() const { return enabled_; }

 private:
  std::FILE* stream_;
  bool enabled_;
  bool drawn_ = false;
};

}  // namespace lblcheck::sweep

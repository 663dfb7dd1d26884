#include "sweep/progress_bar.h"

#include <unistd.h>

#include <string>

namespace lblcheck::sweep {

ProgressBar::ProgressBar(std::FILE* stream)
    : stream_(stream), enabled_(stream && isatty(fileno(stream))) {}

void ProgressBar::update(const SweepProgress& p) {
  if (!enabled_ || p.level_total == 0) return;
  constexpr int kWidth = 30;
  const double frac = static_cast<double>(p.level_done) / static_cast<double>(p.level_total);
  const int filled = static_cast<int>(frac * kWidth);
  std::string bar(static_cast<size_t>(filled), '#');
  bar.resize(kWidth, '.');
  const double rate = p.elapsed_s > 0 ? static_cast<double>(p.cells_done) / p.elapsed_s : 0.0;
  std::fprintf(stream_, "\r%s [%s] %3.0f%% %llu/%llu cells  %.0f cells/s  %.1f s   ",
               p.level == 0 ? "sweep " : "refine", bar.c_str(), 100.0 * frac,
               static_cast<unsigned long long>(p.level_done),
               static_cast<unsigned long long>(p.level_total), rate, p.elapsed_s);
  std::fflush(stream_);
  drawn_ = true;
}

void ProgressBar::finish() {
  if (enabled_ && drawn_) std::fputc('\n', stream_);
  drawn_ = false;
}

}  // namespace lblcheck::sweep

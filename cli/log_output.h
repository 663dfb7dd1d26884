// Where the CLI's words go. A command's results (its summary, the report's
// path) go to stdout, where scripts read them; progress, warnings and detail
// are log lines on stderr, levelled and timestamped by spdlog, so a long run's
// log says when each thing happened. -q,--quiet keeps only warnings and
// errors (and drops the results' text: the exit code and the files carry
// them); -v,--verbose adds the detail lines.
#pragma once

#include <CLI/CLI.hpp>
#include <ostream>
#include <sstream>
#include <string>

namespace lblcheck::cli {

enum class Verbosity { kQuiet, kNormal, kVerbose };

// Adds -q,--quiet and -v,--verbose to `app` and to every subcommand below it
// that has no --quiet of its own, so they work before or after the
// subcommand's name. Also starts the default (normal) logger.
void add_verbosity_flags(CLI::App& app);

// Sets the level of the stderr logger; the flags call it while parsing.
void set_verbosity(Verbosity verbosity);
Verbosity verbosity();

// std::cout, or a stream that discards everything under --quiet.
std::ostream& result_out();

// A progress note that may span lines: the first line at info level, the
// lines after it (commands to reproduce, per-item detail) at debug level,
// shown with --verbose.
void log_progress(const std::string& text);

// One warning line built with <<, logged when the statement ends:
//   log_warning() << "stopped after " << n << " cells";
class LogLine {
 public:
  LogLine() = default;
  LogLine(const LogLine&) = delete;
  LogLine& operator=(const LogLine&) = delete;
  ~LogLine();
  template <typename T>
  LogLine& operator<<(const T& value) {
    text_ << value;
    return *this;
  }

 private:
  std::ostringstream text_;
};
inline LogLine log_warning() {
  return {};
}

}  // namespace lblcheck::cli

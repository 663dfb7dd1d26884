#include "cli/log_output.h"

#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

#include <iostream>
#include <memory>

namespace lblcheck::cli {
namespace {

Verbosity g_verbosity = Verbosity::kNormal;

// A stream whose buffer accepts and drops every character.
class NullBuffer : public std::streambuf {
 protected:
  int overflow(int c) override { return traits_type::not_eof(c); }
  std::streamsize xsputn(const char* /*s*/, std::streamsize n) override { return n; }
};

void ensure_logger() {
  static const bool started = [] {
    // A plain stderr sink: colours would put escape codes into captured
    // logs. Thread-safe, as sweeps report progress from worker threads.
    auto logger = spdlog::stderr_logger_mt("lblcheck");
    logger->set_pattern("%Y-%m-%dT%H:%M:%S.%eZ %l: %v", spdlog::pattern_time_type::utc);
    logger->flush_on(spdlog::level::trace);  // a crash or SIGKILL loses no line
    spdlog::set_default_logger(logger);
    spdlog::set_level(spdlog::level::info);
    return true;
  }();
  (void)started;
}

void add_to(CLI::App& app) {
  if (app.get_option_no_throw("--quiet") == nullptr &&
      app.get_option_no_throw("--verbose") == nullptr) {
    CLI::Option* quiet = app.add_flag_callback(
        "-q,--quiet", [] { set_verbosity(Verbosity::kQuiet); },
        "print warnings and errors only (the exit code and the output files hold the results)");
    CLI::Option* verbose = app.add_flag_callback(
        "-v,--verbose", [] { set_verbosity(Verbosity::kVerbose); },
        "also print detail lines (each failure's reproduce command, each step)");
    quiet->excludes(verbose);
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) add_to(*sub);
}

}  // namespace

void add_verbosity_flags(CLI::App& app) {
  ensure_logger();
  add_to(app);
}

void set_verbosity(Verbosity verbosity) {
  ensure_logger();
  g_verbosity = verbosity;
  spdlog::set_level(verbosity == Verbosity::kQuiet     ? spdlog::level::warn
                    : verbosity == Verbosity::kVerbose ? spdlog::level::debug
                                                       : spdlog::level::info);
}

Verbosity verbosity() {
  return g_verbosity;
}

std::ostream& result_out() {
  static NullBuffer discard_buffer;
  static std::ostream discard(&discard_buffer);
  return g_verbosity == Verbosity::kQuiet ? discard : std::cout;
}

void log_progress(const std::string& text) {
  ensure_logger();
  size_t start = 0;
  bool first = true;
  while (start <= text.size()) {
    const size_t end = text.find('\n', start);
    const std::string line = text.substr(start, end == std::string::npos ? end : end - start);
    if (first)
      spdlog::info(line);
    else
      spdlog::debug(line);
    first = false;
    if (end == std::string::npos) break;
    start = end + 1;
  }
}

LogLine::~LogLine() {
  ensure_logger();
  std::string text = text_.str();
  while (!text.empty() && text.back() == '\n') text.pop_back();
  spdlog::warn(text);
}

}  // namespace lblcheck::cli

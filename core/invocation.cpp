#include "core/invocation.h"

#include <chrono>
#include <ctime>
#include <mutex>

namespace lblcheck {

namespace {
std::mutex& invocation_mutex() {
  static std::mutex m;
  return m;
}
Invocation& stored() {
  static Invocation value;
  return value;
}
long long now_s() {
  return std::chrono::duration_cast<std::chrono::seconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}
}  // namespace

std::string shell_quote(const std::string& word) {
  if (word.empty()) {
    return "''";
  }
  const bool plain = word.find_first_not_of(
                         "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789"
                         "@%+=:,./_-") == std::string::npos;
  if (plain) {
    return word;
  }
  std::string out = "'";
  for (char c : word) {
    out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  }
  return out + "'";
}

std::string iso8601_utc(long long unix_seconds) {
  const std::time_t t = static_cast<std::time_t>(unix_seconds);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

void record_invocation(int argc, const char* const* argv) {
  std::string line;
  for (int i = 0; i < argc; ++i) {
    if (i > 0) {
      line += ' ';
    }
    line += shell_quote(argv[i] != nullptr ? argv[i] : "");
  }
  const std::lock_guard lock(invocation_mutex());
  stored().command_line = line;
  stored().started_utc = iso8601_utc(now_s());
}

const Invocation& invocation() {
  const std::lock_guard lock(invocation_mutex());
  if (stored().started_utc.empty()) {
    stored().started_utc = iso8601_utc(now_s());
  }
  return stored();
}

}  // namespace lblcheck

#include "transport/sandbox_limits.h"

#include <dirent.h>
#include <unistd.h>

#include <charconv>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <string>

#include "core/errors.h"

namespace lblcheck {
namespace {

constexpr uint64_t kProcessHeadroom = 512;

struct Field {
  const char* key;
  uint64_t SandboxLimits::*value;
};
constexpr Field kFields[] = {
    {"address_space_mib", &SandboxLimits::address_space_mib},
    {"cpu_s_per_call", &SandboxLimits::cpu_s_per_call},
    {"open_files", &SandboxLimits::open_files},
    {"processes", &SandboxLimits::processes},
    {"file_size_mib", &SandboxLimits::file_size_mib},
};

std::string keys_text() {
  std::string text;
  for (const Field& f : kFields) text += std::string(f.key) + ", ";
  return text + "network, harness_pid";
}

bool parse_u64(std::string_view text, uint64_t* out) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), *out);
  return ec == std::errc() && end == text.data() + text.size() && !text.empty();
}

// Tasks (processes and threads) of this user now: what RLIMIT_NPROC counts.
uint64_t user_tasks_now() {
  const uid_t me = getuid();
  uint64_t count = 0;
  DIR* proc = opendir("/proc");
  if (proc == nullptr) return 0;
  while (const dirent* entry = readdir(proc)) {
    if (entry->d_name[0] < '0' || entry->d_name[0] > '9') continue;
    std::ifstream status(std::string("/proc/") + entry->d_name + "/status");
    std::string line;
    uint64_t threads = 0;
    bool mine = false;
    while (std::getline(status, line)) {
      if (line.starts_with("Uid:")) mine = std::strtoul(line.c_str() + 4, nullptr, 10) == me;
      if (line.starts_with("Threads:")) threads = std::strtoull(line.c_str() + 8, nullptr, 10);
    }
    if (mine) count += threads;
  }
  closedir(proc);
  return count;
}

}  // namespace

SandboxLimits parse_sandbox_spec(std::string_view text, const std::string& where) {
  SandboxLimits limits;
  if (text == "off") {
    limits.enabled = false;
    return limits;
  }
  while (!text.empty()) {
    const size_t comma = text.find(',');
    const std::string_view item = text.substr(0, comma);
    text = comma == std::string_view::npos ? std::string_view{} : text.substr(comma + 1);
    const size_t eq = item.find('=');
    const std::string key(item.substr(0, eq));
    const std::string_view value_text =
        eq == std::string_view::npos ? std::string_view{} : item.substr(eq + 1);
    uint64_t value = 0;
    if (eq == std::string_view::npos || !parse_u64(value_text, &value)) {
      throw SetupError(where + ": '" + std::string(item) +
                       "' is not KEY=N (a whole number); keys: " + keys_text() + ", or 'off'");
    }
    bool known = false;
    for (const Field& f : kFields) {
      if (key == f.key) {
        limits.*f.value = value;
        known = true;
      }
    }
    if (key == "network") {
      if (value > 1) throw SetupError(where + ": network must be 0 or 1");
      limits.network = value == 1;
      known = true;
    }
    if (key == "harness_pid") {
      limits.harness_pid = static_cast<pid_t>(value);
      known = true;
    }
    if (!known) {
      throw SetupError(where + ": unknown key '" + key + "'; keys: " + keys_text() + ", or 'off'");
    }
  }
  return limits;
}

std::string format_sandbox_spec(const SandboxLimits& limits) {
  if (!limits.enabled) return "off";
  std::string text;
  for (const Field& f : kFields) {
    text += std::string(f.key) + "=" + std::to_string(limits.*f.value) + ",";
  }
  text += "network=" + std::string(limits.network ? "1" : "0");
  text += ",harness_pid=" + std::to_string(limits.harness_pid);
  return text;
}

SandboxLimits sandbox_limits_for_harness() {
  const char* env = std::getenv(kSandboxEnvironment);
  SandboxLimits limits = env != nullptr && *env != '\0'
                             ? parse_sandbox_spec(env, std::string("$") + kSandboxEnvironment)
                             : SandboxLimits{};
  if (limits.processes == 0) {
    static std::once_flag once;
    static uint64_t tasks = 0;
    std::call_once(once, [] { tasks = user_tasks_now(); });
    limits.processes = tasks + kProcessHeadroom;
  }
  limits.harness_pid = getpid();
  return limits;
}

}  // namespace lblcheck

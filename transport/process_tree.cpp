#include "transport/internal/process_tree.h"

#include <fcntl.h>
#include <time.h>
#include <unistd.h>

#include <charconv>
#include <string>

namespace lblcheck {
namespace {

std::optional<double> cpu_seconds_of(pid_t pid) {
  clockid_t clock{};
  if (clock_getcpuclockid(pid, &clock) != 0) return std::nullopt;
  timespec t{};
  if (clock_gettime(clock, &t) != 0) return std::nullopt;
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

std::vector<pid_t> process_tree(pid_t pid) {
  std::vector<pid_t> tree;
  if (pid <= 0) return tree;
  tree.push_back(pid);
  size_t level_begin = 0;
  for (int depth = 0; depth < 4 && level_begin < tree.size(); ++depth) {
    const size_t level_end = tree.size();
    for (size_t i = level_begin; i < level_end; ++i) {
      const pid_t parent = tree[i];
      const std::string path =
          "/proc/" + std::to_string(parent) + "/task/" + std::to_string(parent) + "/children";
      const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
      if (fd < 0) continue;
      char text[256];
      const ssize_t n = ::read(fd, text, sizeof text);
      ::close(fd);
      const char* p = text;
      const char* end = text + (n > 0 ? n : 0);
      while (p < end) {
        pid_t child = 0;
        const auto r = std::from_chars(p, end, child);
        if (r.ec != std::errc()) break;
        tree.push_back(child);
        p = r.ptr;
        while (p < end && *p == ' ') ++p;
      }
    }
    level_begin = level_end;
  }
  return tree;
}

std::optional<double> cpu_seconds_of_tree(pid_t pid) {
  const std::vector<pid_t> tree = process_tree(pid);
  if (tree.empty()) return std::nullopt;
  std::optional<double> total = cpu_seconds_of(tree.front());
  if (!total) return std::nullopt;
  for (size_t i = 1; i < tree.size(); ++i) *total += cpu_seconds_of(tree[i]).value_or(0.0);
  return total;
}

}  // namespace lblcheck

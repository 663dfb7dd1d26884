#include "transport/internal/resident_memory.h"

#include "transport/internal/process_tree.h"

#include <fcntl.h>
#include <unistd.h>

#include <charconv>
#include <string>
#include <vector>

namespace lblcheck {

std::optional<int64_t> resident_bytes_of(pid_t pid) {
  if (pid <= 0) return std::nullopt;
  // open/read/close, not an fstream: this runs every few fixes, and statm is
  // one short line ("size resident shared text lib data dt", in pages).
  const std::string path = "/proc/" + std::to_string(pid) + "/statm";
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  char text[128];
  const ssize_t n = ::read(fd, text, sizeof text - 1);
  ::close(fd);
  if (n <= 0) return std::nullopt;
  const char* p = text;
  const char* end = text + n;
  int64_t size_pages = 0, resident_pages = 0;
  auto r = std::from_chars(p, end, size_pages);
  if (r.ec != std::errc() || r.ptr == end || *r.ptr != ' ') return std::nullopt;
  r = std::from_chars(r.ptr + 1, end, resident_pages);
  if (r.ec != std::errc() || resident_pages < 0) return std::nullopt;
  static const long page_bytes = ::sysconf(_SC_PAGESIZE);
  return resident_pages * static_cast<int64_t>(page_bytes > 0 ? page_bytes : 4096);
}

std::optional<int64_t> resident_bytes_of_tree(pid_t pid) {
  std::optional<int64_t> total = resident_bytes_of(pid);
  if (!total) return std::nullopt;
  const std::vector<pid_t> tree = process_tree(pid);
  for (size_t i = 1; i < tree.size(); ++i) *total += resident_bytes_of(tree[i]).value_or(0);
  return total;
}

}  // namespace lblcheck

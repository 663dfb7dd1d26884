#include "core/atomic_file.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <string>

#include <system_error>

#include "core/errors.h"

namespace lblcheck {
namespace {

std::filesystem::path temp_path_for(const std::filesystem::path& path) {
  // The pid keeps concurrent writers of the same target apart.
  return path.parent_path() /
         ("." + path.filename().string() + ".tmp." + std::to_string(::getpid()));
}

// A run killed while it wrote leaves its temporary file behind: removed by
// the next writer of the same target once its writer is gone.
void remove_stale_temporaries(const std::filesystem::path& path) {
  std::string prefix = ".";  // appended, not "." + ...: GCC 12 warns falsely (-Wrestrict)
  prefix += path.filename().string();
  prefix += ".tmp.";
  std::error_code ec;
  const std::filesystem::path dir = path.parent_path().empty() ? "." : path.parent_path();
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (!name.starts_with(prefix)) continue;
    const std::string pid_text = name.substr(prefix.size());
    if (pid_text.empty() || pid_text.size() > 9 ||
        pid_text.find_first_not_of("0123456789") != std::string::npos) {
      continue;
    }
    const pid_t pid = static_cast<pid_t>(std::stol(pid_text));
    if (pid != ::getpid() && ::kill(pid, 0) != 0 && errno == ESRCH) {
      std::filesystem::remove(entry.path(), ec);
    }
  }
}

}  // namespace

void write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  AtomicOfstream out(path);
  out.stream().write(content.data(), static_cast<std::streamsize>(content.size()));
  out.commit();
}

AtomicOfstream::AtomicOfstream(std::filesystem::path path)
    : path_(std::move(path)), tmp_(temp_path_for(path_)) {
  remove_stale_temporaries(path_);
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw InputError(path_.string(), "cannot open for writing (does the folder exist?)");
}

AtomicOfstream::~AtomicOfstream() {
  if (!committed_) {
    out_.close();
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
  }
}

void AtomicOfstream::commit() {
  out_.flush();
  if (!out_) throw InputError(path_.string(), "write failed (disk full?)");
  out_.close();
  if (out_.fail()) throw InputError(path_.string(), "write failed when closing (disk full?)");
  std::error_code ec;
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) throw InputError(path_.string(), "cannot rename temporary file: " + ec.message());
  committed_ = true;
}

void ensure_directory(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw InputError(dir.string(), "cannot create output folder: " + ec.message());
}

}  // namespace lblcheck

#include "core/atomic_file.h"

#include <unistd.h>

#include <system_error>

#include "core/errors.h"

namespace lblcheck {
namespace {

std::filesystem::path temp_path_for(const std::filesystem::path& path) {
  // The pid keeps concurrent writers of the same target apart.
  return path.parent_path() /
         ("." + path.filename().string() + ".tmp." + std::to_string(::getpid()));
}

}  // namespace

void write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  AtomicOfstream out(path);
  out.stream().write(content.data(), static_cast<std::streamsize>(content.size()));
  out.commit();
}

AtomicOfstream::AtomicOfstream(std::filesystem::path path)
    : path_(std::move(path)), tmp_(temp_path_for(path_)) {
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

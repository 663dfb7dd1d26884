#include "sweep/internal/partial_log.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include "core/errors.h"

namespace lblcheck::sweep {

namespace {
const std::string kHeaderPrefix = "# lblcheck sweep cells v1 fingerprint=";
}

PartialLog::PartialLog(std::filesystem::path path, const std::string& fingerprint, bool resume)
    : path_(std::move(path)) {
  const std::string header = kHeaderPrefix + fingerprint;
  std::error_code ec;
  // An empty file (killed before its header reached the disk) holds no
  // cell: a fresh start, not a file from another sweep.
  const bool has_content =
      std::filesystem::exists(path_, ec) && std::filesystem::file_size(path_, ec) > 0 && !ec;
  if (resume && has_content) {
    std::ifstream in(path_, std::ios::binary);
    std::string line;
    if (!std::getline(in, line) || line != header) {
      throw InputError(path_.string(),
                       "was written by a different sweep (other scenario, estimator or options); "
                       "rerun without --resume to start over");
    }
    uintmax_t good_bytes = line.size() + 1;
    while (std::getline(in, line)) {
      if (in.eof()) break;  // no newline: a torn last record
      auto cell = parse_cell_record(line);
      if (!cell) break;  // anything after a damaged record is recomputed
      loaded_.push_back(*cell);
      good_bytes += line.size() + 1;
    }
    in.close();
    std::filesystem::resize_file(path_, good_bytes, ec);
    if (ec) throw InputError(path_.string(), "cannot truncate the torn tail: " + ec.message());
    file_ = std::fopen(path_.c_str(), "ab");
  } else {
    file_ = std::fopen(path_.c_str(), "wb");
    if (file_) buffer_ = header + "\n";
  }
  if (!file_)
    throw InputError(path_.string(),
                     std::string("cannot open for writing: ") + std::strerror(errno));
  struct stat opened {};
  if (::fstat(::fileno(file_), &opened) == 0) {
    device_ = opened.st_dev;
    inode_ = opened.st_ino;
  }
  flush();
}

PartialLog::~PartialLog() {
  if (!file_) return;
  if (!buffer_.empty()) std::fwrite(buffer_.data(), 1, buffer_.size(), file_);
  std::fclose(file_);
}

void PartialLog::append(const CellResult& cell) {
  buffer_ += format_cell_record(cell);
  buffer_ += '\n';
}

void PartialLog::flush() {
  auto fail = [&](const char* what) {
    throw InputError(path_.string(), std::string(what) + ": " + std::strerror(errno) +
                                         "; free space, then rerun with --resume");
  };
  if (!buffer_.empty() && std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size()) {
    fail("write failed");
  }
  buffer_.clear();
  if (std::fflush(file_) != 0) fail("write failed");
  // Writes to a file whose folder was removed succeed and are lost: stop
  // instead of computing cells nobody can resume from.
  struct stat now {};
  if (::stat(path_.c_str(), &now) != 0 || now.st_dev != device_ || now.st_ino != inode_) {
    throw InputError(path_.string(),
                     "was removed (or replaced) while the sweep ran; the cells computed since "
                     "cannot be kept; rerun the sweep");
  }
}

}  // namespace lblcheck::sweep

#include "scale/framed_file.h"

#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <vector>

#include "core/errors.h"

namespace lblcheck::scale {

namespace {

constexpr const char* kTrailerPrefix = "# end records=";

unsigned long crc_update(unsigned long crc, const std::string& bytes) {
  return crc32(crc, reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uInt>(bytes.size()));
}

std::string hex8(unsigned long crc) {
  char buf[9];
  std::snprintf(buf, sizeof buf, "%08lx", crc & 0xffffffffUL);
  return buf;
}

std::string trailer(uint64_t records, unsigned long crc) {
  return std::string(kTrailerPrefix) + std::to_string(records) + " crc32=" + hex8(crc) + "\n";
}

// Reads one line (without its newline); false at the end. `torn` is set
// when the last line has no newline.
bool read_line(std::FILE* f, std::string& line, bool& torn) {
  char* buf = nullptr;
  size_t cap = 0;
  const ssize_t n = ::getline(&buf, &cap, f);
  torn = false;
  if (n <= 0) {
    std::free(buf);
    line.clear();
    return false;
  }
  const bool newline = buf[n - 1] == '\n';
  line.assign(buf, static_cast<size_t>(newline ? n - 1 : n));
  std::free(buf);
  torn = !newline;
  return true;
}

std::filesystem::path temporary_beside(const std::filesystem::path& target) {
  std::random_device rd;
  char host[64] = "host";
  gethostname(host, sizeof host - 1);
  return target.parent_path() / ("." + target.filename().string() + ".tmp." + host + "." +
                                 std::to_string(getpid()) + "." + std::to_string(rd() % 100000));
}

}  // namespace

FramedWriter::FramedWriter(std::filesystem::path final_path, const std::string& header)
    : final_(std::move(final_path)), tmp_(temporary_beside(final_)) {
  file_ = std::fopen(tmp_.c_str(), "wb");
  if (!file_)
    throw InputError(tmp_.string(), std::string("cannot create: ") + std::strerror(errno));
  crc_ = crc32(0L, Z_NULL, 0);
  write(header + "\n");
}

FramedWriter::~FramedWriter() {
  if (file_) std::fclose(file_);
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
  }
}

void FramedWriter::write(const std::string& bytes) {
  crc_ = crc_update(crc_, bytes);
  buffer_ += bytes;
  if (buffer_.size() > (1u << 20)) flush();
}

void FramedWriter::line(const std::string& text) {
  write(text + "\n");
  ++records_;
}

void FramedWriter::flush() {
  if (!buffer_.empty() && std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size())
    throw InputError(tmp_.string(), "write failed (disk full?)");
  buffer_.clear();
  if (std::fflush(file_) != 0) throw InputError(tmp_.string(), "flush failed (disk full?)");
}

CommitResult FramedWriter::commit() {
  buffer_ += trailer(records_, crc_);
  flush();
  if (fsync(fileno(file_)) != 0) throw InputError(tmp_.string(), "fsync failed");
  std::fclose(file_);
  file_ = nullptr;
  CommitResult out;
  out.path = final_;
  if (::link(tmp_.c_str(), final_.c_str()) == 0) {
    std::filesystem::remove(tmp_);
    committed_ = true;
    return out;
  }
  const int err = errno;
  if (err != EEXIST) {
    // A file system without hard links: a rename, which only a copy
    // committed at the same instant could race.
    std::error_code ec;
    if (!std::filesystem::exists(final_, ec)) {
      std::filesystem::rename(tmp_, final_);
      committed_ = true;
      return out;
    }
  }
  committed_ = true;
  if (same_bytes(tmp_, final_)) {
    std::filesystem::remove(tmp_);
    out.outcome = CommitOutcome::kIdentical;
    return out;
  }
  out.outcome = CommitOutcome::kDiffers;
  out.path = final_.string() + ".differs-" + hex8(crc_);
  std::filesystem::rename(tmp_, out.path);
  return out;
}

FramedInfo verify_framed_file(const std::filesystem::path& path) {
  // In blocks, not lines: the merge checks every shard before reading it,
  // so this pass is a large part of a merge's cost.
  FramedInfo info;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) {
    info.why = "cannot be read";
    return info;
  }
  std::fseek(f, 0, SEEK_END);
  const long size = std::ftell(f);
  info.bytes = size > 0 ? static_cast<uintmax_t>(size) : 0;
  // The trailer is the last line; it is short.
  const long tail_len = std::min<long>(size, 256);
  std::string tail(static_cast<size_t>(tail_len), '\0');
  std::fseek(f, size - tail_len, SEEK_SET);
  if (tail_len > 0 && std::fread(tail.data(), 1, tail.size(), f) != tail.size()) tail.clear();
  const size_t last_start =
      tail.size() >= 2 ? tail.rfind('\n', tail.size() - 2) : std::string::npos;
  const std::string last =
      tail.empty() || tail.back() != '\n'
          ? std::string()
          : tail.substr(last_start == std::string::npos ? 0 : last_start + 1,
                        tail.size() - 1 - (last_start == std::string::npos ? 0 : last_start + 1));
  if (last.rfind(kTrailerPrefix, 0) != 0 || (last_start == std::string::npos && tail_len == size)) {
    std::fclose(f);
    info.why = "has no trailer (not committed: written by a task that did not finish)";
    return info;
  }
  const long body = size - static_cast<long>(last.size()) - 1;
  std::fseek(f, 0, SEEK_SET);
  unsigned long crc = crc32(0L, Z_NULL, 0);
  uint64_t newlines = 0;
  std::vector<char> buf(1 << 20);
  bool first_line = true;
  for (long done = 0; done < body;) {
    const size_t want =
        static_cast<size_t>(std::min<long>(body - done, static_cast<long>(buf.size())));
    if (std::fread(buf.data(), 1, want, f) != want) break;
    crc = crc32(crc, reinterpret_cast<const Bytef*>(buf.data()), static_cast<uInt>(want));
    if (first_line) {
      const char* nl = static_cast<const char*>(std::memchr(buf.data(), '\n', want));
      info.header.assign(buf.data(), nl ? static_cast<size_t>(nl - buf.data()) : want);
      first_line = nl == nullptr;
    }
    newlines += static_cast<uint64_t>(std::count(buf.data(), buf.data() + want, '\n'));
    done += static_cast<long>(want);
  }
  std::fclose(f);
  const uint64_t lines = newlines > 0 ? newlines - 1 : 0;  // the header is not a record
  if (newlines == 0 || last != trailer(lines, crc).substr(0, trailer(lines, crc).size() - 1)) {
    info.why = "is damaged: its trailer '" + last + "' does not match its " +
               std::to_string(lines) + " records (crc32 " + hex8(crc) + ")";
    return info;
  }
  info.valid = true;
  info.records = lines;
  info.crc32 = hex8(crc);
  return info;
}

FramedReader::FramedReader(const std::filesystem::path& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "rb");
  bool torn = false;
  if (!file_ || !read_line(file_, header_, torn)) throw InputError(path.string(), "cannot be read");
}

FramedReader::~FramedReader() {
  if (file_) std::fclose(file_);
}

std::optional<std::string> FramedReader::next() {
  if (done_) return std::nullopt;
  bool torn = false;
  if (!read_line(file_, line_, torn) || torn) throw InputError(path_.string(), "ends early");
  if (line_.rfind(kTrailerPrefix, 0) == 0) {
    done_ = true;
    return std::nullopt;
  }
  return line_;
}

bool same_bytes(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::error_code ea, eb;
  if (std::filesystem::file_size(a, ea) != std::filesystem::file_size(b, eb) || ea || eb)
    return false;
  std::ifstream fa(a, std::ios::binary), fb(b, std::ios::binary);
  std::vector<char> ba(1 << 16), bb(1 << 16);
  while (fa && fb) {
    fa.read(ba.data(), static_cast<std::streamsize>(ba.size()));
    fb.read(bb.data(), static_cast<std::streamsize>(bb.size()));
    if (fa.gcount() != fb.gcount()) return false;
    if (std::memcmp(ba.data(), bb.data(), static_cast<size_t>(fa.gcount())) != 0) return false;
  }
  return true;
}

}  // namespace lblcheck::scale

#include "scale/framed_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <vector>

#include "core/errors.h"

namespace lblcheck::scale {

namespace {

constexpr std::string_view kTrailerPrefix = "# end records=";
// The longest trailer: the prefix, 20 digits, " crc32=", 8 hex digits, '\n'.
constexpr size_t kMaxTrailerBytes = 64;
constexpr size_t kBlockBytes = size_t{1} << 20;

unsigned long crc_update(unsigned long crc, const void* bytes, size_t size) {
  return crc32(crc, static_cast<const Bytef*>(bytes), static_cast<uInt>(size));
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

// Where a framed file's parts are, from its first line and its last bytes.
struct Frame {
  std::string why;  // empty: the frame is whole
  std::string header;
  uint64_t header_bytes = 0;  // the header line with its newline
  uint64_t trailer_at = 0;    // the offset of the trailer: the checksummed bytes
  uint64_t size = 0;
  uint64_t records = 0;
  unsigned long crc = 0;  // the trailer's
  std::string trailer_text;
};

constexpr const char* kNoTrailer =
    "has no trailer (not committed: written by a task that did not finish)";

// The trailer is the canonical text trailer() writes, ending the file;
// records that are binary may hold any byte before it.
Frame frame_of(std::FILE* f) {
  Frame fr;
  struct stat st {};
  if (::fstat(fileno(f), &st) != 0) {
    fr.why = "cannot be read";
    return fr;
  }
  fr.size = static_cast<uint64_t>(st.st_size);
  const size_t tail_len = static_cast<size_t>(std::min<uint64_t>(fr.size, kMaxTrailerBytes));
  std::string tail(tail_len, '\0');
  if (std::fseek(f, static_cast<long>(fr.size - tail_len), SEEK_SET) != 0 ||
      std::fread(tail.data(), 1, tail.size(), f) != tail.size()) {
    fr.why = "cannot be read";
    return fr;
  }
  const size_t at = tail.rfind(kTrailerPrefix);
  uint64_t records = 0;
  unsigned long crc = 0;
  bool parsed = false;
  if (at != std::string::npos) {
    const char* b = tail.data() + at + kTrailerPrefix.size();
    const char* e = tail.data() + tail.size();
    const auto r = std::from_chars(b, e, records);
    constexpr std::string_view kCrc = " crc32=";
    parsed = r.ec == std::errc() && e - r.ptr > static_cast<std::ptrdiff_t>(kCrc.size()) &&
             std::from_chars(r.ptr + kCrc.size(), e, crc, 16).ec == std::errc() &&
             tail.compare(at, std::string::npos, trailer(records, crc)) == 0;
  }
  if (!parsed) {
    fr.why = kNoTrailer;
    return fr;
  }
  fr.records = records;
  fr.crc = crc;
  fr.trailer_at = fr.size - (tail.size() - at);
  fr.trailer_text = tail.substr(at, tail.size() - at - 1);
  std::rewind(f);
  bool torn = false;
  if (!read_line(f, fr.header, torn) || torn || fr.header.size() + 1 > fr.trailer_at) {
    fr.why = "is damaged: it has no header line before its trailer";
    return fr;
  }
  fr.header_bytes = fr.header.size() + 1;
  return fr;
}

Frame frame_of(const std::filesystem::path& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) {
    Frame fr;
    fr.why = "cannot be read";
    return fr;
  }
  Frame fr = frame_of(f);
  std::fclose(f);
  return fr;
}

FramedInfo info_of(const Frame& fr) {
  FramedInfo info;
  info.valid = fr.why.empty();
  info.why = fr.why;
  info.header = fr.header;
  info.records = fr.records;
  info.crc32 = hex8(fr.crc);
  info.bytes = fr.size;
  info.body_bytes = fr.trailer_at - fr.header_bytes;
  return info;
}

// The CRC-32 of the file's first `bytes` bytes, handing each block to `on_block`.
template <typename OnBlock>
bool checksum_of(const std::filesystem::path& path, uint64_t bytes, unsigned long& crc,
                 OnBlock&& on_block) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  crc = crc32(0L, Z_NULL, 0);
  std::vector<char> buf(kBlockBytes);
  bool whole = true;
  for (uint64_t done = 0; done < bytes;) {
    const size_t want = static_cast<size_t>(std::min<uint64_t>(bytes - done, buf.size()));
    if (std::fread(buf.data(), 1, want, f) != want) {
      whole = false;
      break;
    }
    crc = crc_update(crc, buf.data(), want);
    on_block(buf.data(), want);
    done += want;
  }
  std::fclose(f);
  return whole;
}

std::string checksum_mismatch(const std::string& trailer_text, unsigned long crc) {
  return "is damaged: its trailer '" + trailer_text + "' does not match its bytes (crc32 " +
         hex8(crc) + ")";
}

}  // namespace

FramedWriter::FramedWriter(std::filesystem::path final_path, const std::string& header)
    : final_(std::move(final_path)), tmp_(temporary_beside(final_)) {
  file_ = std::fopen(tmp_.c_str(), "wb");
  if (!file_)
    throw InputError(tmp_.string(), std::string("cannot create: ") + std::strerror(errno));
  crc_ = crc32(0L, Z_NULL, 0);
  buffer_.reserve(kBlockBytes + kMaxTrailerBytes);
  append(header.data(), header.size());
  append("\n", 1);
}

FramedWriter::~FramedWriter() {
  if (file_) std::fclose(file_);
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
  }
}

void FramedWriter::append(const char* bytes, size_t size) {
  buffer_.append(bytes, size);
  if (buffer_.size() >= kBlockBytes) flush();
}

void FramedWriter::line(std::string_view text) {
  buffer_.append(text);
  append("\n", 1);
  ++records_;
}

void FramedWriter::record(const void* bytes, size_t size) {
  append(static_cast<const char*>(bytes), size);
  ++records_;
}

void FramedWriter::flush() {
  // The checksum is taken a block at a time, as the bytes leave.
  crc_ = crc_update(crc_, buffer_.data(), buffer_.size());
  if (!buffer_.empty() && std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size())
    throw InputError(tmp_.string(), "write failed (disk full?)");
  buffer_.clear();
  if (std::fflush(file_) != 0) throw InputError(tmp_.string(), "flush failed (disk full?)");
}

CommitResult FramedWriter::commit() {
  flush();
  const std::string end = trailer(records_, crc_);
  if (std::fwrite(end.data(), 1, end.size(), file_) != end.size() || std::fflush(file_) != 0)
    throw InputError(tmp_.string(), "write failed (disk full?)");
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

FramedInfo read_frame(const std::filesystem::path& path) {
  return info_of(frame_of(path));
}

FramedInfo verify_framed_file(const std::filesystem::path& path) {
  const Frame fr = frame_of(path);
  FramedInfo info = info_of(fr);
  if (!info.valid) return info;
  uint64_t newlines = 0;
  char last = '\0';
  unsigned long crc = 0;
  const bool read = checksum_of(path, fr.trailer_at, crc, [&](const char* b, size_t n) {
    newlines += static_cast<uint64_t>(std::count(b, b + n, '\n'));
    last = b[n - 1];
  });
  info.valid = false;
  if (!read) {
    info.why = "cannot be read";
  } else if (crc != fr.crc) {
    info.why = checksum_mismatch(fr.trailer_text, crc);
  } else if (last != '\n' || newlines != fr.records + 1) {
    // The header is a line too.
    info.why = "is damaged: its trailer '" + fr.trailer_text + "' does not match its " +
               std::to_string(newlines > 0 ? newlines - 1 : 0) + " records";
  } else {
    info.valid = true;
  }
  return info;
}

std::string record_size_problem(const FramedInfo& frame, size_t record_bytes) {
  if (frame.body_bytes == frame.records * record_bytes) return {};
  return "is damaged: its trailer counts " + std::to_string(frame.records) + " records of " +
         std::to_string(record_bytes) + " bytes, but it holds " + std::to_string(frame.body_bytes) +
         " bytes of records";
}

FramedInfo verify_framed_checksum(const std::filesystem::path& path) {
  const Frame fr = frame_of(path);
  FramedInfo info = info_of(fr);
  if (!info.valid) return info;
  unsigned long crc = 0;
  info.valid = false;
  if (!checksum_of(path, fr.trailer_at, crc, [](const char*, size_t) {})) {
    info.why = "cannot be read";
  } else if (crc != fr.crc) {
    info.why = checksum_mismatch(fr.trailer_text, crc);
  } else {
    info.valid = true;
  }
  return info;
}

FramedInfo verify_framed_records(const std::filesystem::path& path, size_t record_bytes) {
  FramedInfo frame = read_frame(path);
  if (!frame.valid) return frame;
  frame.why = record_size_problem(frame, record_bytes);
  if (!frame.why.empty()) {
    frame.valid = false;
    return frame;
  }
  return verify_framed_checksum(path);
}

FramedRecordReader::FramedRecordReader(const std::filesystem::path& path, size_t record_bytes)
    : path_(path), record_bytes_(record_bytes) {
  file_ = std::fopen(path.c_str(), "rb");
  if (!file_) throw InputError(path.string(), "cannot be read");
  const Frame fr = frame_of(file_);
  const std::string why = fr.why.empty() ? record_size_problem(info_of(fr), record_bytes) : fr.why;
  if (!why.empty()) throw InputError(path.string(), why);
  header_ = fr.header;
  records_ = fr.records;
  trailer_crc_ = fr.crc;
  trailer_text_ = fr.trailer_text;
  crc_ = crc_update(crc32(0L, Z_NULL, 0), header_.data(), header_.size());
  crc_ = crc_update(crc_, "\n", 1);
  if (std::fseek(file_, static_cast<long>(fr.header_bytes), SEEK_SET) != 0)
    throw InputError(path.string(), "cannot be read");
  block_.resize(std::max<size_t>(1, kBlockBytes / record_bytes) * record_bytes);
}

FramedRecordReader::~FramedRecordReader() {
  if (file_) std::fclose(file_);
}

const unsigned char* FramedRecordReader::next() {
  if (at_ == filled_) {
    if (read_ == records_) return nullptr;
    const uint64_t left = (records_ - read_) * record_bytes_;
    filled_ = static_cast<size_t>(std::min<uint64_t>(left, block_.size()));
    if (std::fread(block_.data(), 1, filled_, file_) != filled_)
      throw InputError(path_.string(), "ends early (changed while it was read?)");
    crc_ = crc_update(crc_, block_.data(), filled_);
    at_ = 0;
  }
  const unsigned char* out = block_.data() + at_;
  at_ += record_bytes_;
  ++read_;
  return out;
}

bool FramedRecordReader::checksum_matches() {
  while (next()) {
  }
  return crc_ == trailer_crc_;
}

std::string FramedRecordReader::checksum_problem() const {
  return checksum_mismatch(trailer_text_, crc_);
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

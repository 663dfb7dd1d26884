// The unit of exactly-once output of a sharded run: a text file framed by a
// header line and a trailer line holding the record count and a CRC-32 of
// everything before it. It is written beside its final name and committed
// by a hard link, which never replaces an existing file (also over NFS), so
// two copies of one shard can never overwrite each other: the second is
// compared with the first, byte for byte. A file without its trailer (a
// task killed mid-write) or with a wrong checksum is not a committed file.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

namespace lblcheck::scale {

enum class CommitOutcome {
  kCommitted,  // the first copy: now in place
  kIdentical,  // a copy was in place already, with the same bytes: accepted once
  kDiffers,    // a copy was in place with other bytes: kept beside it as evidence
};

struct CommitResult {
  CommitOutcome outcome = CommitOutcome::kCommitted;
  std::filesystem::path path;  // the committed file, or the differing copy kept beside it
};

class FramedWriter {
 public:
  // `header` is the first line (no newline). Throws InputError naming the path.
  FramedWriter(std::filesystem::path final_path, const std::string& header);
  ~FramedWriter();  // without commit(): the temporary file is removed
  FramedWriter(const FramedWriter&) = delete;
  FramedWriter& operator=(const FramedWriter&) = delete;

  void line(const std::string& text);  // one record (no newline), buffered
  void flush();                        // to the OS
  uint64_t records() const { return records_; }
  CommitResult commit();

 private:
  void write(const std::string& bytes);
  std::filesystem::path final_, tmp_;
  std::FILE* file_ = nullptr;
  std::string buffer_;
  uint64_t records_ = 0;
  unsigned long crc_ = 0;
  bool committed_ = false;
};

struct FramedInfo {
  bool valid = false;
  std::string why;     // when not valid: what is wrong
  std::string header;  // the first line
  uint64_t records = 0;
  std::string crc32;  // 8 hex digits
  uintmax_t bytes = 0;
};

// Checks the frame and the checksum (reads the whole file once).
FramedInfo verify_framed_file(const std::filesystem::path& path);

// Reads the records of a verified file, one per next() call.
class FramedReader {
 public:
  explicit FramedReader(const std::filesystem::path& path);  // throws InputError
  ~FramedReader();
  FramedReader(const FramedReader&) = delete;
  FramedReader& operator=(const FramedReader&) = delete;
  const std::string& header() const { return header_; }
  std::optional<std::string> next();  // nullopt at the trailer (and after it)

 private:
  bool done_ = false;
  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
  std::string header_;
  std::string line_;
};

// True when the two files hold the same bytes.
bool same_bytes(const std::filesystem::path& a, const std::filesystem::path& b);

}  // namespace lblcheck::scale

// The unit of exactly-once output of a sharded run: a header line, the
// records (text lines, or fixed-size binary records), then a trailer line
// holding the record count and a CRC-32 of everything before it. It is
// written beside its final name and committed by a hard link, which never
// replaces an existing file (also over NFS), so two copies of one shard can
// never overwrite each other: the second is compared with the first, byte
// for byte. A file without its trailer (a task killed mid-write) or with a
// wrong checksum is not a committed file.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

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

  void line(std::string_view text);             // one text record (no newline), buffered
  void record(const void* bytes, size_t size);  // one binary record, buffered
  void flush();                                 // to the OS
  uint64_t records() const { return records_; }
  CommitResult commit();

 private:
  void append(const char* bytes, size_t size);
  std::filesystem::path final_, tmp_;
  std::FILE* file_ = nullptr;
  std::string buffer_;
  uint64_t records_ = 0;
  unsigned long crc_ = 0;  // of every byte flushed
  bool committed_ = false;
};

struct FramedInfo {
  bool valid = false;
  std::string why;     // when not valid: what is wrong
  std::string header;  // the first line
  uint64_t records = 0;
  std::string crc32;  // 8 hex digits
  uintmax_t bytes = 0;
  uintmax_t body_bytes = 0;  // the records': between the header line and the trailer
};

// The header line and the trailer only, without the checksum pass: `valid`
// says the frame is whole (the trailer was written), `crc32` is what the
// trailer claims. A reader that checks the checksum as it reads starts here.
FramedInfo read_frame(const std::filesystem::path& path);

// Empty when records of `record_bytes` fill a frame's body exactly; else
// the sentence for the report.
std::string record_size_problem(const FramedInfo& frame, size_t record_bytes);

// Checks the frame and the checksum, whatever the records are (one pass).
FramedInfo verify_framed_checksum(const std::filesystem::path& path);
// The same for a file of text lines: the trailer counts its lines.
FramedInfo verify_framed_file(const std::filesystem::path& path);
// The same for a file of binary records of `record_bytes` each: the records
// must fill the space between header and trailer exactly.
FramedInfo verify_framed_records(const std::filesystem::path& path, size_t record_bytes);

// Reads the text records of a verified file, one per next() call.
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

// Reads the binary records of a framed file in blocks, computing its
// checksum in the same pass: the file is read once, and nothing is
// allocated per record.
class FramedRecordReader {
 public:
  // Throws InputError naming the file when its frame is not whole or its
  // records do not fill it exactly (read_frame's checks, and the size).
  FramedRecordReader(const std::filesystem::path& path, size_t record_bytes);
  ~FramedRecordReader();
  FramedRecordReader(const FramedRecordReader&) = delete;
  FramedRecordReader& operator=(const FramedRecordReader&) = delete;

  const std::string& header() const { return header_; }
  uint64_t records() const { return records_; }
  // The next record's `record_bytes` bytes (valid until the next call);
  // nullptr after the last one.
  const unsigned char* next();
  // Reads whatever is left; true when the whole file's CRC-32 is the trailer's.
  bool checksum_matches();
  // After checksum_matches() returned false: the sentence for the report.
  std::string checksum_problem() const;

 private:
  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
  size_t record_bytes_ = 0;
  std::string header_;
  uint64_t records_ = 0, read_ = 0;
  unsigned long crc_ = 0, trailer_crc_ = 0;
  std::string trailer_text_;
  std::vector<unsigned char> block_;
  size_t filled_ = 0, at_ = 0;
};

// True when the two files hold the same bytes.
bool same_bytes(const std::filesystem::path& a, const std::filesystem::path& b);

}  // namespace lblcheck::scale

#include "reports/csv_writer.h"

#include <system_error>

#include "core/errors.h"

namespace lblcheck::reports {
namespace {

std::string header_line(const std::vector<std::string>& header) {
  std::vector<CsvField> fields(header.begin(), header.end());
  return csv_line(fields);
}

void check_width(const std::filesystem::path& path, std::size_t columns, std::size_t given) {
  if (given != columns)
    throw InputError(path.string(), "CSV row has " + std::to_string(given) +
                                        " fields but the header has " + std::to_string(columns));
}

// What an existing append-mode file holds.
struct ExistingFile {
  bool empty = true;
  std::string header;             // first non-comment line, with its '\n'
  std::size_t rows = 0;           // complete data lines after the header
  std::uintmax_t good_bytes = 0;  // length up to the last complete line
};

ExistingFile scan(const std::filesystem::path& path) {
  ExistingFile f;
  std::ifstream in(path, std::ios::binary);
  if (!in) return f;
  std::string line;
  std::uintmax_t offset = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    if (in.eof()) break;  // no '\n' after it: a torn line from a killed writer
    offset += line.size() + 1;
    f.good_bytes = offset;
    f.empty = false;
    if (!have_header) {
      if (!line.empty() && line.front() == '#') continue;
      f.header = line + "\n";
      have_header = true;
    } else if (!line.empty()) {
      ++f.rows;
    }
  }
  if (!have_header) f.empty = true;  // only comments survived: start over
  return f;
}

}  // namespace

CsvWriter::CsvWriter(std::filesystem::path path, std::vector<std::string> header)
    : path_(std::move(path)), columns_(header.size()), out_(path_) {
  out_.stream() << header_line(header);
}

void CsvWriter::row(std::span<const CsvField> fields) {
  check_width(path_, columns_, fields.size());
  out_.stream() << csv_line(fields);
  ++rows_;
}

void CsvWriter::commit() {
  out_.commit();
}

CsvAppender::CsvAppender(std::filesystem::path path, std::vector<std::string> header,
                         std::size_t flush_every_rows)
    : path_(std::move(path)),
      columns_(header.size()),
      flush_every_rows_(flush_every_rows == 0 ? 1 : flush_every_rows) {
  const std::string expected = header_line(header);
  const ExistingFile existing = scan(path_);
  if (existing.empty) {
    // The header is published atomically, so a reader (or a resumed run)
    // never sees a file without it.
    write_file_atomic(path_, expected);
  } else {
    if (existing.header != expected)
      throw InputError(path_.string(), "existing CSV has header '" +
                                           existing.header.substr(0, existing.header.size() - 1) +
                                           "', expected '" +
                                           expected.substr(0, expected.size() - 1) + "'");
    std::error_code ec;
    if (std::filesystem::file_size(path_, ec) != existing.good_bytes && !ec)
      std::filesystem::resize_file(path_, existing.good_bytes, ec);
    if (ec) throw InputError(path_.string(), "cannot drop the torn last line: " + ec.message());
    existing_rows_ = existing.rows;
  }
  out_.open(path_, std::ios::binary | std::ios::app);
  if (!out_) throw InputError(path_.string(), "cannot open CSV for appending");
}

CsvAppender::~CsvAppender() {
  // Destructors must not throw; a failed final flush is visible as a short file.
  out_.flush();
}

void CsvAppender::row(std::span<const CsvField> fields) {
  check_width(path_, columns_, fields.size());
  out_ << csv_line(fields);
  if (++pending_rows_ >= flush_every_rows_) flush();
}

void CsvAppender::flush() {
  out_.flush();
  pending_rows_ = 0;
  if (!out_) throw InputError(path_.string(), "write failed (disk full?)");
}

}  // namespace lblcheck::reports

// Result tables as CSV. CsvWriter builds a whole file and publishes it
// atomically (a reader never sees half a table); CsvAppender streams rows to
// a file that survives interruption, for long sweeps that can be resumed.
#pragma once

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "reports/csv_format.h"

namespace lblcheck::reports {

class CsvWriter {
 public:
  // The header row is the file's first line (no comment lines: csv
  // readers such as pandas take the first line as the header), so a table
  // says how it was made in its sidecar (reports/provenance.h). The file
  // appears only at commit().
  CsvWriter(std::filesystem::path path, std::vector<std::string> header);

  // Throws InputError if the field count differs from the header's.
  void row(std::span<const CsvField> fields);
  void row(std::initializer_list<CsvField> fields) {
    row(std::span(fields.begin(), fields.size()));
  }

  std::size_t rows_written() const { return rows_; }
  // Publishes the file; without it, destruction leaves `path` untouched.
  void commit();

 private:
  std::filesystem::path path_;
  std::size_t columns_;
  std::size_t rows_ = 0;
  AtomicOfstream out_;
};

class CsvAppender {
 public:
  // Creates `path` (header row first) if it is missing or empty. If it
  // exists its header must equal `header` (else InputError: a file from
  // another kind of run; leading '#' lines of an older file are skipped); a
  // torn last line left by a killed run is dropped.
  // Rows reach the OS every `flush_every_rows` rows, at flush() and at
  // destruction, so a killed process loses at most one batch.
  CsvAppender(std::filesystem::path path, std::vector<std::string> header,
              std::size_t flush_every_rows = 256);
  ~CsvAppender();
  CsvAppender(const CsvAppender&) = delete;
  CsvAppender& operator=(const CsvAppender&) = delete;

  // Data rows already in the file when it was opened (to resume from).
  std::size_t existing_rows() const { return existing_rows_; }

  void row(std::span<const CsvField> fields);
  void row(std::initializer_list<CsvField> fields) {
    row(std::span(fields.begin(), fields.size()));
  }
  // Throws InputError if the data cannot be written (disk full).
  void flush();

 private:
  std::filesystem::path path_;
  std::size_t columns_;
  std::size_t flush_every_rows_;
  std::size_t existing_rows_ = 0;
  std::size_t pending_rows_ = 0;
  std::ofstream out_;
};

}  // namespace lblcheck::reports

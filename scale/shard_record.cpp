#include "scale/shard_record.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/errors.h"

namespace lblcheck::scale {

namespace {

void put_u64(unsigned char* p, uint64_t v) {
  for (int i = 0; i < 8; ++i) p[i] = static_cast<unsigned char>(v >> (8 * i));
}

uint64_t get_u64(const unsigned char* p) {
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= static_cast<uint64_t>(p[i]) << (8 * i);
  return v;
}

void put_f64(unsigned char* p, double v) {
  put_u64(p, std::bit_cast<uint64_t>(std::isnan(v) ? std::numeric_limits<double>::quiet_NaN() : v));
}

double get_f64(const unsigned char* p) {
  return std::bit_cast<double>(get_u64(p));
}

constexpr size_t kLevelAt = 72, kVerdictAt = 73, kAttributionAt = 74, kPaddingAt = 75;

}  // namespace

void encode_cell(const sweep::CellResult& c, CellRecord& out) {
  unsigned char* p = out.data();
  put_u64(p + 0, static_cast<uint64_t>(c.key.ix));
  put_u64(p + 8, static_cast<uint64_t>(c.key.iy));
  const double values[] = {c.x_m, c.y_m, c.est_x_m, c.est_y_m, c.err_m, c.oracle_err_m, c.hdop};
  for (size_t i = 0; i < 7; ++i) put_f64(p + 16 + 8 * i, values[i]);
  p[kLevelAt] = static_cast<unsigned char>(c.key.level);
  p[kVerdictAt] = static_cast<unsigned char>(c.verdict);
  p[kAttributionAt] = static_cast<unsigned char>(c.attribution);
  for (size_t i = kPaddingAt; i < kCellRecordBytes; ++i) p[i] = 0;
}

bool decode_cell(const unsigned char* p, sweep::CellResult& c) {
  if (p[kLevelAt] > 16 || p[kVerdictAt] >= sweep::kVerdictCount ||
      p[kAttributionAt] >= sweep::kAttributionCount)
    return false;
  for (size_t i = kPaddingAt; i < kCellRecordBytes; ++i)
    if (p[i] != 0) return false;
  c.key.level = p[kLevelAt];
  c.key.ix = static_cast<int64_t>(get_u64(p + 0));
  c.key.iy = static_cast<int64_t>(get_u64(p + 8));
  double* targets[] = {&c.x_m, &c.y_m, &c.est_x_m, &c.est_y_m, &c.err_m, &c.oracle_err_m, &c.hdop};
  for (size_t i = 0; i < 7; ++i) *targets[i] = get_f64(p + 16 + 8 * i);
  c.verdict = static_cast<sweep::Verdict>(p[kVerdictAt]);
  c.attribution = static_cast<sweep::Attribution>(p[kAttributionAt]);
  return true;
}

nlohmann::json cell_format_json() {
  return {{"format", kCellFormat}, {"record_bytes", kCellRecordBytes}};
}

void require_cell_format(const nlohmann::json& header, const std::filesystem::path& file) {
  const nlohmann::json format = header.value("format", nlohmann::json());
  const std::string folder = file.parent_path().string();
  if (format.is_null()) {
    throw InputError(file.string(),
                     "is a shard file of text records (format 1, written by an earlier "
                     "lblcheck); this lblcheck reads format " +
                         std::to_string(kCellFormat) +
                         " only: merge this run with the lblcheck that computed it, or delete " +
                         folder + " and compute its shards again with this one");
  }
  if (!format.is_number_integer() || format.get<int>() != kCellFormat) {
    throw InputError(file.string(), "is a shard file in format " + format.dump() +
                                        " (another lblcheck); this lblcheck reads format " +
                                        std::to_string(kCellFormat) +
                                        " only: merge this run with the lblcheck that computed it");
  }
  if (header.value("record_bytes", nlohmann::json()) != kCellRecordBytes) {
    throw InputError(file.string(), "has a damaged header: format " + std::to_string(kCellFormat) +
                                        " records are " + std::to_string(kCellRecordBytes) +
                                        " bytes, the header says " +
                                        header.value("record_bytes", nlohmann::json()).dump());
  }
}

}  // namespace lblcheck::scale

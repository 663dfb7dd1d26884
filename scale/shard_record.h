// A sweep shard's record of one cell: 80 bytes, little-endian whatever the
// host, so the merge takes a cell in with a few loads instead of parsing
// text, and copies of a shard written on any node compare byte for byte.
//   offset  0 int64 ix          8 int64 iy
//          16 f64 x_m          24 f64 y_m
//          32 f64 est_x_m      40 f64 est_y_m
//          48 f64 err_m        56 f64 oracle_err_m
//          64 f64 hdop
//          72 u8 level   73 u8 verdict   74 u8 attribution   75..79 zero
// The shard file's header names the format ("format": 2, "record_bytes": 80).
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "sweep/cell_result.h"

namespace lblcheck::scale {

inline constexpr int kCellFormat = 2;
inline constexpr size_t kCellRecordBytes = 80;
using CellRecord = std::array<unsigned char, kCellRecordBytes>;

// Every NaN is written as the one quiet NaN: a NaN's payload decides
// nothing, and it must not make two copies of a shard differ.
void encode_cell(const sweep::CellResult& cell, CellRecord& out);
// False for bytes encode_cell does not write (a level, verdict or
// attribution out of range, padding not zero).
bool decode_cell(const unsigned char* bytes, sweep::CellResult& out);

// The header entries that name the format.
nlohmann::json cell_format_json();
// Throws InputError naming `file` when its header names another format (the
// text records of an earlier lblcheck, or a later format), saying what to do.
void require_cell_format(const nlohmann::json& header, const std::filesystem::path& file);

}  // namespace lblcheck::scale

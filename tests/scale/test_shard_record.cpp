// The binary shard format: a cell's 80-byte little-endian record round
// trips bit for bit, its layout is the documented one, bytes it never
// writes are refused; framed files of binary records are read with their
// checksum in the same pass, and truncated, corrupted or foreign-format
// files are refused with a sentence naming what is wrong.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/errors.h"
#include "scale/framed_file.h"
#include "scale/shard_record.h"
#include "tests/scale/scale_test_files.h"

namespace {

namespace fs = std::filesystem;
using namespace lblcheck::scale;
using lblcheck::sweep::Attribution;
using lblcheck::sweep::CellResult;
using lblcheck::sweep::Verdict;
using lblcheck::test_support::file_bytes;

fs::path scratch(const std::string& name) {
  return lblcheck::test_support::scale_scratch("shard_record_" + name);
}

void spill(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}

uint64_t bits(double v) {
  return std::bit_cast<uint64_t>(v);
}

// Equal bit for bit (NaN included), every field.
void expect_same_cell(const CellResult& a, const CellResult& b) {
  EXPECT_EQ(a.key, b.key);
  EXPECT_EQ(a.verdict, b.verdict);
  EXPECT_EQ(a.attribution, b.attribution);
  EXPECT_EQ(bits(a.x_m), bits(b.x_m));
  EXPECT_EQ(bits(a.y_m), bits(b.y_m));
  EXPECT_EQ(bits(a.est_x_m), bits(b.est_x_m));
  EXPECT_EQ(bits(a.est_y_m), bits(b.est_y_m));
  EXPECT_EQ(bits(a.err_m), bits(b.err_m));
  EXPECT_EQ(bits(a.oracle_err_m), bits(b.oracle_err_m));
  EXPECT_EQ(bits(a.hdop), bits(b.hdop));
}

CellResult sample_cell(int i) {
  CellResult c;
  c.key = {i % 3, 1000 + i, 7 * i};
  c.x_m = 0.1 * i - 50.0;
  c.y_m = -0.0;
  c.verdict = static_cast<Verdict>(i % lblcheck::sweep::kVerdictCount);
  c.attribution = static_cast<Attribution>(i % lblcheck::sweep::kAttributionCount);
  c.est_x_m = i % 2 ? std::numeric_limits<double>::quiet_NaN() : 1e-300 * i;
  c.est_y_m = std::numeric_limits<double>::max();
  c.err_m = std::numeric_limits<double>::infinity();
  c.oracle_err_m = std::numeric_limits<double>::denorm_min();
  c.hdop = 1.0 / 3.0;
  return c;
}

RC_GTEST_PROP(ShardRecord, EveryCellRoundTripsBitForBit, ()) {
  CellResult c;
  c.key.level = *rc::gen::inRange(0, 17);
  c.key.ix = *rc::gen::arbitrary<int64_t>();
  c.key.iy = *rc::gen::arbitrary<int64_t>();
  c.verdict = static_cast<Verdict>(*rc::gen::inRange(0, lblcheck::sweep::kVerdictCount));
  c.attribution =
      static_cast<Attribution>(*rc::gen::inRange(0, lblcheck::sweep::kAttributionCount));
  // Any bit pattern that is not a NaN (NaNs are canonical, tested below).
  auto any_number = [] {
    return *rc::gen::suchThat(rc::gen::map(rc::gen::arbitrary<uint64_t>(),
                                           [](uint64_t b) { return std::bit_cast<double>(b); }),
                              [](double v) { return !std::isnan(v); });
  };
  for (double* v : {&c.x_m, &c.y_m, &c.est_x_m, &c.est_y_m, &c.err_m, &c.oracle_err_m, &c.hdop})
    *v = any_number();
  CellRecord rec{};
  encode_cell(c, rec);
  CellResult back;
  RC_ASSERT(decode_cell(rec.data(), back));
  RC_ASSERT(back.key == c.key);
  RC_ASSERT(back.verdict == c.verdict);
  RC_ASSERT(back.attribution == c.attribution);
  RC_ASSERT(bits(back.x_m) == bits(c.x_m));
  RC_ASSERT(bits(back.hdop) == bits(c.hdop));
  RC_ASSERT(bits(back.oracle_err_m) == bits(c.oracle_err_m));
  CellRecord again{};
  encode_cell(back, again);
  RC_ASSERT(again == rec);
}

TEST(ShardRecord, TheLayoutIsLittleEndianAtTheDocumentedOffsets) {
  CellResult c;
  c.key = {2, 0x0102030405060708, -2};
  c.x_m = 1.0;  // 0x3ff0000000000000
  c.y_m = -2.0;
  c.verdict = Verdict::kWrongFix;
  c.attribution = Attribution::kSignal;
  CellRecord rec{};
  rec.fill(0xAA);
  encode_cell(c, rec);
  ASSERT_EQ(rec.size(), 80u);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(rec[i], 8 - i) << i;  // ix, lowest byte first
  for (int i = 8; i < 16; ++i) EXPECT_EQ(rec[i], i == 8 ? 0xfe : 0xff) << i;  // iy = -2
  for (int i = 16; i < 22; ++i) EXPECT_EQ(rec[i], 0) << i;
  EXPECT_EQ(rec[22], 0xf0);
  EXPECT_EQ(rec[23], 0x3f);
  EXPECT_EQ(rec[31], 0xc0);  // y_m = -2: sign and exponent in the last byte
  EXPECT_EQ(rec[72], 2);
  EXPECT_EQ(rec[73], static_cast<int>(Verdict::kWrongFix));
  EXPECT_EQ(rec[74], static_cast<int>(Attribution::kSignal));
  for (int i = 75; i < 80; ++i) EXPECT_EQ(rec[i], 0) << i;
}

TEST(ShardRecord, EveryNaNIsWrittenAsTheOneQuietNaN) {
  // Two copies of a shard must not differ by a NaN's payload.
  CellResult a = sample_cell(1), b = sample_cell(1);
  a.err_m = std::bit_cast<double>(uint64_t{0x7ff8000000000001});
  b.err_m = -std::numeric_limits<double>::quiet_NaN();
  CellRecord ra{}, rb{};
  encode_cell(a, ra);
  encode_cell(b, rb);
  EXPECT_EQ(ra, rb);
  CellResult back;
  ASSERT_TRUE(decode_cell(ra.data(), back));
  EXPECT_TRUE(std::isnan(back.err_m));
  EXPECT_EQ(bits(back.err_m), bits(std::numeric_limits<double>::quiet_NaN()));
}

TEST(ShardRecord, BytesNoCellWritesAreRefused) {
  CellRecord good{};
  encode_cell(sample_cell(4), good);
  CellResult out;
  ASSERT_TRUE(decode_cell(good.data(), out));
  for (const auto& [at, value] : std::vector<std::pair<size_t, unsigned char>>{
           {72, 17},                                                          // level
           {73, static_cast<unsigned char>(lblcheck::sweep::kVerdictCount)},  // verdict
           {74, static_cast<unsigned char>(lblcheck::sweep::kAttributionCount)},
           {75, 1},
           {79, 0x80}}) {  // padding
    CellRecord bad = good;
    bad[at] = value;
    EXPECT_FALSE(decode_cell(bad.data(), out)) << "byte " << at;
  }
}

// Record i of n: the cell, except that two records spell the trailer's
// text (one of them within the last bytes, where the trailer is looked
// for): a reader must find the trailer by the frame, not by its words or
// by newlines.
constexpr char kTrailerWords[] = "\n# end records=1 crc32=";
bool spells_trailer(int i, int n) {
  return n > 1 && (i == n / 2 || i == n - 1);
}
CellRecord record_of(int i, int n) {
  CellRecord rec{};
  encode_cell(sample_cell(i), rec);
  if (spells_trailer(i, n))
    std::memcpy(rec.data() + (i == n - 1 ? 56 : 16), kTrailerWords, sizeof kTrailerWords - 1);
  return rec;
}

fs::path write_cells(const fs::path& path, int n) {
  FramedWriter w(path, "# lblcheck {\"kind\":\"test\"}");
  for (int i = 0; i < n; ++i) {
    const CellRecord rec = record_of(i, n);
    w.record(rec.data(), rec.size());
  }
  EXPECT_EQ(w.commit().outcome, CommitOutcome::kCommitted);
  return path;
}

TEST(FramedRecords, RecordsRoundTripWithTheChecksumInTheSamePass) {
  const fs::path dir = scratch("roundtrip");
  // More than one read block (1 MiB) of records.
  const int n = 30000;
  const fs::path f = write_cells(dir / "a.cells", n);
  const FramedInfo info = verify_framed_records(f, kCellRecordBytes);
  ASSERT_TRUE(info.valid) << info.why;
  EXPECT_EQ(info.records, static_cast<uint64_t>(n));
  EXPECT_EQ(info.body_bytes, n * kCellRecordBytes);
  FramedRecordReader r(f, kCellRecordBytes);
  EXPECT_EQ(r.header(), "# lblcheck {\"kind\":\"test\"}");
  EXPECT_EQ(r.records(), static_cast<uint64_t>(n));
  int i = 0;
  while (const unsigned char* rec = r.next()) {
    const CellRecord expected = record_of(i, n);
    ASSERT_EQ(std::memcmp(rec, expected.data(), kCellRecordBytes), 0) << "record " << i;
    if (!spells_trailer(i, n)) {
      CellResult c;
      ASSERT_TRUE(decode_cell(rec, c));
      expect_same_cell(c, sample_cell(i));
    }
    ++i;
  }
  EXPECT_EQ(i, n);
  EXPECT_TRUE(r.checksum_matches());
  // The CRC is that of every byte before the trailer, as zlib computes it:
  // the same whichever reader checks it.
  EXPECT_EQ(verify_framed_checksum(f).crc32, info.crc32);
}

TEST(FramedRecords, AnEmptyShardIsWhole) {
  const fs::path dir = scratch("empty");
  const fs::path f = write_cells(dir / "e.cells", 0);
  EXPECT_TRUE(verify_framed_records(f, kCellRecordBytes).valid);
  FramedRecordReader r(f, kCellRecordBytes);
  EXPECT_EQ(r.next(), nullptr);
  EXPECT_TRUE(r.checksum_matches());
}

TEST(FramedRecords, ATruncatedFileIsNotCommittedAndSaysWhy) {
  const fs::path dir = scratch("truncated");
  const std::string bytes = file_bytes(write_cells(dir / "a.cells", 100));
  // Killed mid-write: records cut in the middle, no trailer.
  spill(dir / "killed.cells", bytes.substr(0, bytes.size() / 2));
  const FramedInfo killed = verify_framed_records(dir / "killed.cells", kCellRecordBytes);
  EXPECT_FALSE(killed.valid);
  EXPECT_NE(killed.why.find("has no trailer"), std::string::npos) << killed.why;
  EXPECT_FALSE(read_frame(dir / "killed.cells").valid);
  // A copy that lost bytes in the middle but kept its trailer.
  const size_t header_end = bytes.find('\n') + 1;
  spill(dir / "short.cells", bytes.substr(0, header_end + 40) + bytes.substr(header_end + 80));
  const FramedInfo shorter = verify_framed_records(dir / "short.cells", kCellRecordBytes);
  EXPECT_FALSE(shorter.valid);
  EXPECT_NE(shorter.why.find("counts 100 records of 80 bytes, but it holds 7960 bytes"),
            std::string::npos)
      << shorter.why;
  try {
    FramedRecordReader r(dir / "short.cells", kCellRecordBytes);
    ADD_FAILURE() << "a short file was read";
  } catch (const lblcheck::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("short.cells"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("damaged"), std::string::npos) << e.what();
  }
  // Only a trailer, or nothing at all.
  spill(dir / "trailer.cells", bytes.substr(bytes.rfind("# end")));
  EXPECT_FALSE(verify_framed_records(dir / "trailer.cells", kCellRecordBytes).valid);
  spill(dir / "nothing.cells", "");
  EXPECT_FALSE(verify_framed_records(dir / "nothing.cells", kCellRecordBytes).valid);
  EXPECT_FALSE(verify_framed_records(dir / "missing.cells", kCellRecordBytes).valid);
}

TEST(FramedRecords, ACorruptedByteIsFoundByTheChecksumOfTheSamePass) {
  const fs::path dir = scratch("corrupt");
  std::string bytes = file_bytes(write_cells(dir / "a.cells", 100));
  const size_t header_end = bytes.find('\n') + 1;
  bytes[header_end + 57 * 80 + 20] ^= 0x01;  // one bit of one coordinate
  spill(dir / "flipped.cells", bytes);
  const FramedInfo info = verify_framed_records(dir / "flipped.cells", kCellRecordBytes);
  EXPECT_FALSE(info.valid);
  EXPECT_NE(info.why.find("is damaged"), std::string::npos) << info.why;
  // The frame is whole: a reader opens it, reads every record, and the
  // checksum it kept on the way says the bytes are not those committed.
  ASSERT_TRUE(read_frame(dir / "flipped.cells").valid);
  FramedRecordReader r(dir / "flipped.cells", kCellRecordBytes);
  uint64_t n = 0;
  while (r.next()) ++n;
  EXPECT_EQ(n, 100u);
  EXPECT_FALSE(r.checksum_matches());
  EXPECT_NE(r.checksum_problem().find("does not match its bytes"), std::string::npos)
      << r.checksum_problem();
  // A damaged trailer is no trailer.
  std::string trailer = file_bytes(dir / "a.cells");
  trailer[trailer.size() - 3] = 'X';
  spill(dir / "trailer.cells", trailer);
  EXPECT_FALSE(read_frame(dir / "trailer.cells").valid);
}

TEST(ShardRecordFormat, OtherFormatsAreRefusedSayingWhatToDo) {
  const fs::path file = "/runs/sweep/phase-0/shard-1-of-4.cells";
  EXPECT_NO_THROW(require_cell_format(cell_format_json(), file));
  auto message = [&](const nlohmann::json& header) {
    try {
      require_cell_format(header, file);
    } catch (const lblcheck::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  // The text records of an earlier lblcheck: no "format" in the header.
  const std::string text = message({{"kind", "sweep-shard"}});
  EXPECT_NE(text.find(file.string()), std::string::npos) << text;
  EXPECT_NE(text.find("text records (format 1"), std::string::npos) << text;
  EXPECT_NE(text.find("delete /runs/sweep/phase-0"), std::string::npos) << text;
  EXPECT_NE(text.find("merge this run with the lblcheck that computed it"), std::string::npos);
  const std::string newer = message({{"format", 3}, {"record_bytes", 96}});
  EXPECT_NE(newer.find("format 3"), std::string::npos) << newer;
  EXPECT_NE(newer.find("reads format 2 only"), std::string::npos) << newer;
  const std::string size = message({{"format", 2}, {"record_bytes", 72}});
  EXPECT_NE(size.find("damaged header"), std::string::npos) << size;
  EXPECT_NE(message({{"format", "2"}, {"record_bytes", 80}}), "accepted");
}

}  // namespace

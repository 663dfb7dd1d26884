#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

// fccp's error-message copy trips GCC's truncation warning; not our code.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wstringop-truncation"
#include <libfccp/csv.h>
#pragma GCC diagnostic pop

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/errors.h"
#include "figure_fixtures.h"
#include "reports/csv_writer.h"
#include "tests/support/math_constants.h"
#include "tests/support/text_file.h"

namespace lblcheck::reports {
namespace {

namespace fs = std::filesystem;
using test_support::kNaN;

// The reader the project uses for its own tables, with '#' comment lines.
using Reader = io::CSVReader<3, io::trim_chars<' ', '\t'>, io::double_quote_escape<',', '"'>,
                             io::throw_on_overflow, io::single_line_comment<'#'>>;

double parse_exact(const std::string& s) {
  double v = kNaN;
  std::from_chars(s.data(), s.data() + s.size(), v);
  return v;
}

TEST(CsvWriter, RoundTripsThroughFccp) {
  const auto dir = test::fresh_dir("csv_roundtrip");
  const std::vector<double> xs = {0.1, 1.0 / 3.0, -0.0, 1e-300, 123456789.125, 0.0282, 5e5 + 1e-9};
  const std::vector<std::string> labels = {"direct",   "bounce:2",       "a,b",    "say \"hi\"",
                                           " padded ", "#not a comment", "ünïcode"};
  {
    CsvWriter w(dir / "t.csv", {"x_m", "label", "time_s"});
    for (std::size_t i = 0; i < xs.size(); ++i)
      w.row({xs[i], labels[i], i % 2 ? CsvField(kNaN) : CsvField(std::optional<double>())});
    EXPECT_EQ(w.rows_written(), xs.size());
    w.commit();
  }
  // The header row first: what pandas and csv.DictReader take as the columns.
  EXPECT_EQ(test_support::read_text(dir / "t.csv").rfind("x_m,label,time_s\n", 0), 0u);
  Reader reader((dir / "t.csv").string());
  reader.read_header(io::ignore_no_column, "x_m", "label", "time_s");
  std::string x, label, t;
  std::size_t n = 0;
  while (reader.read_row(x, label, t)) {
    ASSERT_LT(n, xs.size());
    const double back = parse_exact(x);
    EXPECT_EQ(back, xs[n]) << x;
    EXPECT_EQ(std::signbit(back), std::signbit(xs[n])) << x;
    EXPECT_EQ(label, labels[n]);
    EXPECT_EQ(t, "") << "NaN and none are empty fields";
    ++n;
  }
  EXPECT_EQ(n, xs.size());
}

TEST(CsvWriter, FccpNumericParseAgrees) {
  const auto dir = test::fresh_dir("csv_numeric");
  CsvWriter w(dir / "n.csv", {"a", "b", "c"});
  w.row({0.0282, 42, -1.5e-7});
  w.commit();
  io::CSVReader<3> reader((dir / "n.csv").string());
  reader.read_header(io::ignore_no_column, "a", "b", "c");
  double a = 0, c = 0;
  int b = 0;
  ASSERT_TRUE(reader.read_row(a, b, c));
  EXPECT_NEAR(a, 0.0282, 1e-15);
  EXPECT_EQ(b, 42);
  EXPECT_NEAR(c, -1.5e-7, 1e-20);
}

TEST(CsvWriter, NotCommittedLeavesNoFile) {
  const auto dir = test::fresh_dir("csv_uncommitted");
  {
    CsvWriter w(dir / "t.csv", {"a"});
    w.row({1.0});
  }
  EXPECT_FALSE(fs::exists(dir / "t.csv"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 0);
}

TEST(CsvWriter, WrongFieldCountIsInputError) {
  const auto dir = test::fresh_dir("csv_width");
  CsvWriter w(dir / "t.csv", {"a", "b"});
  EXPECT_THROW(w.row({1.0}), InputError);
  EXPECT_THROW(w.row({1.0, 2.0, 3.0}), InputError);
  EXPECT_THROW(CsvWriter(dir / "missing" / "t.csv", {"a"}), InputError);
}

TEST(CsvFormat, QuotesOnlyWhenNeeded) {
  EXPECT_EQ(csv_quote("plain"), "plain");
  EXPECT_EQ(csv_quote(""), "");
  EXPECT_EQ(csv_quote("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_quote("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_quote("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csv_quote(" lead"), "\" lead\"");
  EXPECT_EQ(csv_quote("#x"), "\"#x\"");
  const std::vector<CsvField> row = {1.5, "x", CsvField::none(), std::size_t{7},
                                     std::numeric_limits<double>::infinity()};
  EXPECT_EQ(csv_line(row), "1.5,x,,7,inf\n");
}

RC_GTEST_PROP(CsvFormat, AnyDoubleRoundTrips, (double v)) {
  const CsvField f(v);
  if (std::isnan(v)) {
    RC_ASSERT(f.text().empty());
  } else {
    RC_ASSERT(parse_exact(f.text()) == v);
  }
}

TEST(CsvAppender, CreatesWithHeaderAndResumes) {
  const auto dir = test::fresh_dir("csv_append");
  const fs::path p = dir / "cells.csv";
  {
    CsvAppender a(p, {"x_m", "y_m", "verdict"}, 2);
    EXPECT_EQ(a.existing_rows(), 0u);
    a.row({0.0, 0.0, "PASS"});
    a.row({1.0, 0.0, "NO_FIX"});
    // A full batch is on disk before the appender goes away.
    EXPECT_EQ(test_support::read_text(p), "x_m,y_m,verdict\n0,0,PASS\n1,0,NO_FIX\n");
    a.row({2.0, 0.0, "PASS"});
  }
  {
    CsvAppender a(p, {"x_m", "y_m", "verdict"});
    EXPECT_EQ(a.existing_rows(), 3u);
    a.row({3.0, 0.0, "CRASH"});
  }
  EXPECT_EQ(test_support::read_text(p),
            "x_m,y_m,verdict\n0,0,PASS\n1,0,NO_FIX\n2,0,PASS\n3,0,CRASH\n");
}

TEST(CsvAppender, DropsTornLastLineFromKilledRun) {
  const auto dir = test::fresh_dir("csv_torn");
  const fs::path p = dir / "cells.csv";
  { std::ofstream(p, std::ios::binary) << "x_m,y_m,verdict\n0,0,PASS\n1,0,WRO"; }
  {
    CsvAppender a(p, {"x_m", "y_m", "verdict"});
    EXPECT_EQ(a.existing_rows(), 1u);
    a.row({1.0, 0.0, "WRONG_FIX"});
  }
  Reader reader(p.string());
  reader.read_header(io::ignore_no_column, "x_m", "y_m", "verdict");
  std::string x, y, v;
  std::vector<std::string> verdicts;
  while (reader.read_row(x, y, v)) verdicts.push_back(v);
  EXPECT_EQ(verdicts, (std::vector<std::string>{"PASS", "WRONG_FIX"}));
}

TEST(CsvAppender, HeaderFromAnotherRunIsInputError) {
  const auto dir = test::fresh_dir("csv_header");
  const fs::path p = dir / "cells.csv";
  { std::ofstream(p, std::ios::binary) << "a,b\n1,2\n"; }
  EXPECT_THROW(CsvAppender(p, {"x_m", "y_m"}), InputError);
  EXPECT_EQ(test_support::read_text(p), "a,b\n1,2\n") << "a refused file is left alone";
}

TEST(CsvAppender, EmptyOrHeaderlessFileStartsOver) {
  const auto dir = test::fresh_dir("csv_empty");
  const fs::path p = dir / "cells.csv";
  { std::ofstream(p, std::ios::binary) << "x_m,y"; }  // killed while writing the header
  {
    CsvAppender a(p, {"x_m", "y_m"});
    EXPECT_EQ(a.existing_rows(), 0u);
    a.row({1, 2});
  }
  EXPECT_EQ(test_support::read_text(p), "x_m,y_m\n1,2\n");
}

}  // namespace
}  // namespace lblcheck::reports

// Reply-time table files: a written table (CSV + sidecar JSON) reads back
// bit-exact; a table of the old form (a leading '# key: value' comment
// block) still reads; a malformed file is an InputError naming its line and
// column; a table for another scenario is refused naming what differs.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/errors.h"
#include "replies/internal/reply_table_source.h"
#include "replies/reply_source_factory.h"
#include "replies/reply_table.h"
#include "replies/reply_table_csv.h"
#include "reports/json_io.h"
#include "reports/number_format.h"
#include "scenarios/scenario.h"
#include "tests/support/paper_scenario.h"
#include "tests/support/scratch_dir.h"

namespace lblcheck {
namespace {

using test_support::paper;

// A table with every kind of entry: direct, later arrivals and none.
const ReplyTable& mixed_table() {
  static const ReplyTable t = build_reply_table(paper(), {"image", 0.013, 10.0, 2});
  return t;
}

// The form lblcheck wrote before the sidecar, as it wrote it: the metadata
// as '# key: value' lines above the header row.
std::string old_form(const ReplyTable& table) {
  const auto num = [](double v) { return reports::format_round_trip(v); };
  std::string out =
      "# lblcheck reply-time table: one-way reply times (s) per grid node and beacon\n";
  const auto key = [&out](const std::string& k, const std::string& v) {
    out += "# " + k + ": " + v + "\n";
  };
  key("lblcheck_version", "0.1.0");
  key("scenario", table.scenario_name);
  key("model", table.model);
  key("trigger_level", std::isfinite(table.trigger_level) ? num(table.trigger_level) : "none");
  key("sound_speed_mps", num(table.sound_speed_mps));
  key("spacing_m", num(table.spacing_m));
  key("grid_x0_m", num(table.grid.x0_m));
  key("grid_y0_m", num(table.grid.y0_m));
  key("grid_x1_m", num(table.grid.x1_m));
  key("grid_y1_m", num(table.grid.y1_m));
  key("grid_nx", std::to_string(table.grid.nx));
  key("grid_ny", std::to_string(table.grid.ny));
  key("depth_m", num(table.grid.depth_m));
  for (const Beacon& b : table.beacons)
    key("beacon", num(b.pos_end_m.x()) + " " + num(b.pos_end_m.y()) + " " + num(b.pos_end_m.z()) +
                      " " + b.id);
  return out + reply_table_to_csv(table);
}

// Errors of the old form (metadata in the text).
std::string error_of(const std::string& text) {
  try {
    parse_reply_table(text, "t.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// Errors of the current form: the CSV text and its sidecar's JSON.
std::string error_of(const std::string& text, const nlohmann::json& metadata) {
  try {
    parse_reply_table(text, "t.csv", &metadata);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// The CSV with one line replaced (1-based line number).
std::string with_line(const std::string& text, int line, const std::string& replacement) {
  std::size_t begin = 0;
  for (int k = 1; k < line; ++k) begin = text.find('\n', begin) + 1;
  const std::size_t end = text.find('\n', begin);
  return text.substr(0, begin) + replacement + text.substr(end);
}

std::string line_at(const std::string& text, int line) {
  std::size_t begin = 0;
  for (int k = 1; k < line; ++k) begin = text.find('\n', begin) + 1;
  return text.substr(begin, text.find('\n', begin) - begin);
}

// The grid part of the comment block declaring 2001 x 2001 nodes (16 million entries).
std::string replace_block(const std::string& text) {
  const std::size_t begin = text.find("# spacing_m:");
  const std::size_t end = text.find('\n', text.find("# grid_ny:")) + 1;
  return text.substr(0, begin) +
         "# spacing_m: 0.05\n# grid_x0_m: 0\n# grid_y0_m: 0\n# grid_x1_m: 100\n"
         "# grid_y1_m: 100\n# grid_nx: 2001\n# grid_ny: 2001\n" +
         text.substr(end);
}

int header_line(const std::string& text) {
  int line = 1;
  std::size_t pos = 0;
  while (text.compare(pos, 4, "x_m,") != 0) {
    pos = text.find('\n', pos) + 1;
    ++line;
  }
  return line;
}

TEST(TableCsv, WrittenTableReadsBackBitExact) {
  const ReplyTable& t = mixed_table();
  int later = 0, none = 0;
  for (const BeaconReply& e : t.entries) {
    later += e.replied && e.bounces > 0;
    none += !e.replied;
  }
  ASSERT_GT(later, 0);
  ASSERT_GT(none + later, 0);
  const std::string text = reply_table_to_csv(t);
  // The header row first, as pandas and csv.DictReader expect.
  EXPECT_EQ(text.rfind("x_m,y_m,beacon,time_s,arrival\n", 0), 0u);
  // Through the JSON text, as a file would carry it.
  const nlohmann::json metadata = nlohmann::json::parse(
      reports::json_text({{"provenance", {{"lblcheck_version", "9.9.9"}}}, {"file", "t.csv"}}));
  nlohmann::json sidecar = nlohmann::json::parse(reports::json_text(reply_table_metadata(t)));
  sidecar.update(metadata);
  const ReplyTable back = parse_reply_table(text, "t.csv", &sidecar);
  EXPECT_EQ(back.lblcheck_version, "9.9.9");
  ASSERT_EQ(back.entries.size(), t.entries.size());
  for (std::size_t i = 0; i < t.entries.size(); ++i) {
    EXPECT_EQ(back.entries[i].replied, t.entries[i].replied);
    EXPECT_EQ(back.entries[i].bounces, t.entries[i].bounces);
    if (t.entries[i].replied) {
      EXPECT_EQ(back.entries[i].one_way_s, t.entries[i].one_way_s);
    }
  }
  EXPECT_EQ(back.model, "image");
  EXPECT_EQ(back.trigger_level, 0.013);
  EXPECT_EQ(back.spacing_m, 10.0);
  EXPECT_EQ(back.grid.nx, 11);
  EXPECT_EQ(back.beacons.size(), 4u);
  EXPECT_EQ(back.beacons[2].pos_end_m, t.beacons[2].pos_end_m);
  EXPECT_EQ(reply_table_to_csv(back), text);  // and writes the same bytes again
  EXPECT_EQ(reply_table_metadata(back), reply_table_metadata(t));
  EXPECT_NO_THROW(require_table_matches(back, paper(), "t.csv"));
}

TEST(TableCsv, OldFormWithCommentBlockStillReads) {
  const ReplyTable& t = mixed_table();
  const ReplyTable old = parse_reply_table(old_form(t), "old.csv");
  ASSERT_EQ(old.entries.size(), t.entries.size());
  for (std::size_t i = 0; i < t.entries.size(); ++i) {
    EXPECT_EQ(old.entries[i].replied, t.entries[i].replied);
    if (t.entries[i].replied) {
      EXPECT_EQ(old.entries[i].one_way_s, t.entries[i].one_way_s);
    }
  }
  EXPECT_EQ(old.lblcheck_version, "0.1.0");
  EXPECT_EQ(reply_table_metadata(old), reply_table_metadata(t));
  // And as a file, without a sidecar: load_reply_table tells the forms apart.
  const std::filesystem::path path = test_support::fresh_scratch_dir("table_old").string() + ".csv";
  { std::ofstream(path, std::ios::binary) << old_form(t); }
  EXPECT_EQ(load_reply_table(path).entries.size(), t.entries.size());
  std::filesystem::remove(path);
}

TEST(TableCsv, CurrentFormNeedsItsSidecar) {
  const std::filesystem::path path =
      test_support::fresh_scratch_dir("table_nosidecar").string() + ".csv";
  write_reply_table(mixed_table(), path, reports::this_run_provenance("fnv1a64:0"));
  std::filesystem::remove(reports::csv_sidecar_path(path));
  try {
    load_reply_table(path);
    ADD_FAILURE() << "read a table without its metadata";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sidecar"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(TableCsv, MalformedSidecarIsRefusedNamingIt) {
  const std::string text = reply_table_to_csv(mixed_table());
  const nlohmann::json good = reply_table_metadata(mixed_table());
  auto with = [&](const std::string& key, const nlohmann::json& value) {
    nlohmann::json j = good;
    j[key] = value;
    return error_of(text, j);
  };
  EXPECT_EQ(error_of(text, good), "(no error)");
  nlohmann::json no_model_json = good;
  no_model_json.erase("model");
  const std::string no_model = error_of(text, no_model_json);
  EXPECT_NE(no_model.find("t.csv.json"), std::string::npos) << no_model;
  EXPECT_NE(no_model.find("model"), std::string::npos) << no_model;
  EXPECT_NE(with("spacing_m", 5.0).find("spacing_m"), std::string::npos);
  EXPECT_NE(with("sound_speed_mps", "fast").find("sound_speed_mps"), std::string::npos);
  EXPECT_NE(with("grid_nx", nlohmann::json::array()).find("grid_nx"), std::string::npos);
  EXPECT_NE(with("beacons", nlohmann::json::array()).find("no beacon"), std::string::npos);
  EXPECT_NE(with("beacons", nlohmann::json::array({nlohmann::json::object({{"id", "B1"}})}))
                .find("beacons"),
            std::string::npos);
  EXPECT_NE(error_of(text, nlohmann::json::array()).find("not a JSON object"), std::string::npos);
}

TEST(TableCsv, FileRoundTripIsAtomicAndServedAsASource) {
  const std::filesystem::path path = test_support::fresh_scratch_dir("table_rt").string() + ".csv";
  write_reply_table(mixed_table(), path, reports::this_run_provenance("fnv1a64:0"));
  EXPECT_TRUE(std::filesystem::exists(reports::csv_sidecar_path(path)));
  const auto source = make_reply_source("table:" + path.string(), paper(), 0.005);
  const auto node = mixed_table().grid.node_end_m(3, 4);
  const std::vector<BeaconReply> r = source->replies(node);
  for (std::size_t b = 0; b < 4; ++b) {
    EXPECT_EQ(r[b].replied, mixed_table().at(3, 4, b).replied);
    if (r[b].replied) {
      EXPECT_EQ(r[b].one_way_s, mixed_table().at(3, 4, b).one_way_s);
    }
  }
  // Off the table's depth slice: no reply.
  EXPECT_FALSE(source->replies(node + Vec3(0, 0, 2))[0].replied);
  std::filesystem::remove(path);
  std::filesystem::remove(reports::csv_sidecar_path(path));
}

TEST(TableCsv, MalformedRowsNameLineAndColumn) {
  const std::string text = old_form(mixed_table());
  const int h = header_line(text);
  EXPECT_NE(error_of(with_line(text, h + 2, "0,10,B3,0.0x5,direct"))
                .find("t.csv:" + std::to_string(h + 2) + ":4"),
            std::string::npos);
  const std::string bad_x = error_of(with_line(text, h + 1, "zero,0,B1,0,direct"));
  EXPECT_NE(bad_x.find(":" + std::to_string(h + 1) + ":1"), std::string::npos) << bad_x;
  EXPECT_NE(bad_x.find("x_m"), std::string::npos);
  // Missing column (a row with four fields).
  const std::string short_row = error_of(with_line(text, h + 3, "0,20,B1,0.01"));
  EXPECT_NE(short_row.find("line " + std::to_string(h + 3)), std::string::npos) << short_row;
  // Missing column in the header.
  const std::string no_arrival = error_of(with_line(text, h, "x_m,y_m,beacon,time_s"));
  EXPECT_NE(no_arrival.find("arrival"), std::string::npos) << no_arrival;
  // Unknown arrival and a time for none.
  EXPECT_NE(error_of(with_line(text, h + 1, "0,0,B1,0,echo")).find(":5"), std::string::npos);
  EXPECT_NE(error_of(with_line(text, h + 1, "0,0,B1,0,none")).find(":4"), std::string::npos);
  // A row off the grid (another spacing), a beacon not in the table.
  const std::string off = error_of(with_line(text, h + 1, "5,0,B1,0,direct"));
  EXPECT_NE(off.find("not a node"), std::string::npos) << off;
  const std::string stranger = error_of(with_line(text, h + 1, "0,0,B9,0,direct"));
  EXPECT_NE(stranger.find("B9"), std::string::npos) << stranger;
  EXPECT_NE(stranger.find(":3"), std::string::npos) << stranger;
  // A duplicated row.
  EXPECT_NE(error_of(with_line(text, h + 2, line_at(text, h + 1))).find("second row"),
            std::string::npos);
  // A truncated file.
  const std::string cut = text.substr(0, text.find('\n', text.size() / 2) + 1);
  EXPECT_NE(error_of(cut).find("entries missing"), std::string::npos) << error_of(cut);
}

TEST(TableCsv, MalformedCommentBlockIsRefused) {
  const std::string text = old_form(mixed_table());
  auto replace = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  EXPECT_NE(error_of(replace("# spacing_m: 10", "# spacing_m: 5")).find("spacing_m"),
            std::string::npos);
  EXPECT_NE(error_of(replace_block(text)).find("entries"), std::string::npos);
  EXPECT_NE(error_of(replace("# sound_speed_mps: 1535", "# sound_speed_mps: fast"))
                .find("sound_speed_mps"),
            std::string::npos);
  EXPECT_NE(error_of(replace("# model: image\n", "")).find("model"), std::string::npos);
  EXPECT_NE(error_of("").find("missing"), std::string::npos);
  EXPECT_NE(error_of(std::string("\0\xff,,\n#", 6)).find("t.csv"), std::string::npos);
}

// What a fuzz target does: any mutation of a valid table either parses or is
// an InputError, never a crash or another exception.
RC_GTEST_PROP(TableCsv, MutatedTablesParseOrAreInputErrors, ()) {
  static const std::string text =
      old_form(build_reply_table(paper(), {"exact", std::nan(""), 50.0, 1}));
  std::string mutated = text;
  const int edits = *rc::gen::inRange(1, 8);
  for (int k = 0; k < edits; ++k) {
    const std::size_t at = *rc::gen::inRange<std::size_t>(0, mutated.size());
    const char byte = *rc::gen::arbitrary<char>();
    switch (*rc::gen::inRange(0, 3)) {
      case 0:
        mutated[at] = byte;
        break;
      case 1:
        mutated.insert(mutated.begin() + static_cast<std::ptrdiff_t>(at), byte);
        break;
      default:
        mutated.erase(at, 1 + at % 7);
        break;
    }
    if (mutated.empty()) mutated = "#";
  }
  try {
    const ReplyTable t = parse_reply_table(mutated, "fuzz.csv");
    RC_ASSERT(t.entries.size() == t.grid.nodes() * t.beacons.size());
  } catch (const InputError&) {
  }
}

TEST(TableCsv, TableForAnotherScenarioIsRefusedNamingTheDifference) {
  ReplyTable t = parse_reply_table(old_form(mixed_table()), "t.csv");
  Scenario moved = paper();
  moved.beacons[1].pos_end_m.x() = 101.0;
  try {
    require_table_matches(t, moved, "t.csv");
    ADD_FAILURE() << "accepted a table for other beacons";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("B2"), std::string::npos) << e.what();
  }
  Scenario renamed = paper();
  renamed.beacons[0].id = "A";
  EXPECT_THROW(require_table_matches(t, renamed, "t.csv"), InputError);
  Scenario wider = paper();
  wider.grid.x1_m = 200.0;
  try {
    require_table_matches(t, wider, "t.csv");
    ADD_FAILURE() << "accepted a table for another grid";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("grid_x1_m"), std::string::npos) << e.what();
  }
  Scenario deeper = paper();
  deeper.grid.depth_m = 12.0;
  EXPECT_THROW(make_table_reply_source(t, deeper, "t.csv"), InputError);
  Scenario slower = paper();
  slower.water.sound_speed.speed_mps = {1500.0};
  EXPECT_THROW(require_table_matches(t, slower, "t.csv"), InputError);
}

}  // namespace
}  // namespace lblcheck

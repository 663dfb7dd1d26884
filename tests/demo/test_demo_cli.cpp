// `lblcheck demo` end to end: exit 1 for paper-like's defect, one index.html
// that names the ESTIMATOR_DEFECT region containing (50, 50), and the
// sub-reports it links, the model comparison (Figure 6) among them.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "reports/json_io.h"
#include "tests/support/cli_runner.h"
#include "tests/support/scratch_dir.h"

namespace {

namespace fs = std::filesystem;
using lblcheck::test_support::run_cli;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

bool is_png(const fs::path& p) {
  const std::string bytes = slurp(p);
  return bytes.size() > 8 && bytes.compare(1, 3, "PNG") == 0;
}

// The demo's number format (cmd_demo.cpp fmt): 3 significant digits.
std::string fmt3(double v) {
  std::ostringstream s;
  s << std::setprecision(3) << v;
  return s.str();
}

TEST(DemoCli, PaperLikeDemoFindsTheCentralDefectAndLinksEveryReport) {
  const fs::path d = lblcheck::test_support::fresh_scratch_dir("demo");
  const auto r = run_cli("demo -o '" + d.string() + "'", true);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const std::string html = slurp(d / "index.html");
  EXPECT_NE(html.find("ESTIMATOR_DEFECT region R"), std::string::npos);
  EXPECT_NE(html.find("containing the centre (50, 50)"), std::string::npos);
  EXPECT_NE(html.find("sweep/index.html"), std::string::npos);
  EXPECT_NE(html.find("mission-exact/pings.csv"), std::string::npos);
  // The exact-times mission loses its fixes in one stretch, at the centre lane.
  EXPECT_NE(html.find("; 1 stretch without a fix;"), std::string::npos);
  EXPECT_EQ(html.find(" 1 stretches "), std::string::npos);
  EXPECT_TRUE(fs::exists(d / "sweep" / "regions.json"));
  EXPECT_TRUE(fs::exists(d / "mission-exact" / "trajectory.png"));
  for (const char* level : {"0.005", "0.01", "0.013"}) {
    EXPECT_TRUE(fs::exists(d / ("mission-table-" + std::string(level)) / "summary.json")) << level;
  }
  // The worst table flown again in closed loop: its wrong fixes bend the path
  // off the lanes, where the open-loop vehicle with the same table keeps to them.
  const nlohmann::json open =
      lblcheck::reports::read_json(d / "mission-table-0.013" / "summary.json");
  const nlohmann::json closed =
      lblcheck::reports::read_json(d / "mission-table-0.013-closed" / "summary.json");
  EXPECT_EQ(open["loop"], "open");
  EXPECT_EQ(closed["loop"], "closed");
  EXPECT_LT(open["max_cross_track_m"].get<double>(), 1.0) << "open loop keeps its lanes";
  EXPECT_GT(closed["max_cross_track_m"].get<double>(),
            open["max_cross_track_m"].get<double>() + 1.0)
      << "open " << open["max_cross_track_m"] << ", closed " << closed["max_cross_track_m"];
  EXPECT_NE(html.find("mission-table-0.013-closed/pings.csv"), std::string::npos);

  // The model comparison (Figure 6) in DIR/models/, linked and explained.
  for (const char* file : {"model_std.csv", "model_std.png", "model_std_map.png"}) {
    const fs::path p = d / "models" / file;
    ASSERT_TRUE(fs::exists(p)) << p;
    EXPECT_GT(fs::file_size(p), 0u) << p;
    EXPECT_NE(html.find("href=\"models/" + std::string(file) + "\""), std::string::npos) << file;
  }
  EXPECT_TRUE(is_png(d / "models" / "model_std.png"));
  EXPECT_TRUE(is_png(d / "models" / "model_std_map.png"));
  std::istringstream csv(slurp(d / "models" / "model_std.csv"));
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  EXPECT_EQ(line, "receiver,beacon,x_m,y_m,range_m,std,std_rel");
  std::set<std::pair<int, int>> pairs;
  double worst = -1.0;
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::istringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) f.push_back(c);
    ASSERT_EQ(f.size(), 7u) << line;
    const int receiver = std::stoi(f[0]), beacon = std::stoi(f[1]);
    EXPECT_TRUE(receiver >= 1 && receiver <= 80 && beacon >= 1 && beacon <= 4) << line;
    pairs.insert({receiver, beacon});
    EXPECT_GT(std::stod(f[4]), 0.0) << line;  // range_m
    EXPECT_GE(std::stod(f[5]), 0.0) << line;  // std
    worst = std::max(worst, std::stod(f[6]));
  }
  EXPECT_EQ(pairs.size(), 80u * 4u);  // every receiver of the paper's grid with every beacon
  EXPECT_GE(worst, 0.0);
  EXPECT_LT(worst, 1e-9);  // normalised weights: the two models agree to rounding
  EXPECT_NE(html.find("Model comparison"), std::string::npos);
  EXPECT_NE(html.find("The largest std_rel"), std::string::npos);
  EXPECT_NE(html.find("is " + fmt3(worst) + ", at receiver"), std::string::npos) << fmt3(worst);
  EXPECT_EQ(html.find("Not in this demo"), std::string::npos);  // every section ran

  // A table of contents linking each section, the paper's Figures 4 and 11
  // and the trigger study's maps embedded.
  const size_t nav = html.find("<nav class=\"contents\"");
  ASSERT_NE(nav, std::string::npos);
  EXPECT_LT(nav, html.find("<h2"));
  for (const char* section : {"The received signal (Figure 4)", "Interpolation error (Figure 11)",
                              "Trigger study", "HIL missions"})
    EXPECT_NE(html.find(std::string("\">") + section + "</a></li>"), std::string::npos) << section;
  EXPECT_TRUE(is_png(d / "signal" / "signal.png"));
  for (const char* beacon : {"B1", "B2", "B3", "B4"}) {
    EXPECT_TRUE(is_png(d / "interp_error" / ("interp_error_" + std::string(beacon) + ".png")));
    for (const char* level : {"0_005", "0_01", "0_013"})
      EXPECT_TRUE(is_png(d / "trigger_study" /
                         ("range_error_" + std::string(level) + "_" + beacon + ".png")));
  }
  EXPECT_NE(html.find("Trigger 0.013 V, beacon B4: reply range minus true range"),
            std::string::npos);
  // Figure 4's direct arrival, 43.4 m at 1535 m/s: the reply at 0.005 V
  // comes on the burst's first cycles, within two 12 kHz carrier periods.
  const std::string at = "0.005 V: ";
  const size_t reply = html.find(at, html.find("The received signal (Figure 4)</h2>"));
  ASSERT_NE(reply, std::string::npos);
  const double reply_s = std::stod(html.substr(reply + at.size(), 12));
  EXPECT_GE(reply_s, 43.4 / 1535.0);
  EXPECT_LT(reply_s, 43.4 / 1535.0 + 2.0 / 12000.0);
  EXPECT_NE(html.find("s (direct)", reply), std::string::npos);

  // Multipath outliers on the built-in sloping thermocline site (GRT, 2 m grid):
  // every node's direct path triggers below the paper's bound, and above it the
  // far nodes are out-triggered by bounces, with ranges metres too long.
  EXPECT_NE(html.find("\">Multipath outliers on a sloping site</a></li>"), std::string::npos);
  std::istringstream map(slurp(d / "multipath" / "direct_map.csv"));
  ASSERT_TRUE(std::getline(map, line));
  EXPECT_EQ(line, "level,x_m,y_m,beacon,direct_status,trigger_path,range_error_m");
  std::map<std::string, std::map<std::string, int>> by_level;
  double worst_bounce_m = 0.0;
  while (std::getline(map, line)) {
    std::vector<std::string> f;
    std::istringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) f.push_back(c);
    ASSERT_GE(f.size(), 6u) << line;
    ++by_level[f[0]][f[4]];
    if (f[4] == "out_triggered") worst_bounce_m = std::max(worst_bounce_m, std::stod(f[6]));
  }
  ASSERT_EQ(by_level.size(), 3u);
  for (const auto& [level, counts] : by_level) {
    int nodes = 0;
    for (const auto& [status, n] : counts) nodes += n;
    EXPECT_EQ(nodes, 4 * 51 * 51) << level;
  }
  EXPECT_EQ(by_level["0.005"]["direct"], 4 * 51 * 51);
  EXPECT_GT(by_level["0.013"]["out_triggered"], 4 * 51 * 51 / 4);
  EXPECT_GT(worst_bounce_m, 1.0);
  for (const char* beacon : {"B1", "B2", "B3", "B4"})
    EXPECT_TRUE(is_png(d / "multipath" / ("direct_map_0_013_" + std::string(beacon) + ".png")));
  EXPECT_NE(html.find("href=\"multipath/direct_map.csv\""), std::string::npos);
}

}  // namespace

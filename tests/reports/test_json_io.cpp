#include "reports/json_io.h"

#include <gtest/gtest.h>

#include <fstream>
#include <limits>

#include "core/errors.h"
#include "figure_fixtures.h"

namespace lblcheck::reports {
namespace {

TEST(JsonIo, NonFiniteNumbersBecomeNull) {
  nlohmann::json j;
  j["hdop"] = std::numeric_limits<double>::quiet_NaN();
  j["gdop"] = std::numeric_limits<double>::infinity();
  j["err_m"] = 0.0125;
  const std::string text = json_text(j);
  EXPECT_NE(text.find("\"hdop\": null"), std::string::npos) << text;
  EXPECT_NE(text.find("\"gdop\": null"), std::string::npos) << text;
  EXPECT_EQ(text.back(), '\n');
  const auto back = nlohmann::json::parse(text);
  EXPECT_TRUE(back["hdop"].is_null());
  EXPECT_DOUBLE_EQ(back["err_m"].get<double>(), 0.0125);
}

TEST(JsonIo, InvalidUtf8IsReplacedNotThrown) {
  nlohmann::json j = {{"message", std::string("estimator said \xff\xfe")}};
  std::string text;
  EXPECT_NO_THROW(text = json_text(j));
  EXPECT_NE(text.find("\xEF\xBF\xBD"), std::string::npos);
}

TEST(JsonIo, WriteThenReadRoundTrips) {
  const auto dir = test::fresh_dir("json");
  const nlohmann::json j = {{"cells", 10201},
                            {"regions", {{"ESTIMATOR_DEFECT", 1}}},
                            {"bbox_m", {40.0, 40.0, 60.0, 60.0}}};
  write_json(dir / "summary.json", j);
  EXPECT_EQ(read_json(dir / "summary.json"), j);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir),
                          std::filesystem::directory_iterator()),
            1);
}

TEST(JsonIo, ReadErrorsNameTheFile) {
  const auto dir = test::fresh_dir("json_bad");
  EXPECT_THROW(read_json(dir / "none.json"), InputError);
  std::ofstream(dir / "bad.json") << "{\"a\": [1, 2,}";
  try {
    read_json(dir / "bad.json");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json:byte"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace lblcheck::reports

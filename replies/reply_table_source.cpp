#include "replies/internal/reply_table_source.h"

#include <cmath>

#include "replies/bilinear.h"
#include "replies/reply_table_csv.h"

namespace lblcheck {
namespace {

class TableReplySource final : public ReplySource {
 public:
  explicit TableReplySource(ReplyTable table, std::string name)
      : table_(std::move(table)), name_(std::move(name)) {}

  size_t beacon_count() const override { return table_.beacons.size(); }
  std::vector<BeaconReply> replies(const Vec3& vehicle_end_m) const override {
    std::vector<BeaconReply> out(table_.beacons.size());
    for (std::size_t b = 0; b < out.size(); ++b) out[b] = reply(b, vehicle_end_m);
    return out;
  }
  // Off the table's depth: no reply (the table knows nothing there).
  BeaconReply reply(size_t b, const Vec3& vehicle_end_m) const override {
    if (!(std::abs(vehicle_end_m.z() - table_.grid.depth_m) <= kTableDepthToleranceM)) return {};
    return interpolate_reply(table_, b, vehicle_end_m.x(), vehicle_end_m.y());
  }
  std::string describe() const override {
    return "table " + name_ + " (" + table_.model + ", spacing " +
           std::to_string(table_.spacing_m) + " m)";
  }

 private:
  ReplyTable table_;
  std::string name_;
};

}  // namespace

std::unique_ptr<ReplySource> make_table_reply_source(ReplyTable table, const Scenario& scenario,
                                                     const std::string& where) {
  require_table_matches(table, scenario, where);
  return std::make_unique<TableReplySource>(std::move(table), where);
}

std::unique_ptr<ReplySource> make_table_reply_source(const std::filesystem::path& csv_path,
                                                     const Scenario& scenario) {
  return make_table_reply_source(load_reply_table(csv_path), scenario, csv_path.string());
}

}  // namespace lblcheck

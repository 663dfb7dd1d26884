// Test plugin `abi_version_2`: a complete table that claims ABI version 2,
// as a plugin built against a future lblcheck would. The host must refuse
// it with a message naming both versions.
#include "tests/estimators/broken/wrapped_reference.h"

namespace {

class Unused {
 public:
  static std::unique_ptr<Unused> create(const lblcheck_config&, std::string& error) {
    error = "never created";
    return nullptr;
  }
  void reset() {}
  void fix(const lblcheck_ping&, lblcheck_fix&) {}
};

}  // namespace

extern "C" LBLCHECK_EXPORT const lblcheck_estimator_api* lblcheck_estimator_entry(uint32_t) {
  static constexpr lblcheck_estimator_api kTable = [] {
    lblcheck_estimator_api table = lblcheck::estimators::AbiAdapter<Unused>::table("abi2", "2.0");
    table.abi_version = 2;
    return table;
  }();
  return &kTable;
}

// Shared base of the deliberately broken test plugins: each wraps the
// correct builtin:reference estimator (through its ABI table) and plants one
// defect in what it returns, at documented coordinates, so that harness
// tests (sweeps, fuzzing, isolation) can assert they find it THERE.
#pragma once

#include <memory>
#include <string>

#include "estimators/internal/abi_adapter.h"
#include "estimators/builtin_registry.h"

namespace lblcheck::test_plugins {

class WrappedReference {
 public:
  // Creates the reference estimator for `config` (optionally altered first).
  bool open(const lblcheck_config& config, std::string& error) {
    api_ = find_builtin("reference");
    char text[LBLCHECK_REASON_LEN] = {0};
    instance_ = api_->create(&config, text, sizeof(text));
    if (instance_ == nullptr) error = text;
    return instance_ != nullptr;
  }
  ~WrappedReference() {
    if (instance_ != nullptr) api_->destroy(instance_);
  }
  void reset() { api_->reset(instance_); }
  // The correct fix, into out.
  void reference_fix(const lblcheck_ping& ping, lblcheck_fix& out) {
    api_->fix(instance_, &ping, &out);
  }

 private:
  const lblcheck_estimator_api* api_ = nullptr;
  lblcheck_estimator* instance_ = nullptr;
};

}  // namespace lblcheck::test_plugins

// Defines the plugin's exported entry for an estimator class T.
#define LBLCHECK_TEST_PLUGIN_ENTRY(T, name)                                                     \
  extern "C" LBLCHECK_EXPORT const lblcheck_estimator_api* lblcheck_estimator_entry(uint32_t) { \
    static constexpr lblcheck_estimator_api kTable =                                            \
        ::lblcheck::estimators::AbiAdapter<T>::table(name, "0.0.1-broken");                     \
    return &kTable;                                                                             \
  }

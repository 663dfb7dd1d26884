// Base of the hostile plugins of the fault-injection suite: the reference
// estimator's create, reset and fix, which each plugin overrides only where
// it plants its defect (AbiAdapter calls the derived class's members).
#pragma once

#include <cstring>
#include <memory>
#include <string>

#include "tests/estimators/broken/wrapped_reference.h"

namespace lblcheck::test_plugins {

template <class Self>
class WrappedEstimator {
 public:
  static std::unique_ptr<Self> create(const lblcheck_config& config, std::string& error) {
    auto self = std::make_unique<Self>();
    // The options are the plugin's own: the reference would refuse them.
    lblcheck_config plain = config;
    plain.num_options = 0;
    if (!self->reference_.open(plain, error) || !self->created(config)) return nullptr;
    return self;
  }
  void reset() { reference_.reset(); }
  void fix(const lblcheck_ping& ping, lblcheck_fix& out) { reference_.reference_fix(ping, out); }

 protected:
  // Called once the reference estimator is open; false refuses create().
  bool created(const lblcheck_config&) { return true; }
  // The value of option `key`, "" when it is not given.
  static std::string option(const lblcheck_config& config, const char* key) {
    for (uint32_t i = 0; i < config.num_options; ++i) {
      if (std::strcmp(config.options[i].key, key) == 0) return config.options[i].value;
    }
    return {};
  }
  WrappedReference reference_;
};

}  // namespace lblcheck::test_plugins

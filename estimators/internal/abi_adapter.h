// Turns a C++ estimator class into an lblcheck_estimator_api table, so that
// the built-in estimators and the test plugins go through exactly the C ABI
// that a third-party plugin implements: the harness cannot tell them apart.
//
// The class T provides
//   static std::unique_ptr<T> create(const lblcheck_config& config, std::string& error);
//   void reset();
//   void fix(const lblcheck_ping& ping, lblcheck_fix& out);  // out is cleared before the call
// No exception crosses the C boundary (that would be undefined behaviour in a
// C caller): create() reports it as a failure with the reason, fix() as
// LBLCHECK_ERROR.
//
// A host built against an older header passes smaller config and fix
// structs (their struct_size says so): T always sees the full current
// structs, the config's missing fields zero, and only the part of the fix the
// host's struct holds is written back.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <exception>
#include <memory>
#include <string>

#include "estimators/internal/fix_result.h"
#include "lblcheck/estimator_abi.h"

namespace lblcheck::estimators {

// Copies `text` into a caller-owned C buffer, truncating, always NUL-terminated.
inline void copy_c_string(const std::string& text, char* buffer, size_t buffer_len) {
  if (buffer == nullptr || buffer_len == 0) return;
  const size_t n = text.size() < buffer_len - 1 ? text.size() : buffer_len - 1;
  if (n > 0) std::memcpy(buffer, text.data(), n);
  buffer[n] = '\0';
}

template <class T>
struct AbiAdapter {
  static lblcheck_estimator* create(const lblcheck_config* config, char* error,
                                    size_t error_len) noexcept {
    try {
      if (config == nullptr) {
        copy_c_string("no configuration given", error, error_len);
        return nullptr;
      }
      // A caller built against an older, smaller struct must not be read past
      // its end: ABI 1 as first published ends before timing_sigma_s.
      if (config->struct_size < kFirstConfigSize) {
        copy_c_string("configuration struct is " + std::to_string(config->struct_size) +
                          " bytes, this estimator needs at least " +
                          std::to_string(kFirstConfigSize),
                      error, error_len);
        return nullptr;
      }
      lblcheck_config full;
      std::memset(&full, 0, sizeof(full));
      std::memcpy(&full, config, std::min<size_t>(config->struct_size, sizeof(full)));
      full.struct_size = sizeof(full);
      // A host that cannot state each beacon's delay means the one delay for all.
      if (!LBLCHECK_STRUCT_COVERS(config->struct_size, lblcheck_config, beacon_turnaround_s))
        for (double& turnaround_s : full.beacon_turnaround_s) turnaround_s = full.turnaround_s;
      std::string reason;
      std::unique_ptr<T> instance = T::create(full, reason);
      if (!instance) {
        copy_c_string(reason.empty() ? std::string("create failed") : reason, error, error_len);
        return nullptr;
      }
      return reinterpret_cast<lblcheck_estimator*>(instance.release());
    } catch (const std::exception& e) {
      copy_c_string(std::string("create failed: ") + e.what(), error, error_len);
    } catch (...) {
      copy_c_string("create failed: unknown exception", error, error_len);
    }
    return nullptr;
  }

  static void reset(lblcheck_estimator* self) noexcept {
    if (self == nullptr) return;
    try {
      reinterpret_cast<T*>(self)->reset();
    } catch (...) {
      // reset() has no status to report through; the next fix starts afresh anyway.
    }
  }

  static int32_t fix(lblcheck_estimator* self, const lblcheck_ping* ping,
                     lblcheck_fix* out) noexcept {
    if (out == nullptr || out->struct_size < kFirstFixSize) return LBLCHECK_ERROR;
    lblcheck_fix full;
    full.struct_size = sizeof(full);
    clear_fix(full);
    if (self == nullptr) {
      decline(full, LBLCHECK_ERROR, "no estimator instance");
    } else if (ping == nullptr || ping->struct_size < sizeof(lblcheck_ping)) {
      decline(full, LBLCHECK_INVALID_INPUT, "ping struct missing or too small");
    } else {
      try {
        reinterpret_cast<T*>(self)->fix(*ping, full);
      } catch (const std::exception& e) {
        clear_fix(full);
        decline(full, LBLCHECK_ERROR, std::string("internal error: ") + e.what());
      } catch (...) {
        clear_fix(full);
        decline(full, LBLCHECK_ERROR, "internal error: unknown exception");
      }
    }
    // Write back only what the host's struct holds; its struct_size stays its own.
    const uint32_t host_size = out->struct_size;
    std::memcpy(out, &full, std::min<size_t>(host_size, sizeof(full)));
    out->struct_size = host_size;
    return full.status;
  }

  static void destroy(lblcheck_estimator* self) noexcept { delete reinterpret_cast<T*>(self); }

  // capabilities: LBLCHECK_CAP_* bits; max_beacons 0 means LBLCHECK_MAX_BEACONS.
  // Both 0 (the two-argument form): nothing declared.
  static constexpr lblcheck_estimator_api table(const char* name, const char* version,
                                                uint32_t capabilities = 0,
                                                uint32_t max_beacons = 0) {
    return lblcheck_estimator_api{sizeof(lblcheck_estimator_api),
                                  LBLCHECK_ABI_VERSION,
                                  name,
                                  version,
                                  &AbiAdapter::create,
                                  &AbiAdapter::reset,
                                  &AbiAdapter::fix,
                                  &AbiAdapter::destroy,
                                  capabilities,
                                  max_beacons,
                                  sizeof(lblcheck_config)};
  }

 private:
  // The structs as ABI 1 first published them, before the appended fields.
  static constexpr size_t kFirstConfigSize = offsetof(lblcheck_config, timing_sigma_s);
  static constexpr size_t kFirstFixSize = offsetof(lblcheck_fix, flags);
};

}  // namespace lblcheck::estimators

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
#pragma once

#include <cstring>
#include <exception>
#include <memory>
#include <string>

#include "estimators/fix_result.h"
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
      // A caller built against an older, smaller struct must not be read past its end.
      if (config->struct_size < sizeof(lblcheck_config)) {
        copy_c_string("configuration struct is " + std::to_string(config->struct_size) +
                          " bytes, this estimator needs " + std::to_string(sizeof(lblcheck_config)),
                      error, error_len);
        return nullptr;
      }
      std::string reason;
      std::unique_ptr<T> instance = T::create(*config, reason);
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
    if (out == nullptr || out->struct_size < sizeof(lblcheck_fix)) return LBLCHECK_ERROR;
    clear_fix(*out);
    if (self == nullptr) return decline(*out, LBLCHECK_ERROR, "no estimator instance");
    if (ping == nullptr || ping->struct_size < sizeof(lblcheck_ping))
      return decline(*out, LBLCHECK_INVALID_INPUT, "ping struct missing or too small");
    try {
      reinterpret_cast<T*>(self)->fix(*ping, *out);
    } catch (const std::exception& e) {
      clear_fix(*out);
      decline(*out, LBLCHECK_ERROR, std::string("internal error: ") + e.what());
    } catch (...) {
      clear_fix(*out);
      decline(*out, LBLCHECK_ERROR, "internal error: unknown exception");
    }
    return out->status;
  }

  static void destroy(lblcheck_estimator* self) noexcept { delete reinterpret_cast<T*>(self); }

  static constexpr lblcheck_estimator_api table(const char* name, const char* version) {
    return lblcheck_estimator_api{sizeof(lblcheck_estimator_api),
                                  LBLCHECK_ABI_VERSION,
                                  name,
                                  version,
                                  &AbiAdapter::create,
                                  &AbiAdapter::reset,
                                  &AbiAdapter::fix,
                                  &AbiAdapter::destroy};
  }
};

}  // namespace lblcheck::estimators

#include "transport/estimator_client.h"

namespace lblcheck {

const char* to_string(FixKind kind) {
  switch (kind) {
    case FixKind::kOk:
      return "OK";
    case FixKind::kNoFix:
      return "NO_FIX";
    case FixKind::kInvalidInput:
      return "INVALID_INPUT";
    case FixKind::kError:
      return "ERROR";
    case FixKind::kCrash:
      return "CRASH";
    case FixKind::kTimeout:
      return "TIMEOUT";
  }
  return "UNKNOWN";
}

}  // namespace lblcheck

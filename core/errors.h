// Error types thrown at library edges. Failures that are *data* (a fix that
// failed, a ping with no reply) are never exceptions: they are statuses in
// results. These exceptions are for input the caller must correct.
#pragma once

#include <stdexcept>
#include <string>

namespace lblcheck {

// Bad input: a file, a field or a command-line value that cannot be used.
// `where` names the source ("scenarios/paper.yaml:12:5", "--source", "table.csv:40"),
// `field` the offending field when there is one ("beacons[2].z_m").
// An option of a library call has no `where`: option() names only its field
// ("spacing_m"), and the CLI says which flag that field came from.
// The CLI maps this to exit code 2.
class InputError : public std::runtime_error {
 public:
  InputError(std::string where, std::string field, const std::string& message)
      : std::runtime_error(compose(where, field, message)),
        where_(std::move(where)),
        field_(std::move(field)),
        message_(message) {}
  InputError(std::string where, const std::string& message)
      : InputError(std::move(where), std::string(), message) {}

  // A bad value of the option `field` (an options struct's member name).
  static InputError option(std::string field, const std::string& message) {
    return InputError(std::string(), std::move(field), message);
  }

  const std::string& where() const noexcept { return where_; }
  const std::string& field() const noexcept { return field_; }
  // What is wrong, without where and field.
  const std::string& message() const noexcept { return message_; }
  bool is_option() const noexcept { return where_.empty() && !field_.empty(); }

 private:
  static std::string compose(const std::string& where, const std::string& field,
                             const std::string& message) {
    std::string out = where;
    if (!field.empty()) out += (out.empty() ? "" : ": ") + std::string("field '") + field + "'";
    if (!out.empty()) out += ": ";
    return out + message;
  }
  std::string where_;
  std::string field_;
  std::string message_;
};

// A transport or plugin that could not be reached or set up (missing file,
// missing symbol, ABI version mismatch, unreachable host). Exit code 2.
class SetupError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The estimator under test failed while being configured for an input the
// harness holds valid: its own fault, not the user's. Sweeps and fuzzing
// record it (a crash or hang is a defect, a refusal a capability limit)
// instead of ending the run as bad input.
class EstimatorSetupFailure : public SetupError {
 public:
  enum class Kind { kRefused, kCrashed, kTimedOut };
  EstimatorSetupFailure(Kind kind, const std::string& message) : SetupError(message), kind_(kind) {}
  Kind kind() const noexcept { return kind_; }

 private:
  Kind kind_;
};

}  // namespace lblcheck

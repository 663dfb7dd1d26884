// Test plugin `abi_old_header`: stands for a plugin compiled against the
// previous header, before the fix's flags and used_beacons, the table's
// capabilities and max_beacons and the config's per-beacon delays were appended. It declares its
// own copies of those two structs as they were then, and computes builtin:reference's fixes into
// them, so that the host must
//   - read no capabilities past the table's struct_size (the bytes after it
//     here look like a declaration: a host that reads them is caught), and
//   - report flags 0 and used beacons "not reported" for fixes whose appended
//     fields the plugin never writes (the reference it wraps raises OUTLIER
//     on the same pings: those flags must not leak through).
#include <cstddef>
#include <cstring>

#include "estimators/builtin_registry.h"
#include "lblcheck/estimator_abi.h"

namespace {

// lblcheck_fix as the previous header declared it: ends at reason.
struct previous_fix {
  uint32_t struct_size;
  int32_t status;
  int32_t valid;
  double x_m, y_m, z_m;
  int32_t has_covariance;
  double covariance[9];
  char reason[LBLCHECK_REASON_LEN];
};
static_assert(sizeof(previous_fix) == offsetof(lblcheck_fix, flags),
              "the previous fix struct is the current one up to flags");

// lblcheck_estimator_api as the previous header declared it: ends at destroy.
// Its fix() took that header's lblcheck_fix, the struct above under the same
// name: the signature keeps the name (so that the call type matches, for
// -fsanitize=function), and the body writes through previous_fix.
struct previous_api {
  uint32_t struct_size;
  uint32_t abi_version;
  const char* name;
  const char* version;
  lblcheck_estimator* (*create)(const lblcheck_config* config, char* error, size_t error_len);
  void (*reset)(lblcheck_estimator* self);
  int32_t (*fix)(lblcheck_estimator* self, const lblcheck_ping* ping, lblcheck_fix* out);
  void (*destroy)(lblcheck_estimator* self);
};
static_assert(sizeof(previous_api) == offsetof(lblcheck_estimator_api, capabilities),
              "the previous table is the current one up to capabilities");

const lblcheck_estimator_api* reference() {
  return lblcheck::find_builtin("reference");
}

// That header's config ended before the beacons' own delays: the plugin
// reads turnaround_s alone, so the host must move each reply to it.
lblcheck_estimator* old_create(const lblcheck_config* config, char* error, size_t error_len) {
  lblcheck_config as_read = *config;
  as_read.struct_size = offsetof(lblcheck_config, beacon_turnaround_s);
  return reference()->create(&as_read, error, error_len);
}
void old_reset(lblcheck_estimator* self) {
  reference()->reset(self);
}
int32_t old_fix(lblcheck_estimator* self, const lblcheck_ping* ping, lblcheck_fix* host_fix) {
  previous_fix* out = reinterpret_cast<previous_fix*>(host_fix);
  lblcheck_fix full;
  std::memset(&full, 0, sizeof(full));
  full.struct_size = sizeof(full);
  reference()->fix(self, ping, &full);
  // Only the fields this plugin's header knew.
  out->status = full.status;
  out->valid = full.valid;
  out->x_m = full.x_m;
  out->y_m = full.y_m;
  out->z_m = full.z_m;
  out->has_covariance = full.has_covariance;
  std::memcpy(out->covariance, full.covariance, sizeof(out->covariance));
  std::memcpy(out->reason, full.reason, sizeof(out->reason));
  return out->status;
}
void old_destroy(lblcheck_estimator* self) {
  reference()->destroy(self);
}

// The table, then bytes where the current header has capabilities and
// max_beacons: a host must not read them.
struct TableAndTrap {
  previous_api table;
  uint32_t trap_capabilities;
  uint32_t trap_max_beacons;
};
const TableAndTrap kTable = {{sizeof(previous_api), LBLCHECK_ABI_VERSION, "old-header", "0.9",
                              old_create, old_reset, old_fix, old_destroy},
                             0xffffffffu,
                             3u};

}  // namespace

extern "C" LBLCHECK_EXPORT const lblcheck_estimator_api* lblcheck_estimator_entry(uint32_t) {
  // The host reads it as the current table, within its struct_size.
  return reinterpret_cast<const lblcheck_estimator_api*>(&kTable.table);
}

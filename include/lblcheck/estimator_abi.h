/*
 * lblcheck estimator plugin ABI, version 1.
 *
 * A plugin is a shared library exporting ONE symbol:
 *
 *     const lblcheck_estimator_api* lblcheck_estimator_entry(uint32_t host_abi_version);
 *
 * It returns a pointer to a static table that starts with its own size and
 * ABI version (so the host can refuse a mismatch with a message naming both
 * versions) followed by function pointers. All buffers are owned by the
 * caller: the plugin never allocates memory the host must free, and never
 * keeps pointers into caller buffers past the call.
 *
 * Frame: x east, y north, z depth below the surface (positive down), metres.
 * Times in seconds. A round-trip time that is NaN means "no reply".
 *
 * The same messages (config, ping, fix) travel over the wire protocol of
 * docs/protocol.md for the out-of-process transports (isolated host process,
 * exec:COMMAND, tcp://HOST:PORT). Plain C99: usable from C and C++.
 */
#ifndef LBLCHECK_ESTIMATOR_ABI_H
#define LBLCHECK_ESTIMATOR_ABI_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define LBLCHECK_ABI_VERSION 1u
#define LBLCHECK_ENTRY_SYMBOL "lblcheck_estimator_entry"
#define LBLCHECK_MAX_BEACONS 16
#define LBLCHECK_REASON_LEN 128
#define LBLCHECK_MAX_OPTIONS 32
#define LBLCHECK_OPTION_LEN 128

/*
 * Appended fields. Structs grow only at their end; a field is present when the
 * struct's struct_size (for the API table: its struct_size) covers it, so a
 * plugin built against an older header keeps working unchanged. A host zeroes
 * every fix field before the call: a plugin that does not know a field leaves
 * it 0, which always means "nothing to say" (no flags, beacons not reported).
 */

/* True when a struct of `size` bytes (the struct_size the other side declared)
 * holds the whole of `field`: read an appended field only then. */
#define LBLCHECK_STRUCT_COVERS(size, Struct, field) \
  ((size) >= offsetof(Struct, field) + sizeof(((Struct*)0)->field))

/* lblcheck_fix.flags: what the estimator says about its own fix. The harness
 * judges these bits, never the reason text (docs/estimators.md, "Flags"). */
#define LBLCHECK_FLAG_OUTLIER                                \
  (1u << 0) /* a reply was judged an outlier and left out or \
               down-weighted; used_beacons says which were used */
#define LBLCHECK_FLAG_AMBIGUOUS                                \
  (1u << 1) /* another position fits the replies about as well \
               (mirror root): this fix is one of them */
#define LBLCHECK_FLAG_DEGRADED                                  \
  (1u << 2) /* a fix, of reduced quality (no redundancy left to \
               check it, weak geometry); shown, never an excuse */

/* lblcheck_estimator_api.capabilities: what the estimator promises. A plugin
 * that declares nothing (0, or a table too short to hold the field) is judged
 * by the defaults: no promise beyond what every estimator owes. A declared
 * promise turns a decline into a failure, never a wrong fix into a pass. */
#define LBLCHECK_CAP_STATELESS                                                            \
  (1u << 0)                               /* a fix depends on its ping alone (not on t_s, \
                                             not on earlier pings) */
#define LBLCHECK_CAP_USES_PRIOR (1u << 1) /* reads ping.prior_*: picks the root nearer it */
#define LBLCHECK_CAP_COVARIANCE (1u << 2) /* every OK fix carries a covariance */
#define LBLCHECK_CAP_NO_DEPTH (1u << 3)   /* solves in 3-D when the ping has no depth */
#define LBLCHECK_CAP_FLAGS (1u << 4)      /* raises LBLCHECK_FLAG_* as documented */

#if defined(_WIN32)
#define LBLCHECK_EXPORT __declspec(dllexport)
#else
#define LBLCHECK_EXPORT __attribute__((visibility("default")))
#endif

typedef enum lblcheck_status {
  LBLCHECK_OK = 0,            /* a valid fix */
  LBLCHECK_NO_FIX = 1,        /* the estimator declines to fix (too few replies, no convergence) */
  LBLCHECK_INVALID_INPUT = 2, /* the ping or config is unusable (NaN depth, negative time, ...) */
  LBLCHECK_ERROR = 3          /* internal failure of the estimator */
} lblcheck_status;

typedef struct lblcheck_beacon {
  double x_m, y_m, z_m;
} lblcheck_beacon;

typedef struct lblcheck_option {
  char key[LBLCHECK_OPTION_LEN];
  char value[LBLCHECK_OPTION_LEN];
} lblcheck_option;

typedef struct lblcheck_config {
  uint32_t struct_size; /* sizeof(lblcheck_config) as the caller compiled it */
  uint32_t num_beacons; /* 1..LBLCHECK_MAX_BEACONS */
  lblcheck_beacon beacons[LBLCHECK_MAX_BEACONS];
  double sound_speed_mps;
  double turnaround_s;
  uint64_t seed; /* for estimators with randomness: same seed, same answers */
  uint32_t num_options;
  lblcheck_option options[LBLCHECK_MAX_OPTIONS]; /* estimator-specific key=value settings */
  /* Appended: the one-way timing noise the harness puts on the replies (s);
   * range sigma = sound_speed_mps * timing_sigma_s. 0: not stated. */
  double timing_sigma_s;
  /* Appended: the transponders, which may differ. beacon_turnaround_s[b] is
   * the delay inside beacon b's round trips (s); turnaround_s above is then
   * the scenario-wide value, and every beacon's when they all agree.
   * beacon_reply_channel[b] is the channel (frequency slot) beacon b replies
   * on, numbered from 1; 0: not stated. A plugin whose table declares an
   * older config_size (or none) is given reply times moved to turnaround_s,
   * so that it ranges right without knowing these (docs/estimators.md). */
  double beacon_turnaround_s[LBLCHECK_MAX_BEACONS];
  int32_t beacon_reply_channel[LBLCHECK_MAX_BEACONS];
  /* Nonzero: the replies were timed one way, by synchronised clocks (each
   * beacon transmits beacon_turnaround_s[b] after the ping time by its own
   * clock; the vehicle times the arrival by its own). twtt_s[b] is then
   * 2 x the measured one-way time + beacon_turnaround_s[b], so that the
   * two-way range formula stays right; the clocks' errors are in it. */
  int32_t one_way_ranging;
} lblcheck_config;

typedef struct lblcheck_ping {
  uint32_t struct_size;
  uint32_t num_beacons;                /* equals the config's */
  double t_s;                          /* ping time */
  double twtt_s[LBLCHECK_MAX_BEACONS]; /* round-trip reply time per beacon; NaN = no reply */
  int32_t has_depth;                   /* nonzero: depth_m holds a depth-sensor reading */
  double depth_m;
  int32_t has_prior; /* nonzero: prior_* holds a dead-reckoning position */
  double prior_x_m, prior_y_m, prior_z_m;
} lblcheck_ping;

typedef struct lblcheck_fix {
  uint32_t struct_size;
  int32_t status; /* lblcheck_status */
  int32_t valid;  /* nonzero: x/y/z hold a position */
  double x_m, y_m, z_m;
  int32_t has_covariance;
  double covariance[9];             /* row-major 3x3, m^2 */
  char reason[LBLCHECK_REASON_LEN]; /* NUL-terminated, human-readable; never judged */
  /* Appended (0 from a plugin that does not know them). */
  uint32_t flags;        /* LBLCHECK_FLAG_* bits */
  uint32_t used_beacons; /* bit b set: beacon b's reply was used; 0: not reported */
} lblcheck_fix;

typedef struct lblcheck_estimator lblcheck_estimator; /* opaque instance */

typedef struct lblcheck_estimator_api {
  uint32_t struct_size; /* sizeof(lblcheck_estimator_api) */
  uint32_t abi_version; /* LBLCHECK_ABI_VERSION the plugin was built against */
  const char* name;     /* short name, e.g. "reference" */
  const char* version;  /* the estimator's own version string */

  /* Returns NULL on failure and writes a reason into error (caller-owned, error_len bytes). */
  lblcheck_estimator* (*create)(const lblcheck_config* config, char* error, size_t error_len);
  /* Forget all state: the next fix is a fresh start. */
  void (*reset)(lblcheck_estimator* self);
  /* Computes a fix for one ping into the caller-owned *out. Returns out->status. */
  int32_t (*fix)(lblcheck_estimator* self, const lblcheck_ping* ping, lblcheck_fix* out);
  void (*destroy)(lblcheck_estimator* self);
  /* Appended: promises (LBLCHECK_CAP_* bits) and the most beacons create()
   * accepts (0: LBLCHECK_MAX_BEACONS). */
  uint32_t capabilities;
  uint32_t max_beacons;
  /* Appended: sizeof(lblcheck_config) as the plugin was compiled, so the
   * host knows which config fields it reads (0 or not covered: the config
   * before beacon_turnaround_s). */
  uint32_t config_size;
} lblcheck_estimator_api;

typedef const lblcheck_estimator_api* (*lblcheck_entry_fn)(uint32_t host_abi_version);

#ifdef __cplusplus
}
#endif

#endif /* LBLCHECK_ESTIMATOR_ABI_H */

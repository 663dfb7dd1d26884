/*
 * An lblcheck estimator plugin in plain C99: the whole ABI of
 * <lblcheck/estimator_abi.h> in one file. Build it with the CMakeLists.txt
 * beside it (find_package(lblcheck), target lblcheck::abi) and run it with
 *
 *     lblcheck ... --estimator ./libexample_plugin.so
 *
 * Options: max_residual_rms_m=VALUE (replies whose best fit leaves a larger
 * residual RMS, in metres, are declined as inconsistent; default 0.5).
 */
#include <lblcheck/estimator_abi.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "simple_lbl_solver.h"

struct lblcheck_estimator {
  simple_lbl_problem problem;
};

static lblcheck_estimator* example_create(const lblcheck_config* config, char* error,
                                          size_t error_len) {
  lblcheck_estimator* self;
  uint32_t i;
  if (config->num_beacons < 1 || config->num_beacons > SIMPLE_LBL_MAX_BEACONS) {
    snprintf(error, error_len, "need 1..%d beacons, got %u", SIMPLE_LBL_MAX_BEACONS,
             (unsigned)config->num_beacons);
    return NULL;
  }
  self = (lblcheck_estimator*)calloc(1, sizeof *self);
  if (self == NULL) {
    snprintf(error, error_len, "out of memory");
    return NULL;
  }
  self->problem.num_beacons = (int)config->num_beacons;
  for (i = 0; i < config->num_beacons; ++i) {
    self->problem.beacons[i].x_m = config->beacons[i].x_m;
    self->problem.beacons[i].y_m = config->beacons[i].y_m;
    self->problem.beacons[i].z_m = config->beacons[i].z_m;
    /* Each transponder's own delay, from a host that states it; an older
     * host's config ends before beacon_turnaround_s: one delay for all. */
    self->problem.turnaround_s[i] =
        LBLCHECK_STRUCT_COVERS(config->struct_size, lblcheck_config, beacon_turnaround_s)
            ? config->beacon_turnaround_s[i]
            : config->turnaround_s;
  }
  self->problem.sound_speed_mps = config->sound_speed_mps;
  for (i = 0; i < config->num_options; ++i) {
    if (strcmp(config->options[i].key, "max_residual_rms_m") == 0) {
      char* end = NULL;
      const double value = strtod(config->options[i].value, &end);
      self->problem.max_residual_rms_m = value;
      if (end == config->options[i].value || *end != '\0' || !(value > 0.0) || !isfinite(value)) {
        snprintf(error, error_len, "max_residual_rms_m: not a positive number: '%s'",
                 config->options[i].value);
        free(self);
        return NULL;
      }
    } else {
      snprintf(error, error_len, "unknown option '%s'", config->options[i].key);
      free(self);
      return NULL;
    }
  }
  return self;
}

static void example_reset(lblcheck_estimator* self) {
  (void)self; /* no state between pings */
}

static int32_t example_fix(lblcheck_estimator* self, const lblcheck_ping* ping, lblcheck_fix* out) {
  simple_lbl_point start, position;
  const simple_lbl_point* start_ptr = NULL;
  simple_lbl_result result;
  out->valid = 0;
  out->has_covariance = 0;
  if (ping->has_prior) {
    start.x_m = ping->prior_x_m;
    start.y_m = ping->prior_y_m;
    start.z_m = ping->prior_z_m;
    start_ptr = &start;
  }
  result = simple_lbl_solve(&self->problem, ping->twtt_s, ping->has_depth ? &ping->depth_m : NULL,
                            start_ptr, &position, out->reason, LBLCHECK_REASON_LEN);
  switch (result) {
    case SIMPLE_LBL_OK:
      out->status = LBLCHECK_OK;
      out->valid = 1;
      out->x_m = position.x_m;
      out->y_m = position.y_m;
      out->z_m = position.z_m;
      break;
    case SIMPLE_LBL_BAD_INPUT:
      out->status = LBLCHECK_INVALID_INPUT;
      break;
    default:
      out->status = LBLCHECK_NO_FIX;
      break;
  }
  return out->status;
}

static void example_destroy(lblcheck_estimator* self) {
  free(self);
}

/* What it promises (docs/estimators.md, "Flags and capabilities"): no state
 * between pings; it uses the prior, to take of two roots that fit equally
 * well the one nearer it. It declines pings without a depth, gives no
 * covariance and raises no flags, so it declares none of those. */
#define EXAMPLE_CAPABILITIES (LBLCHECK_CAP_STATELESS | LBLCHECK_CAP_USES_PRIOR)

/* clang-format off */
static const lblcheck_estimator_api kExampleApi = {
    sizeof(lblcheck_estimator_api),
    LBLCHECK_ABI_VERSION,
    "example-c",
    "1.0",
    example_create,
    example_reset,
    example_fix,
    example_destroy,
    EXAMPLE_CAPABILITIES,
    SIMPLE_LBL_MAX_BEACONS,
    sizeof(lblcheck_config)};
/* clang-format on */

LBLCHECK_EXPORT const lblcheck_estimator_api* lblcheck_estimator_entry(uint32_t host_abi_version) {
  /* A host of another ABI version gets the table anyway: it reads our
   * abi_version and refuses with a message naming both versions. */
  (void)host_abi_version;
  return &kExampleApi;
}

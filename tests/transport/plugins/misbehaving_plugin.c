/*
 * Test plugin for the isolation tests: behaves (a trivial, deterministic
 * "fix": x = t_s, y = first round-trip time, z = depth or 0) except on the
 * ping whose t_s equals the option trigger_t_s (default 3), where it does
 * what the option mode says:
 *   segv   write through a null pointer          abort  abort()
 *   exit   exit(3) from inside fix()             hang   sleep forever
 *   chatty print to stdout (must not corrupt the protocol stream) and fix
 * The option create=fail makes create() refuse with a reason.
 */
#include <lblcheck/estimator_abi.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

struct lblcheck_estimator {
  char mode[LBLCHECK_OPTION_LEN];
  double trigger_t_s;
};

static int* volatile g_null_table = NULL; /* volatile: the compiler cannot see it is null */

static lblcheck_estimator* create(const lblcheck_config* config, char* error, size_t error_len) {
  lblcheck_estimator* self = (lblcheck_estimator*)calloc(1, sizeof *self);
  uint32_t i;
  if (self == NULL) {
    snprintf(error, error_len, "out of memory");
    return NULL;
  }
  strcpy(self->mode, "ok");
  self->trigger_t_s = 3.0;
  for (i = 0; i < config->num_options; ++i) {
    const char* key = config->options[i].key;
    const char* value = config->options[i].value;
    if (strcmp(key, "mode") == 0) snprintf(self->mode, sizeof self->mode, "%s", value);
    if (strcmp(key, "trigger_t_s") == 0) self->trigger_t_s = atof(value);
    if (strcmp(key, "create") == 0 && strcmp(value, "fail") == 0) {
      snprintf(error, error_len, "create=fail was asked for");
      free(self);
      return NULL;
    }
  }
  return self;
}

static void reset(lblcheck_estimator* self) {
  (void)self;
}

static int32_t fix(lblcheck_estimator* self, const lblcheck_ping* ping, lblcheck_fix* out) {
  if (ping->t_s == self->trigger_t_s) {
    if (strcmp(self->mode, "segv") == 0) g_null_table[0] = 1;
    if (strcmp(self->mode, "abort") == 0) abort();
    if (strcmp(self->mode, "exit") == 0) exit(3);
    if (strcmp(self->mode, "hang") == 0) {
      for (;;) sleep(3600);
    }
    if (strcmp(self->mode, "chatty") == 0) {
      printf("chatty plugin: a line on stdout\n");
      fflush(stdout);
    }
  }
  out->status = LBLCHECK_OK;
  out->valid = 1;
  out->x_m = ping->t_s;
  out->y_m = ping->twtt_s[0];
  out->z_m = ping->has_depth ? ping->depth_m : 0.0;
  out->has_covariance = 0;
  snprintf(out->reason, LBLCHECK_REASON_LEN, "misbehaving plugin, mode %.64s", self->mode);
  return out->status;
}

static void destroy(lblcheck_estimator* self) {
  free(self);
}

static const lblcheck_estimator_api kApi = {sizeof(lblcheck_estimator_api),
                                            LBLCHECK_ABI_VERSION,
                                            "misbehaving",
                                            "0.0.1-test",
                                            create,
                                            reset,
                                            fix,
                                            destroy};

LBLCHECK_EXPORT const lblcheck_estimator_api* lblcheck_estimator_entry(uint32_t host_abi_version) {
  (void)host_abi_version;
  return &kApi;
}

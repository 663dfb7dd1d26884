/*
 * A vehicle-side estimator in plain C99 with POSIX sockets only: it connects
 * to the lblcheck simulator (as the paper's QNX vehicle computer was linked
 * to its simulator over TCP/IP) and answers the wire protocol of
 * docs/protocol.md with fixes from simple_lbl_solver.c. In closed-loop HIL
 * (`lblcheck hil-serve --loop closed`) it is also the autopilot: it takes the
 * mission plan (PLAN), keeps its own navigation estimate (the last fix,
 * carried forward by dead reckoning from the heading and speed of each NAV)
 * and answers each NAV with heading and speed set-points (HELM) from
 * line-of-sight guidance along the plan.
 *
 *     vehicle_tcp_client HOST PORT
 *     vehicle_tcp_client --stdio
 *
 * With --stdio it speaks the same protocol on stdin and stdout instead, so the
 * harness can start it itself: `lblcheck mission --loop closed --helm vehicle
 * --estimator 'exec:vehicle_tcp_client --stdio'`.
 *
 * Everything a port to an embedded computer needs is in this file: the
 * checksum, the line framing, the tokens, and one reply per request, sent
 * before the next request is read. Exit status: 0 after BYE or when the
 * simulator closes, 1 on a connection or protocol failure, 2 on bad usage.
 */
#define _POSIX_C_SOURCE 200112L
#include <errno.h>
#include <math.h>
#include <netdb.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/types.h>
#include <unistd.h>

#include "simple_lbl_solver.h"

#define PROTOCOL_VERSION 1
#define ABI_VERSION 1
#define MAX_LINE 4096 /* bytes, including "*XXXXXXXX\n" */
#define MAX_TOKENS 64
#define SOFTWARE "vehicle-example"
#define SOFTWARE_VERSION "1.0"

/* ---- checksum: CRC-32 (zlib/Ethernet), bitwise, no table ---- */
static unsigned long crc32_of(const char* data, size_t len) {
  unsigned long crc = 0xFFFFFFFFUL;
  size_t i;
  int bit;
  for (i = 0; i < len; ++i) {
    crc ^= (unsigned char)data[i];
    for (bit = 0; bit < 8; ++bit) crc = (crc & 1UL) ? (crc >> 1) ^ 0xEDB88320UL : crc >> 1;
  }
  return (crc ^ 0xFFFFFFFFUL) & 0xFFFFFFFFUL;
}

/* ---- sending: one sealed line per reply ---- */
static int g_in = -1;  /* the connection, or stdin with --stdio */
static int g_out = -1; /* the connection, or stdout with --stdio */

static int send_payload(const char* payload) {
  char line[MAX_LINE + 16];
  size_t len = strlen(payload), done = 0;
  if (len + 10 > MAX_LINE) return -1;
  memcpy(line, payload, len);
  sprintf(line + len, "*%08lx\n", crc32_of(payload, len));
  len += 10;
  while (done < len) {
    ssize_t n = write(g_out, line + done, len - done); /* SIGPIPE is ignored */
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return -1;
    done += (size_t)n;
  }
  return 0;
}

/* Appends text percent-encoded (bytes outside '!'..'~', and '%', '*'). */
static void append_text(char* out, size_t cap, const char* text) {
  static const char hex[] = "0123456789ABCDEF";
  size_t n = strlen(out);
  if (*text == '\0' || strcmp(text, "-") == 0) {
    snprintf(out + n, cap - n, "%s", *text == '\0' ? "-" : "%2D");
    return;
  }
  for (; *text != '\0' && n + 4 < cap; ++text) {
    unsigned char c = (unsigned char)*text;
    if (c <= 0x20 || c >= 0x7F || c == '%' || c == '*') {
      out[n++] = '%';
      out[n++] = hex[c >> 4];
      out[n++] = hex[c & 15];
    } else {
      out[n++] = (char)c;
    }
  }
  out[n] = '\0';
}

static void append_number(char* out, size_t cap, double v) {
  size_t n = strlen(out);
  if (isnan(v)) {
    snprintf(out + n, cap - n, " nan");
  } else {
    snprintf(out + n, cap - n, " %.17g", v); /* round-trips exactly */
  }
}

static int send_error(const char* code, const char* text) {
  char payload[MAX_LINE];
  snprintf(payload, sizeof payload, "ERROR %s ", code);
  append_text(payload, sizeof payload, text);
  return send_payload(payload);
}

/* ---- parsing ---- */
static int parse_number(const char* token, double* out) {
  char* end = NULL;
  if (strcmp(token, "-") == 0) return 0;
  *out = strtod(token, &end);
  return end != token && *end == '\0';
}

static int parse_count(const char* token, long max, long* out) {
  char* end = NULL;
  *out = strtol(token, &end, 10);
  return end != token && *end == '\0' && *out >= 0 && *out <= max;
}

/* ---- the estimator state ---- */
static simple_lbl_problem g_problem;
static int g_configured = 0;
static long g_group_left = 0; /* BEACON/OPTION lines still expected after CONFIG */
static long g_group_beacons = 0;
static long g_group_seen = 0;
static int g_group_bad = 0;

/* ---- the autopilot state (closed-loop HIL) ---- */
#define MAX_WAYPOINTS 4096
#define LOOKAHEAD_M 8.0
static double g_wp[MAX_WAYPOINTS][2];
static long g_num_wp = 0;
static long g_next_wp = 1; /* the leg being flown ends at waypoint g_next_wp */
static double g_plan_speed_mps = 0.0;
static long g_plan_left = 0; /* WAYPOINT lines still expected after PLAN */
static long g_plan_seen = 0;
static int g_plan_bad = 0;
static int g_planned = 0;
static double g_nav[2] = {0.0, 0.0}; /* navigation estimate (x east, y north) */
static double g_nav_t_s = 0.0;       /* time of the estimate */
static double g_last_heading_deg = 0.0;

static const double kPi = 3.14159265358979323846;

/* The fix of a ping becomes the navigation estimate. */
static void take_fix(double t_s, double x_m, double y_m) {
  g_nav[0] = x_m;
  g_nav[1] = y_m;
  g_nav_t_s = t_s;
}

static int handle_ping(char** tok, int count) {
  char payload[MAX_LINE], reason[128];
  double twtt[SIMPLE_LBL_MAX_BEACONS], depth = 0.0, prior[3] = {0, 0, 0};
  int has_depth, has_prior, i;
  long n;
  simple_lbl_point start, position;
  simple_lbl_result result;
  const char* status = "NO_FIX";
  if (count < 8 || !parse_count(tok[7], SIMPLE_LBL_MAX_BEACONS, &n) || count != 8 + n) {
    return send_error("syntax", "malformed PING");
  }
  if (!g_configured) return send_error("sequence", "PING before CONFIG");
  if (n != g_problem.num_beacons) return send_error("input", "wrong number of round-trip times");
  has_depth = strcmp(tok[3], "-") != 0;
  has_prior = strcmp(tok[4], "-") != 0;
  if ((has_depth && !parse_number(tok[3], &depth)) ||
      (has_prior && !(parse_number(tok[4], &prior[0]) && parse_number(tok[5], &prior[1]) &&
                      parse_number(tok[6], &prior[2])))) {
    return send_error("syntax", "malformed PING depth or prior");
  }
  for (i = 0; i < n; ++i) {
    twtt[i] = NAN; /* "-": no reply */
    if (strcmp(tok[8 + i], "-") != 0 && !parse_number(tok[8 + i], &twtt[i])) {
      return send_error("syntax", "malformed PING round-trip time");
    }
  }
  start.x_m = prior[0];
  start.y_m = prior[1];
  start.z_m = prior[2];
  result = simple_lbl_solve(&g_problem, twtt, has_depth ? &depth : NULL, has_prior ? &start : NULL,
                            &position, reason, sizeof reason);
  if (result == SIMPLE_LBL_OK) status = "OK";
  if (result == SIMPLE_LBL_BAD_INPUT) status = "INVALID_INPUT";
  snprintf(payload, sizeof payload, "FIX %s %s %d", tok[1], status, result == SIMPLE_LBL_OK);
  append_number(payload, sizeof payload, result == SIMPLE_LBL_OK ? position.x_m : NAN);
  append_number(payload, sizeof payload, result == SIMPLE_LBL_OK ? position.y_m : NAN);
  append_number(payload, sizeof payload, result == SIMPLE_LBL_OK ? position.z_m : NAN);
  strcat(payload, " 0 "); /* no covariance */
  append_text(payload, sizeof payload, reason);
  if (result == SIMPLE_LBL_OK) {
    double t_s = 0.0;
    if (parse_number(tok[2], &t_s)) take_fix(t_s, position.x_m, position.y_m);
  }
  return send_payload(payload);
}

/* Line-of-sight guidance: steer toward a point LOOKAHEAD_M ahead of the
 * estimate's projection on the current leg; the next leg once the projection
 * passes the leg's end. Returns 1 when the last leg is passed. */
static int guide(double* heading_deg) {
  while (g_next_wp < g_num_wp) {
    const double* a = g_wp[g_next_wp - 1];
    const double* b = g_wp[g_next_wp];
    double ux = b[0] - a[0], uy = b[1] - a[1], leg = sqrt(ux * ux + uy * uy), along, tx, ty;
    if (leg <= 0.0) {
      ++g_next_wp;
      continue;
    }
    ux /= leg;
    uy /= leg;
    along = (g_nav[0] - a[0]) * ux + (g_nav[1] - a[1]) * uy;
    if (along >= leg) {
      ++g_next_wp;
      continue;
    }
    if (along < 0.0) along = 0.0;
    tx = a[0] + ux * (along + LOOKAHEAD_M);
    ty = a[1] + uy * (along + LOOKAHEAD_M);
    g_last_heading_deg = atan2(tx - g_nav[0], ty - g_nav[1]) * 180.0 / kPi;
    if (g_last_heading_deg < 0.0) g_last_heading_deg += 360.0;
    *heading_deg = g_last_heading_deg;
    return 0;
  }
  *heading_deg = g_last_heading_deg;
  return 1;
}

/* NAV <id> <t_s> <depth_m> <heading_deg> <speed_mps>: dead-reckon to t_s
 * from the sensors, then answer HELM <id> <heading_deg> <speed_mps> RUN|DONE. */
static int handle_nav(char** tok, int count) {
  char payload[256];
  double t_s, heading_deg, speed_mps, setpoint_deg;
  int done;
  if (count != 6 || !parse_number(tok[2], &t_s) || !parse_number(tok[4], &heading_deg) ||
      !parse_number(tok[5], &speed_mps)) {
    return send_error("syntax", "malformed NAV");
  }
  if (!g_planned) return send_error("sequence", "NAV before a PLAN");
  if (t_s > g_nav_t_s) {
    double h = heading_deg * kPi / 180.0, dt = t_s - g_nav_t_s;
    g_nav[0] += speed_mps * dt * sin(h);
    g_nav[1] += speed_mps * dt * cos(h);
    g_nav_t_s = t_s;
  }
  done = guide(&setpoint_deg);
  snprintf(payload, sizeof payload, "HELM %s", tok[1]);
  append_number(payload, sizeof payload, setpoint_deg);
  append_number(payload, sizeof payload, g_plan_speed_mps);
  strcat(payload, done ? " DONE" : " RUN");
  return send_payload(payload);
}

static int finish_plan(void) {
  char payload[256] = "READY ";
  if (g_plan_bad || g_num_wp < 2) {
    g_planned = 0;
    return send_error("syntax", "bad PLAN group");
  }
  g_planned = 1;
  g_next_wp = 1;
  g_last_heading_deg = 0.0;
  take_fix(0.0, g_wp[0][0], g_wp[0][1]); /* the vehicle starts at the first waypoint */
  append_text(payload, sizeof payload, SOFTWARE " autopilot");
  return send_payload(payload);
}

static int handle_plan_line(char** tok, int count) {
  double v[3];
  long index;
  if (count != 5 || strcmp(tok[0], "WAYPOINT") != 0 ||
      !parse_count(tok[1], MAX_WAYPOINTS - 1, &index) || index != g_plan_seen ||
      !parse_number(tok[2], &v[0]) || !parse_number(tok[3], &v[1]) ||
      !parse_number(tok[4], &v[2])) {
    g_plan_bad = 1;
  } else {
    g_wp[index][0] = v[0];
    g_wp[index][1] = v[1];
  }
  ++g_plan_seen;
  if (--g_plan_left == 0) return finish_plan();
  return 0;
}

static int finish_group(void) {
  char payload[256] = "READY ";
  if (g_group_bad || g_group_beacons < 1) {
    g_configured = 0;
    return send_error("create", "bad CONFIG group");
  }
  g_problem.num_beacons = (int)g_group_beacons;
  g_configured = 1;
  append_text(payload, sizeof payload, SOFTWARE " " SOFTWARE_VERSION);
  return send_payload(payload);
}

static int handle_group_line(char** tok, int count) {
  double v[3];
  long index;
  if (g_group_seen < g_group_beacons) {
    if (count != 6 || strcmp(tok[0], "BEACON") != 0 || !parse_count(tok[1], 15, &index) ||
        index != g_group_seen || !parse_number(tok[3], &v[0]) || !parse_number(tok[4], &v[1]) ||
        !parse_number(tok[5], &v[2])) {
      g_group_bad = 1;
    } else {
      g_problem.beacons[index].x_m = v[0];
      g_problem.beacons[index].y_m = v[1];
      g_problem.beacons[index].z_m = v[2];
    }
  } else if (count != 3 || strcmp(tok[0], "OPTION") != 0) {
    g_group_bad = 1; /* this example takes no options but accepts well-formed ones */
  }
  ++g_group_seen;
  if (--g_group_left == 0) return finish_group();
  return 0;
}

/* Returns 1 to go on, 0 to end the session (BYE, refused handshake, send failure). */
static int handle_line(char* line) {
  char* tok[MAX_TOKENS];
  int count = 0;
  char* star;
  char* p;
  unsigned long sent;
  size_t len = strlen(line);
  if (len > 0 && line[len - 1] == '\r') line[--len] = '\0';
  star = strrchr(line, '*');
  if (star == NULL || strlen(star) != 9) return send_error("checksum", "no checksum") == 0;
  sent = strtoul(star + 1, &p, 16);
  if (*p != '\0' || sent != crc32_of(line, (size_t)(star - line))) {
    if (g_group_left > 0) {
      g_group_bad = 1;
      ++g_group_seen;
      return (--g_group_left == 0 ? finish_group() : 0) == 0;
    }
    if (g_plan_left > 0) {
      g_plan_bad = 1;
      ++g_plan_seen;
      return (--g_plan_left == 0 ? finish_plan() : 0) == 0;
    }
    return send_error("checksum", "bad checksum") == 0;
  }
  *star = '\0';
  for (p = strtok(line, " "); p != NULL && count < MAX_TOKENS; p = strtok(NULL, " "))
    tok[count++] = p;
  if (count == 0) return send_error("syntax", "empty message") == 0;
  if (g_group_left > 0) return handle_group_line(tok, count) == 0;
  if (g_plan_left > 0) return handle_plan_line(tok, count) == 0;
  if (strcmp(tok[0], "HELLO") == 0) {
    char payload[256];
    if (count != 6) return send_error("syntax", "malformed HELLO") == 0;
    if (atol(tok[1]) != PROTOCOL_VERSION || atol(tok[2]) != ABI_VERSION) {
      snprintf(payload, sizeof payload,
               "version mismatch: " SOFTWARE
               " speaks wire protocol %d with ABI %d, the harness "
               "speaks wire protocol %s with ABI %s",
               PROTOCOL_VERSION, ABI_VERSION, tok[1], tok[2]);
      send_error("version", payload);
      return 0;
    }
    return send_payload("HELLO 1 1 estimator " SOFTWARE " " SOFTWARE_VERSION) == 0;
  }
  if (strcmp(tok[0], "CONFIG") == 0) {
    long beacons, options;
    if (count != 6 || !parse_count(tok[4], SIMPLE_LBL_MAX_BEACONS, &beacons) ||
        !parse_count(tok[5], 32, &options)) {
      return send_error("syntax", "malformed CONFIG") == 0;
    }
    double turnaround_s = 0.0;
    int b;
    if (!parse_number(tok[2], &g_problem.sound_speed_mps) || !parse_number(tok[3], &turnaround_s)) {
      return send_error("syntax", "malformed CONFIG numbers") == 0;
    }
    /* Protocol 1 states one delay for all transponders. */
    for (b = 0; b < SIMPLE_LBL_MAX_BEACONS; ++b) g_problem.turnaround_s[b] = turnaround_s;
    g_group_beacons = beacons;
    g_group_left = beacons + options;
    g_group_seen = 0;
    g_group_bad = 0;
    if (g_group_left == 0) return finish_group() == 0;
    return 1;
  }
  if (strcmp(tok[0], "RESET") == 0) {
    char payload[256] = "READY ";
    if (!g_configured) return send_error("sequence", "RESET before CONFIG") == 0;
    append_text(payload, sizeof payload, SOFTWARE " " SOFTWARE_VERSION);
    return send_payload(payload) == 0; /* the solver keeps no state between pings */
  }
  if (strcmp(tok[0], "PING") == 0) return handle_ping(tok, count) == 0;
  if (strcmp(tok[0], "NAV") == 0) return handle_nav(tok, count) == 0;
  if (strcmp(tok[0], "PLAN") == 0) {
    double speed_mps;
    long n;
    if (count != 3 || !parse_number(tok[1], &speed_mps) ||
        !parse_count(tok[2], MAX_WAYPOINTS, &n)) {
      return send_error("syntax", "malformed PLAN") == 0;
    }
    if (!g_configured) return send_error("sequence", "PLAN before CONFIG") == 0;
    g_plan_speed_mps = speed_mps;
    g_num_wp = n;
    g_plan_left = n;
    g_plan_seen = 0;
    g_plan_bad = 0;
    if (n == 0) return finish_plan() == 0;
    return 1;
  }
  if (strcmp(tok[0], "BYE") == 0) {
    send_payload("BYE");
    return 0;
  }
  if (strcmp(tok[0], "ERROR") == 0) return 1; /* the harness explains why it leaves */
  return send_error("syntax", "unknown message") == 0;
}

static int connect_to(const char* host, const char* port) {
  struct addrinfo hints, *found, *ai;
  int fd = -1, rc;
  memset(&hints, 0, sizeof hints);
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  rc = getaddrinfo(host, port, &hints, &found);
  if (rc != 0) {
    fprintf(stderr, "vehicle_tcp_client: cannot resolve %s: %s\n", host, gai_strerror(rc));
    return -1;
  }
  for (ai = found; ai != NULL && fd < 0; ai = ai->ai_next) {
    fd = socket(ai->ai_family, ai->ai_socktype, ai->ai_protocol);
    if (fd >= 0 && connect(fd, ai->ai_addr, ai->ai_addrlen) != 0) {
      close(fd);
      fd = -1;
    }
  }
  freeaddrinfo(found);
  if (fd < 0) fprintf(stderr, "vehicle_tcp_client: cannot connect to %s:%s\n", host, port);
  return fd;
}

int main(int argc, char** argv) {
  static char buffer[2 * MAX_LINE];
  size_t used = 0;
  int discarding = 0;
  signal(SIGPIPE, SIG_IGN);
  if (argc == 2 && strcmp(argv[1], "--stdio") == 0) {
    g_in = STDIN_FILENO;
    g_out = STDOUT_FILENO;
  } else if (argc == 3) {
    g_in = g_out = connect_to(argv[1], argv[2]);
    if (g_in < 0) return 1;
  } else {
    fprintf(stderr, "usage: vehicle_tcp_client HOST PORT | vehicle_tcp_client --stdio\n");
    return 2;
  }
  for (;;) {
    char* newline;
    ssize_t n = read(g_in, buffer + used, sizeof buffer - used - 1);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break; /* the simulator closed the connection */
    used += (size_t)n;
    buffer[used] = '\0';
    while ((newline = memchr(buffer, '\n', used)) != NULL) {
      size_t line_len = (size_t)(newline - buffer);
      int go_on = 1;
      *newline = '\0';
      if (discarding) {
        discarding = 0; /* the tail of an overlong line */
      } else if (line_len + 1 > MAX_LINE) {
        go_on = send_error("too-long", "message longer than 4096 bytes") == 0;
      } else {
        go_on = handle_line(buffer);
      }
      used -= line_len + 1;
      memmove(buffer, newline + 1, used);
      if (go_on <= 0) {
        return 0;
      }
    }
    if (used >= MAX_LINE) { /* no newline within the bound: drop up to the next one */
      if (!discarding && send_error("too-long", "message longer than 4096 bytes") != 0) break;
      discarding = 1;
      used = 0;
    }
  }
  return 0;
}

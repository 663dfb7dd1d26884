// Shared by the hil-serve tests: start `lblcheck hil-serve` on a free port,
// wait for it to end, and read its outputs.
#pragma once

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace lblcheck::test_support {

struct HilServer {
  FILE* out = nullptr;
  std::string port;  // empty: the server did not start
};

// Starts hil-serve with `args`, stderr to `log`; returns once it printed its port.
inline HilServer start_hil_server(const std::string& args, const std::filesystem::path& log) {
  HilServer s;
  const std::string cmd = std::string("'") + LBLCHECK_CLI + "' hil-serve --listen 127.0.0.1:0 " +
                          args + " 2> '" + log.string() + "'";
  s.out = popen(cmd.c_str(), "r");
  char line[512];
  while (s.out && std::fgets(line, sizeof line, s.out)) {
    const std::string l = line;
    const std::string key = "listening on 127.0.0.1:";
    if (const size_t at = l.find(key); at != std::string::npos) {
      s.port = l.substr(at + key.size());
      while (!s.port.empty() && (s.port.back() == '\n' || s.port.back() == '\r')) s.port.pop_back();
      break;
    }
  }
  return s;
}

// Distance (m) from (x, y) to the path through `path` (straight segments):
// how far a closed-loop vehicle strayed from the open-loop one, whatever the
// time lag along the track.
inline double distance_to_path_m(double x, double y,
                                 const std::vector<std::pair<double, double>>& path) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const double ax = path[i].first, ay = path[i].second;
    const double dx = path[i + 1].first - ax, dy = path[i + 1].second - ay;
    const double len2 = dx * dx + dy * dy;
    const double t = len2 > 0 ? std::clamp(((x - ax) * dx + (y - ay) * dy) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, std::hypot(x - ax - t * dx, y - ay - t * dy));
  }
  return best;
}

// Waits for the server to end; returns its exit code (-1 if killed).
inline int finish_hil_server(HilServer& s) {
  char line[512];
  while (std::fgets(line, sizeof line, s.out)) {
  }
  const int status = pclose(s.out);
  s.out = nullptr;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Data rows of a CSV with a header and '#' comments.
inline int csv_data_rows(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  std::string line;
  int rows = -1;  // the header
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] != '#') ++rows;
  }
  return rows;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace lblcheck::test_support

// Test helper: a headless Chromium (Debian's chromium) screenshot of a
// report page, for the tests that check a page renders as a user sees it.
// Each call starts its own browser with a fresh profile under `scratch` and
// waits for it to exit, so nothing is left running.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

namespace lblcheck::test_support {

inline constexpr const char* kChromium = "/usr/bin/chromium";

// The PNG of `html` at width x height CSS pixels (device scale 1), or nullopt
// with the browser's log in `log` when no screenshot came.
inline std::optional<std::filesystem::path> chromium_screenshot(
    const std::filesystem::path& html, const std::filesystem::path& scratch, int width_px,
    int height_px, std::string* log = nullptr) {
  namespace fs = std::filesystem;
  fs::create_directories(scratch);
  const fs::path shot = scratch / "screenshot.png", log_path = scratch / "chromium.log";
  const std::string cmd =
      std::string(kChromium) +
      " --headless --no-sandbox --disable-gpu --disable-background-networking --no-first-run"
      " --hide-scrollbars --force-device-scale-factor=1 --user-data-dir=" +
      (scratch / "profile").string() + " --window-size=" + std::to_string(width_px) + "," +
      std::to_string(height_px) + " --screenshot=" + shot.string() + " file://" +
      fs::absolute(html).string() + " > " + log_path.string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  (void)status;  // chromium's exit code varies with harmless warnings; the file decides
  if (fs::exists(shot) && fs::file_size(shot) > 0) return shot;
  if (log) {
    std::string text;
    if (FILE* f = std::fopen(log_path.c_str(), "r")) {
      char buf[4096];
      size_t n = 0;
      while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
      std::fclose(f);
    }
    *log = text;
  }
  return std::nullopt;
}

}  // namespace lblcheck::test_support

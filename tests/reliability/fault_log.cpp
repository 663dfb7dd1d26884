#include "tests/reliability/fault_log.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>

namespace lblcheck::reliability {
namespace {

std::array<int, 4>& counts() {
  static std::array<int, 4> c{};
  return c;
}

class FaultReport final : public ::testing::Environment {
 public:
  void TearDown() override {
    const std::array<int, 4>& c = counts();
    std::printf(
        "fault injection: tried %d faults: %d hostile plugins, %d hostile files, %d hostile TCP "
        "peers, %d interrupted runs\n",
        c[0] + c[1] + c[2] + c[3], c[0], c[1], c[2], c[3]);
  }
};

const auto* const g_report = ::testing::AddGlobalTestEnvironment(new FaultReport);

}  // namespace

void tried(Fault fault, int count) {
  counts()[static_cast<int>(fault)] += count;
}

}  // namespace lblcheck::reliability

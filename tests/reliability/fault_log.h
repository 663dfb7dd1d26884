// The fault-injection suite's tally: every test says what it tried (a hostile
// plugin, a hostile file, a hostile TCP peer, an interrupted run), and the
// test program prints the count when it ends, so the test output shows how
// much was thrown at lblcheck.
#pragma once

namespace lblcheck::reliability {

enum class Fault { kPlugin, kFile, kPeer, kInterruption };

// Counts `count` faults of one class as tried.
void tried(Fault fault, int count = 1);

}  // namespace lblcheck::reliability

// Test plugin `leak_per_fix`: every fix leaks 8 KiB of resident memory;
// the fixes themselves are the reference's. The story: a "flight recorder"
// keeps a snapshot of each fix (the ping and the solver's scratch state) so
// that the last fixes can be dumped after a field failure. It is process-wide,
// so that it survives the estimator being re-created, and it was meant to
// keep the last kRecorderEntries snapshots; but the trim compares the number
// of snapshots with the recorder's budget in BYTES, which it never reaches
// in practice: the recorder grows by one snapshot per fix for the life of
// the process. The leak is invisible in-process (nothing is lost track of:
// the memory is reachable), which is why only a resident-memory check finds it.
#include <cstring>
#include <vector>

#include "tests/estimators/broken/wrapped_reference.h"

namespace {

constexpr size_t kSnapshotBytes = 8 * 1024;
constexpr size_t kRecorderEntries = 64;
constexpr size_t kRecorderBudgetBytes = kRecorderEntries * kSnapshotBytes;

std::vector<std::vector<unsigned char>>& flight_recorder() {
  static std::vector<std::vector<unsigned char>> recorder;
  return recorder;
}

class LeakPerFix {
 public:
  static std::unique_ptr<LeakPerFix> create(const lblcheck_config& config, std::string& error) {
    auto self = std::make_unique<LeakPerFix>();
    if (!self->reference_.open(config, error)) return nullptr;
    return self;
  }
  void reset() { reference_.reset(); }
  void fix(const lblcheck_ping& ping, lblcheck_fix& out) {
    reference_.reference_fix(ping, out);
    // The snapshot: the ping, then the solver's scratch (written, so every
    // page of it is resident).
    std::vector<unsigned char> snapshot(kSnapshotBytes);
    std::memcpy(snapshot.data(), &ping, sizeof ping);
    std::memset(snapshot.data() + sizeof ping, 0x5a, kSnapshotBytes - sizeof ping);
    auto& recorder = flight_recorder();
    recorder.push_back(std::move(snapshot));
    // THE DEFECT: entries compared with a budget in bytes (meant: entries
    // against kRecorderEntries, or bytes against kRecorderBudgetBytes).
    if (recorder.size() > kRecorderBudgetBytes) recorder.erase(recorder.begin());
  }

 private:
  lblcheck::test_plugins::WrappedReference reference_;
};

}  // namespace

LBLCHECK_TEST_PLUGIN_ENTRY(LeakPerFix, "leak_per_fix")

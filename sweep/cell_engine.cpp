#include "sweep/cell_engine.h"

#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>

#include "oracle/multilateration.h"
#include "replies/reply_source_factory.h"
#include "scenarios/lbl_config.h"
#include "sweep/cell_ping.h"
#include "transport/metered_client.h"

namespace lblcheck::sweep {

namespace {

using Clock = CellEngine::Clock;

// Read-only state every worker shares.
struct CellContext {
  LblConfig config;
  std::unique_ptr<ReplySource> source;
  PingSettings ping;
  ToleranceOptions tolerance;
  OracleOptions oracle;
  double depth_m = 0.0;
  const CreateFailure* create_failure = nullptr;  // set: no estimator to call
  bool clocks_disagree = false;                   // one-way ranging with clock errors
};

// The cell's verdict from the estimator's outcome for its ping.
CellResult judge_cell(const CellContext& ctx, const CellTask& task, const CellPing& cp,
                      const FixOutcome& est) {
  const Vec3 pos = cp.truth_end_m;
  const OracleFix oracle = solve_fix(ctx.config, cp.ping, ctx.oracle);
  Judgement j = judge(pos, est, oracle, cp.ping.twtt_s, cp.direct, ctx.tolerance,
                      cp.ping.prior_pos_end_m, ctx.clocks_disagree);
  // create() failed whatever the vehicle position: the estimator's fault
  // everywhere, even where the geometry or the signal would excuse a fix.
  if (ctx.create_failure != nullptr) j.attribution = Attribution::kEstimatorDefect;
  CellResult c;
  c.key = task.key;
  c.x_m = task.x_m, c.y_m = task.y_m;
  c.verdict = j.verdict;
  c.attribution = j.attribution;
  c.est_x_m = est.has_position() ? est.pos_end_m->x() : std::numeric_limits<double>::quiet_NaN();
  c.est_y_m = est.has_position() ? est.pos_end_m->y() : std::numeric_limits<double>::quiet_NaN();
  c.err_m = j.est_err_m;
  c.oracle_err_m = j.oracle_err_m;
  c.hdop = oracle.usable ? oracle.hdop : std::numeric_limits<double>::quiet_NaN();
  return c;
}

// A cell whose fix was set aside (EstimatorClient::fix_or_set_aside): judged
// once its outcome is decided, which the full fix deadline does, not when it
// is looked at.
struct LateCell {
  size_t index = 0;
  CellPing ping;
  std::unique_ptr<LateFix> late;
};

// Set-aside fixes one worker may have in flight; each holds a sleeping
// estimator process for at most the fix deadline.
constexpr size_t kMaxLateCellsPerWorker = 32;

enum SlotState : uint8_t { kPending = 0, kDone = 1, kDiscarded = 2 };

class LevelRunner {
 public:
  LevelRunner(const CellContext& ctx, std::vector<std::unique_ptr<EstimatorClient>>& clients,
              CellSink* log, const SweepControl& control, std::optional<uint64_t> budget)
      : ctx_(ctx), clients_(clients), log_(log), control_(control), budget_(budget) {}

  // Computes tasks[first..) (tasks before `first` are already in `out`).
  // Returns false when stopped early; out then holds the contiguous prefix done.
  bool run(const std::vector<CellTask>& tasks, size_t first, std::vector<CellResult>& out,
           SweepProgress progress, const Clock::time_point start) {
    const size_t n = tasks.size();
    out.resize(n);
    std::vector<std::atomic<uint8_t>> state(n);
    for (size_t i = 0; i < n; ++i) state[i].store(i < first ? kDone : kPending);
    std::atomic<size_t> next{first};
    std::atomic<bool> halt{false};
    std::exception_ptr failure;
    std::mutex failure_mutex;
    auto stop_requested = [&] { return halt.load() || (control_.stop && control_.stop->load()); };
    auto finish = [&](size_t i, const CellPing& cp, const FixOutcome& est) {
      out[i] = judge_cell(ctx_, tasks[i], cp, est);
      // A stop (the terminal's Ctrl-C) cuts short the wait for an
      // out-of-process estimator: that TIMEOUT (or a crash it caused) is
      // ours, not the estimator's, so it is not kept.
      const bool suspect =
          (out[i].verdict == Verdict::kCrash || out[i].verdict == Verdict::kTimeout) &&
          control_.stop && control_.stop->load();
      state[i].store(suspect ? kDiscarded : kDone, std::memory_order_release);
    };
    auto worker = [&](EstimatorClient& client) {
      std::deque<LateCell> late_cells;
      // Decided late fixes are judged; one whose process computes is waited
      // for (it must not compete for a core with the cells that go on), and
      // so is the oldest when this worker holds too many.
      auto settle = [&](bool all) {
        for (auto it = late_cells.begin(); it != late_cells.end();) {
          std::optional<FixOutcome> est = it->late->poll();
          if (!est && (all || it->late->computing())) est = it->late->wait();
          if (!est) {
            ++it;
            continue;
          }
          finish(it->index, it->ping, *est);
          it = late_cells.erase(it);
        }
        if (late_cells.size() >= kMaxLateCellsPerWorker) {
          LateCell& oldest = late_cells.front();
          finish(oldest.index, oldest.ping, oldest.late->wait());
          late_cells.pop_front();
        }
      };
      try {
        while (!stop_requested()) {
          const size_t i = next.fetch_add(1);
          if (i >= n) break;
          if (budget_ && claimed_.fetch_add(1) >= *budget_) {
            halt = true;
            break;
          }
          if (!late_cells.empty()) settle(false);
          const CellTask& task = tasks[i];
          CellPing cp =
              make_cell_ping(*ctx_.source, ctx_.ping, Vec3(task.x_m, task.y_m, ctx_.depth_m));
          if (ctx_.create_failure != nullptr) {
            finish(i, cp, create_failure_outcome(*ctx_.create_failure));
            continue;
          }
          client.reset();  // every cell is a fresh start: no history leaks between cells
          FixAttempt attempt = client.fix_or_set_aside(cp.ping);
          if (attempt.late) {
            late_cells.push_back({i, std::move(cp), std::move(attempt.late)});
          } else {
            finish(i, cp, attempt.outcome);
          }
        }
        settle(true);
      } catch (...) {
        std::lock_guard lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        halt = true;
      }
    };
    std::vector<std::thread> threads;
    const size_t workers = std::min(clients_.size(), std::max<size_t>(1, n - first));
    for (size_t w = 0; w < workers && first < n; ++w)
      threads.emplace_back(worker, std::ref(*clients_[w]));

    size_t written = first;
    auto drain = [&] {
      while (written < n && state[written].load(std::memory_order_acquire) == kDone) {
        if (log_) log_->append(out[written]);
        ++written;
      }
      if (log_) log_->flush();
      progress.level_done = written;
      progress.cells_done = base_done_ + written;
      progress.elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
      if (control_.on_progress) control_.on_progress(progress);
    };
    // Writing cells.partial may fail (a full disk, a removed folder): the
    // workers are stopped and joined before the error leaves, never left
    // running while their stack unwinds.
    auto drain_or_halt = [&] {
      try {
        drain();
      } catch (...) {
        std::lock_guard lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        halt = true;
      }
    };
    std::atomic<bool> joined{false};
    std::thread joiner([&] {
      for (auto& t : threads) t.join();
      joined = true;
    });
    while (!joined.load()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      if (!halt.load()) drain_or_halt();
    }
    joiner.join();
    if (!failure) drain_or_halt();
    if (failure) std::rethrow_exception(failure);
    computed_ += written - first;
    out.resize(written);
    return written == n;
  }

  void set_base_done(uint64_t n) { base_done_ = n; }
  void set_sink(CellSink* sink) { log_ = sink; }
  uint64_t computed() const { return computed_; }

 private:
  const CellContext& ctx_;
  std::vector<std::unique_ptr<EstimatorClient>>& clients_;
  CellSink* log_;
  const SweepControl& control_;
  std::optional<uint64_t> budget_;
  std::atomic<uint64_t> claimed_{0};
  uint64_t base_done_ = 0;
  uint64_t computed_ = 0;
};

}  // namespace

struct CellEngine::State {
  CellContext ctx;
  std::optional<CreateFailure> create_failure;
  std::string capabilities;
  EstimatorIdentity identity;
  double trigger_level = 0.0;
  std::string times_description;
  std::vector<std::unique_ptr<EstimatorClient>> clients;
  std::vector<MeteredClient*> metered;
  std::unique_ptr<LevelRunner> runner;
  CellSink* sink = nullptr;
};

CellEngine::CellEngine(const Scenario& scenario, const SweepOptions& options,
                       const ClientFactory& make_client, const SweepControl& control)
    : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.trigger_level = trigger_level_for(scenario, options);
  CellContext& ctx = s.ctx;
  ctx.config = make_lbl_config(scenario);
  // The estimator is told the noise the sweep adds, as a real one is
  // configured with its sensor's timing accuracy.
  ctx.config.timing_sigma_s = options.tolerance.noise_sigma_s;
  ctx.source = make_reply_source(options.times, scenario, s.trigger_level);
  s.times_description = ctx.source->describe();
  ctx.ping = ping_settings_for(scenario, options);
  ctx.clocks_disagree = ctx.ping.one_way && !ctx.ping.one_way->perfect();
  ctx.tolerance = options.tolerance;
  ctx.oracle = oracle_options_for(options.tolerance);
  ctx.depth_m = scenario.grid.depth_m;

  // Open every worker's client up front, so a bad spec fails before any
  // work; each is metered (latency, resident memory) on its own.
  for (int w = 0; w < thread_count(options); ++w) {
    auto client = std::make_unique<MeteredClient>(make_client());
    s.metered.push_back(client.get());
    s.clients.push_back(std::move(client));
  }
  s.create_failure = configure_workers(s.clients, ctx.config, control.open_without_options);
  if (s.create_failure) ctx.create_failure = &*s.create_failure;
  s.capabilities = s.clients.front()->capabilities().describe();
  s.identity = s.clients.front()->identity();
  s.runner =
      std::make_unique<LevelRunner>(ctx, s.clients, nullptr, control, options.stop_after_cells);
}

CellEngine::~CellEngine() = default;

double CellEngine::trigger_level() const {
  return state_->trigger_level;
}
const std::string& CellEngine::times_description() const {
  return state_->times_description;
}
const std::string& CellEngine::capabilities() const {
  return state_->capabilities;
}
const EstimatorIdentity& CellEngine::estimator_identity() const {
  return state_->identity;
}
const std::optional<CreateFailure>& CellEngine::create_failure() const {
  return state_->create_failure;
}

bool CellEngine::run(const std::vector<CellTask>& tasks, size_t first, std::vector<CellResult>& out,
                     CellSink* sink, SweepProgress progress, Clock::time_point start) {
  state_->runner->set_sink(sink);
  return state_->runner->run(tasks, first, out, progress, start);
}

void CellEngine::set_base_done(uint64_t n) {
  state_->runner->set_base_done(n);
}
uint64_t CellEngine::computed() const {
  return state_->runner->computed();
}

ResourceSummary CellEngine::resources(const ResourceLimits& limits) {
  std::vector<const ResourceMeter*> meters;
  for (MeteredClient* m : state_->metered) {
    m->sample_now();
    meters.push_back(&m->meter());
  }
  return summarize_resources(meters, limits);
}

}  // namespace lblcheck::sweep

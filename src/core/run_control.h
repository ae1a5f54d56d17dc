#ifndef ANTENNA_CORE_RUN_CONTROL_H_
#define ANTENNA_CORE_RUN_CONTROL_H_

// What a running job asks of its caller: may it go on (the wall-clock limit
// of `antenna run --time-limit`), and where to say how far it is (the
// progress line on stderr). A job never prints; it reports here.

#include <chrono>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

namespace antenna {

/// A group of cooperating processes (MPI ranks: drivers/mpi_ranks.h). A
/// job that divides its work among them calls GatherAtRoot once, on every
/// rank, with its part.
class RankGroup {
 public:
  virtual ~RankGroup() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  /// The ranks on this machine (they share its cores).
  virtual int local_size() const = 0;
  /// Every rank's `mine`, concatenated in rank order, at rank 0; empty on
  /// the other ranks.
  virtual std::vector<double> GatherAtRoot(const std::vector<double>& mine) const = 0;
};

/// How one job is divided among processes: shard `shard_index` of
/// `shard_count` (antenna run --shard K/N, each process on its own), and/or
/// the ranks of an MPI run. Only kinds that divide their members
/// (montecarlo) accept more than one shard or rank.
struct JobDistribution {
  int shard_index = 0;
  int shard_count = 1;
  const RankGroup* ranks = nullptr;  ///< null: one process
  bool distributed() const { return shard_count > 1 || (ranks && ranks->size() > 1); }
};

class RunControl {
 public:
  using Clock = std::chrono::steady_clock;
  /// Receives one progress line (no newline), at most once a second.
  using ProgressSink = std::function<void(const std::string& line)>;

  /// Where the limit and the progress lines read the time (a test's clock;
  /// the steady clock if null).
  using ClockSource = std::function<Clock::time_point()>;

  /// No limit and no progress reporting.
  RunControl();
  /// The same, on the clock `now` (for tests: a clock that moves only when
  /// the test says, tests/job_layer_reliability_test.cc; the CLI's test
  /// hook ANTENNA_TEST_CLOCK_STEP_S, src/cli/commands.cc).
  explicit RunControl(ClockSource now);

  /// The time on this control's clock.
  Clock::time_point Now() const { return now_ ? now_() : Clock::now(); }

  /// Jobs stop with termination `time_limit` once `seconds` have passed
  /// since construction (0: no limit).
  void set_time_limit_s(double seconds);
  double time_limit_s() const { return time_limit_s_; }
  /// Progress lines start after `quiet_s` seconds (default 2 s).
  void set_progress(ProgressSink sink, double quiet_s = 2.0);

  /// True once the time limit has passed.
  bool TimeUp() const;
  /// Seconds left before the limit (infinity without one).
  double RemainingS() const;
  double ElapsedS() const;

  /// "what: done / total unit (P %), about S s left" on the sink, throttled;
  /// the time left is estimated from the time since `phase_start`. Not
  /// shown while a Progress of the whole job is active (an inner step's
  /// count is not the job's).
  void Report(const std::string& what, double done, double total, const char* unit,
              Clock::time_point phase_start) const;

  /// The job's own progress over `total` units (starts, members): while it
  /// lives, the inner steps' Report lines are not shown, and Advance (from
  /// any thread) reports the units done with the time left estimated from
  /// the units done so far. Nested ones: the outermost is shown.
  class Progress {
   public:
    Progress(const RunControl* control, std::string what, double total, const char* unit);
    ~Progress();
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;
    void Advance(double units = 1.0);

   private:
    const RunControl* control_;
    std::string what_;
    double total_;
    const char* unit_;
    bool outermost_ = false;
    Clock::time_point start_;
    std::mutex mutex_;
    double done_ = 0.0;
  };
  void set_distribution(const JobDistribution& d) { distribution_ = d; }
  const JobDistribution& distribution() const { return distribution_; }

 private:
  ClockSource now_;
  Clock::time_point start_;
  double time_limit_s_ = 0.0;
  ProgressSink sink_;
  double quiet_s_ = 2.0;
  mutable std::mutex report_mutex_;  ///< Report is called from several threads
  mutable Clock::time_point last_report_;
  mutable int progress_depth_ = 0;  ///< active Progress objects (under report_mutex_)
  void Line(const std::string& what, double done, double total, const char* unit, Clock::time_point phase_start) const;
  JobDistribution distribution_;
};

/// Thrown inside a computation when RunControl::TimeUp(); the job turns it
/// into its termination `time_limit` (never seen by a user as an error).
struct TimeLimitReached {};

}  // namespace antenna

#endif  // ANTENNA_CORE_RUN_CONTROL_H_

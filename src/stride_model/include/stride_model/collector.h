#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "stride_model/stride_source.h"

namespace stride_model {

/// Destination of one run's strides. Nothing counts as recorded before commit() succeeds,
/// so an interrupted run leaves what was committed before intact.
class RunWriter {
 public:
  virtual ~RunWriter() = default;
  virtual Status write(const StrideRecord& sample) = 0;
  /// Makes the run durable and visible to RunStore::hasRun().
  virtual Status commit() = 0;
};

/// Where runs are recorded (e.g. one bag per run). Must allow concurrent openRun() of
/// different runs from several threads.
class RunStore {
 public:
  virtual ~RunStore() = default;
  /// True when @p run was committed by an earlier, possibly interrupted, collection.
  virtual bool hasRun(const RunSpec& run) const = 0;
  virtual Status openRun(const RunSpec& run, const std::string& source, std::unique_ptr<RunWriter>* writer) = 0;
};

/// Reported after each finished run (from the worker that finished it, under a lock).
struct CollectProgress {
  int runs_done = 0;     //!< recorded now or found recorded already
  int runs_skipped = 0;  //!< of runs_done: already recorded by an earlier collection
  int runs_total = 0;
  std::size_t strides = 0;  //!< recorded in this collection so far
  double elapsed_s = 0.0;   //!< wall time
  std::string last_run;     //!< RunSpec::describe() of the run just finished
  std::string last_error;   //!< why it failed (keep_going only), empty when it was recorded
  int runs_failed = 0;      //!< of runs_done: failed and not recorded (keep_going only)
};

struct CollectResult {
  int runs_recorded = 0;
  int runs_skipped = 0;
  std::size_t strides = 0;
  std::string source;  //!< StrideSource::source() of the workers
  double wall_time_s = 0.0;
  std::vector<std::string> failures;  //!< "run N ...: reason" of every failed run (keep_going)
};

/// Runs @p plan on @p jobs worker threads (each with its own source from @p factory), writing
/// each run through @p store and skipping runs it already holds. A failed run (e.g. the robot
/// fell) is not recorded. Without @p keep_going the first failure stops the dispatch of further
/// runs (runs in flight finish); with it every run is tried and the failures are listed in
/// @p result. Returns the first failure, if any.
Status collectRuns(const std::vector<RunSpec>& plan, const StrideSourceFactory& factory, RunStore* store, int jobs,
                   bool keep_going, const std::function<void(const CollectProgress&)>& on_progress,
                   CollectResult* result);

}  // namespace stride_model

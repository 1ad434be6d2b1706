#include "stride_model/collector.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

namespace stride_model {

Status collectRuns(const std::vector<RunSpec>& plan, const StrideSourceFactory& factory, RunStore* store, int jobs,
                   bool keep_going, const std::function<void(const CollectProgress&)>& on_progress,
                   CollectResult* result) {
  if (jobs < 1) return Status::failure("--jobs must be at least 1, got " + std::to_string(jobs));
  const auto start = std::chrono::steady_clock::now();
  const int workers = std::max(1, std::min<int>(jobs, static_cast<int>(plan.size())));
  std::vector<std::unique_ptr<StrideSource>> sources(static_cast<std::size_t>(workers));
  for (auto& source : sources) {
    const Status s = factory(&source);
    if (!s.ok()) return s;
  }
  const std::string source_name = sources.front()->source();

  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex mutex;  // guards everything below
  Status first_error;
  std::vector<std::string> failures;
  CollectProgress progress;
  progress.runs_total = static_cast<int>(plan.size());

  auto finish = [&](const RunSpec& run, std::size_t strides, bool skipped, const std::string& error) {
    std::lock_guard<std::mutex> lock(mutex);
    ++progress.runs_done;
    if (skipped) ++progress.runs_skipped;
    if (!error.empty()) ++progress.runs_failed;
    progress.strides += strides;
    progress.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    progress.last_run = run.describe();
    progress.last_error = error;
    if (on_progress) on_progress(progress);
  };
  // Returns true when the workers should go on.
  auto fail = [&](const RunSpec& run, const Status& s) {
    const std::string message = run.describe() + ": " + s.error;
    {
      std::lock_guard<std::mutex> lock(mutex);
      failures.push_back(message);
      if (first_error.ok()) first_error = Status::failure(message);
    }
    if (!keep_going) {
      failed = true;
      return false;
    }
    finish(run, 0, false, s.error);
    return true;
  };

  auto work = [&](StrideSource* source) {
    while (!failed) {
      const std::size_t i = next++;
      if (i >= plan.size()) return;
      const RunSpec& run = plan[i];
      if (store->hasRun(run)) {
        finish(run, 0, true, "");
        continue;
      }
      std::unique_ptr<RunWriter> writer;
      Status s = store->openRun(run, source_name, &writer);
      std::size_t strides = 0;
      if (s.ok()) {
        s = source->run(run, [&](const StrideRecord& sample) {
          ++strides;
          return writer->write(sample);
        });
      }
      if (s.ok()) s = writer->commit();
      writer.reset();  // an uncommitted run is dropped here
      if (!s.ok()) {
        if (!fail(run, s)) return;
        continue;
      }
      finish(run, strides, false, "");
    }
  };

  std::vector<std::thread> threads;
  for (int w = 1; w < workers; ++w) threads.emplace_back(work, sources[static_cast<std::size_t>(w)].get());
  work(sources.front().get());
  for (auto& t : threads) t.join();

  if (result) {
    result->runs_recorded = progress.runs_done - progress.runs_skipped - progress.runs_failed;
    result->runs_skipped = progress.runs_skipped;
    result->strides = progress.strides;
    result->source = source_name;
    result->wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::sort(failures.begin(), failures.end());
    result->failures = failures;
  }
  return first_error;
}

}  // namespace stride_model

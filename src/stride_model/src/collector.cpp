#include "stride_model/collector.h"

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

namespace stride_model {

Status collectRuns(const std::vector<RunSpec>& plan, const StrideSourceFactory& factory, RunStore* store,
                   int jobs, const std::function<void(const CollectProgress&)>& on_progress,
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
  CollectProgress progress;
  progress.runs_total = static_cast<int>(plan.size());

  auto finish = [&](const RunSpec& run, std::size_t strides, bool skipped) {
    std::lock_guard<std::mutex> lock(mutex);
    ++progress.runs_done;
    if (skipped) ++progress.runs_skipped;
    progress.strides += strides;
    progress.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    progress.last_run = run.describe();
    if (on_progress) on_progress(progress);
  };
  auto fail = [&](const RunSpec& run, const Status& s) {
    std::lock_guard<std::mutex> lock(mutex);
    if (!failed.exchange(true)) first_error = Status::failure(run.describe() + ": " + s.error);
  };

  auto work = [&](StrideSource* source) {
    while (!failed) {
      const std::size_t i = next++;
      if (i >= plan.size()) return;
      const RunSpec& run = plan[i];
      if (store->hasRun(run)) {
        finish(run, 0, true);
        continue;
      }
      std::unique_ptr<RunWriter> writer;
      Status s = store->openRun(run, source_name, &writer);
      std::size_t strides = 0;
      if (s.ok()) {
        s = source->run(run, [&](const StrideSample& sample) {
          ++strides;
          return writer->write(sample);
        });
      }
      if (s.ok()) s = writer->commit();
      if (!s.ok()) {
        fail(run, s);
        return;
      }
      finish(run, strides, false);
    }
  };

  std::vector<std::thread> threads;
  for (int w = 1; w < workers; ++w) threads.emplace_back(work, sources[static_cast<std::size_t>(w)].get());
  work(sources.front().get());
  for (auto& t : threads) t.join();

  if (result) {
    result->runs_recorded = progress.runs_done - progress.runs_skipped;
    result->runs_skipped = progress.runs_skipped;
    result->strides = progress.strides;
    result->source = source_name;
    result->wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return failed ? first_error : Status::success();
}

}  // namespace stride_model

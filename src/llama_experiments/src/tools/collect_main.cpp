// collect --out FILE.bag [--jobs N] [--source sim|synthetic] [--config FILE] [--parts-dir DIR]
//         [--keep-parts] [--json]
#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <thread>

#include "llama_experiments/sim_stride_source.h"
#include "stride_model/cli.h"
#include "stride_model/collector.h"
#include "stride_model/ros/stride_bag.h"
#include "stride_model/synthetic_source.h"

namespace stride_model {
namespace {

constexpr const char* kTool = "collect";

/// The command line.
struct Options {
  std::string out_file, config_file, parts_dir, source_name = "sim";
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool keep_parts = false, as_json = false, allow_failed = false;
};

/// What a collection produced: the per-run bags to merge.
struct Result {
  CollectResult collect;
  std::vector<std::string> parts;  //!< the recorded runs' bags, in plan order
  std::size_t runs_planned = 0;
};

/// Parses the command line; a non-negative @p exit_code means exit with it (help, or bad usage).
Options parse(int argc, char** argv, int* exit_code) {
  CLI::App app{"Collects strides over the Section III-A sweep plus command-changing runs into a rosbag.", kTool};
  Options o;
  app.add_option("--out", o.out_file, "bag to write (llama_msgs/StrideReport on /llama/stride)")->required();
  app.add_option("--jobs", o.jobs, "parallel runs (default: number of cores)");
  app.add_option("--source", o.source_name,
                 "sim: headless simulator with the trot controller; synthetic: the provisional analytic relation")
      ->check(CLI::IsMember({"sim", "synthetic"}));
  app.add_option("--config", o.config_file, "run plan parameters (YAML, default: the installed config/collect.yaml)");
  app.add_option("--parts-dir", o.parts_dir,
                 "one bag per finished run goes here (default: OUT.parts); "
                 "an interrupted collection resumes from it");
  app.add_flag("--keep-parts", o.keep_parts, "keep the per-run bags after merging");
  app.add_flag("--allow-failed-runs", o.allow_failed,
               "merge the recorded runs even if some failed (e.g. the robot fell); default: exit 1");
  app.add_flag("--json", o.as_json, "print a JSON summary on stdout");
  *exit_code = cli::parse(app, argc, argv);
  if (*exit_code >= 0) return o;
  if (o.config_file.empty()) o.config_file = std::string(LLAMA_EXPERIMENTS_SHARE_DIR) + "/config/collect.yaml";
  if (o.parts_dir.empty()) o.parts_dir = o.out_file + ".parts";
  if (o.jobs < 1) *exit_code = cli::fail(kTool, "--jobs must be at least 1");
  return o;
}

/// Records every planned run not yet in --parts-dir, one progress line per run on stderr; the error is what to report.
Status run(const Options& o, Result* out) {
  CollectParams params;
  Status s = loadCollectParams(o.config_file, &params);
  if (!s.ok()) return s;

  StrideSourceFactory factory;
  if (o.source_name == "sim") {
    factory = llama_experiments::makeSimulatorStrideSource;
  } else {
    factory = [](std::unique_ptr<StrideSource>* out) {
      *out = std::make_unique<SyntheticStrideSource>();
      return Status::success();
    };
  }
  std::unique_ptr<StrideSource> probe;  // fail before touching the disk when the source is unavailable
  s = factory(&probe);
  if (!s.ok()) return s;

  const std::vector<RunSpec> plan = makeRunPlan(params);
  int planned = 0;
  for (const RunSpec& r : plan) planned += r.totalStrides();
  std::fprintf(stderr, "collect: %zu runs, %d strides planned (source %s, %d jobs)\n", plan.size(), planned,
               probe->source().c_str(), o.jobs);
  if (::mkdir(o.parts_dir.c_str(), 0755) != 0 && errno != EEXIST)
    return Status::failure("cannot create " + o.parts_dir);

  BagRunStore store(o.parts_dir);
  CollectResult& result = out->collect;
  // Every run is tried, so that one collection shows all the runs that fail.
  s = collectRuns(
      plan, factory, &store, o.jobs, true,
      [](const CollectProgress& p) {
        const double eta = p.runs_done > p.runs_skipped
                               ? p.elapsed_s / (p.runs_done - p.runs_skipped) * (p.runs_total - p.runs_done)
                               : 0.0;
        std::fprintf(stderr, "collect: [%3d/%3d] %s%s%s; %zu strides, %.1f s elapsed, ETA %.0f s\n", p.runs_done,
                     p.runs_total, p.last_run.c_str(), p.last_error.empty() ? "" : " FAILED: ", p.last_error.c_str(),
                     p.strides, p.elapsed_s, eta);
      },
      &result);
  if (!s.ok() && result.failures.empty()) return s;
  if (!result.failures.empty() && !o.allow_failed)
    return Status::failure(std::to_string(result.failures.size()) + " of " + std::to_string(plan.size()) +
                           " runs failed (first: " + result.failures.front() + "); recorded runs are kept in " +
                           o.parts_dir + ": run again to retry the failed ones, or add --allow-failed-runs");

  for (const RunSpec& r : plan)
    if (store.hasRun(r)) out->parts.push_back(store.runFile(r));
  out->runs_planned = plan.size();
  return Status::success();
}

/// Merges the parts into --out, removes them unless --keep-parts and prints the summary; returns the exit code.
int write(const Options& o, const Result& r) {
  const CollectResult& result = r.collect;
  std::size_t strides = 0;
  const Status s = mergeStrideBags(r.parts, o.out_file, result.source, &strides);
  if (!s.ok()) return cli::fail(kTool, s.error);
  if (!o.keep_parts) {
    for (const std::string& p : r.parts) std::remove(p.c_str());
    ::rmdir(o.parts_dir.c_str());
  }
  std::fprintf(stderr,
               "collect: wrote %s: %zu strides from %zu runs (%d recorded now, %d resumed, %zu failed) in %.1f s\n",
               o.out_file.c_str(), strides, r.parts.size(), result.runs_recorded, result.runs_skipped,
               result.failures.size(), result.wall_time_s);
  if (o.as_json) {
    cli::printJson({{"out", o.out_file},
                    {"source", result.source},
                    {"runs", r.parts.size()},
                    {"runs_planned", r.runs_planned},
                    {"runs_failed", result.failures},
                    {"runs_recorded", result.runs_recorded},
                    {"runs_resumed", result.runs_skipped},
                    {"strides", strides},
                    {"wall_time_s", result.wall_time_s}});
  }
  return 0;
}

}  // namespace
}  // namespace stride_model

int main(int argc, char** argv) {
  using namespace stride_model;
  int exit_code;
  const Options options = parse(argc, argv, &exit_code);
  if (exit_code >= 0) return exit_code;
  Result result;
  const Status s = run(options, &result);
  if (!s.ok()) return cli::fail(kTool, s.error);
  return write(options, result);
}

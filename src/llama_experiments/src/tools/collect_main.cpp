// collect --out FILE.bag [--jobs N] [--source sim|synthetic] [--config FILE] [--parts-dir DIR]
//         [--keep-parts] [--json]
#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <thread>

#include "stride_model/cli.h"
#include "stride_model/collector.h"
#include "stride_model/ros/stride_bag.h"
#include "llama_experiments/sim_stride_source.h"
#include "stride_model/synthetic_source.h"

namespace stride_model {
namespace {

constexpr const char* kTool = "collect";

int run(int argc, char** argv) {
  CLI::App app{"Collects strides over the Section III-A sweep plus command-changing runs into a rosbag.", kTool};
  std::string out_file, config_file, parts_dir, source_name = "sim";
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool keep_parts = false, as_json = false, allow_failed = false;
  app.add_option("--out", out_file, "bag to write (llama_msgs/StrideReport on /llama/stride)")->required();
  app.add_option("--jobs", jobs, "parallel runs (default: number of cores)");
  app.add_option("--source", source_name,
                 "sim: headless simulator with the trot controller; synthetic: the provisional analytic relation")
      ->check(CLI::IsMember({"sim", "synthetic"}));
  app.add_option("--config", config_file, "run plan parameters (YAML, default: the installed config/collect.yaml)");
  app.add_option("--parts-dir", parts_dir, "one bag per finished run goes here (default: OUT.parts); "
                                           "an interrupted collection resumes from it");
  app.add_flag("--keep-parts", keep_parts, "keep the per-run bags after merging");
  app.add_flag("--allow-failed-runs", allow_failed,
               "merge the recorded runs even if some failed (e.g. the robot fell); default: exit 1");
  app.add_flag("--json", as_json, "print a JSON summary on stdout");
  const int code = cli::parse(app, argc, argv);
  if (code >= 0) return code;
  if (jobs < 1) return cli::fail(kTool, "--jobs must be at least 1");

  CollectParams params;
  if (config_file.empty()) config_file = std::string(LLAMA_EXPERIMENTS_SHARE_DIR) + "/config/collect.yaml";
  Status s = loadCollectParams(config_file, &params);
  if (!s.ok()) return cli::fail(kTool, s.error);

  StrideSourceFactory factory;
  if (source_name == "sim") {
    factory = llama_experiments::makeSimulatorStrideSource;
  } else {
    factory = [](std::unique_ptr<StrideSource>* out) {
      *out = std::make_unique<SyntheticStrideSource>();
      return Status::success();
    };
  }
  std::unique_ptr<StrideSource> probe;  // fail before touching the disk when the source is unavailable
  s = factory(&probe);
  if (!s.ok()) return cli::fail(kTool, s.error);

  const std::vector<RunSpec> plan = makeRunPlan(params);
  int planned = 0;
  for (const RunSpec& r : plan) planned += r.totalStrides();
  std::fprintf(stderr, "collect: %zu runs, %d strides planned (source %s, %d jobs)\n", plan.size(), planned,
               probe->source().c_str(), jobs);
  if (parts_dir.empty()) parts_dir = out_file + ".parts";
  if (::mkdir(parts_dir.c_str(), 0755) != 0 && errno != EEXIST)
    return cli::fail(kTool, "cannot create " + parts_dir);

  BagRunStore store(parts_dir);
  CollectResult result;
  // Every run is tried, so that one collection shows all the runs that fail.
  s = collectRuns(plan, factory, &store, jobs, true,
                  [](const CollectProgress& p) {
                    const double eta = p.runs_done > p.runs_skipped
                                           ? p.elapsed_s / (p.runs_done - p.runs_skipped) * (p.runs_total - p.runs_done)
                                           : 0.0;
                    std::fprintf(stderr, "collect: [%3d/%3d] %s%s%s; %zu strides, %.1f s elapsed, ETA %.0f s\n",
                                 p.runs_done, p.runs_total, p.last_run.c_str(), p.last_error.empty() ? "" : " FAILED: ",
                                 p.last_error.c_str(), p.strides, p.elapsed_s, eta);
                  },
                  &result);
  if (!s.ok() && result.failures.empty()) return cli::fail(kTool, s.error);
  if (!result.failures.empty() && !allow_failed)
    return cli::fail(kTool, std::to_string(result.failures.size()) + " of " + std::to_string(plan.size()) +
                                " runs failed (first: " + result.failures.front() + "); recorded runs are kept in " +
                                parts_dir + ": run again to retry the failed ones, or add --allow-failed-runs");

  std::vector<std::string> parts;
  for (const RunSpec& r : plan)
    if (store.hasRun(r)) parts.push_back(store.runFile(r));
  std::size_t strides = 0;
  s = mergeStrideBags(parts, out_file, result.source, &strides);
  if (!s.ok()) return cli::fail(kTool, s.error);
  if (!keep_parts) {
    for (const std::string& p : parts) std::remove(p.c_str());
    ::rmdir(parts_dir.c_str());
  }
  std::fprintf(stderr, "collect: wrote %s: %zu strides from %zu runs (%d recorded now, %d resumed, %zu failed) in %.1f s\n",
               out_file.c_str(), strides, parts.size(), result.runs_recorded, result.runs_skipped,
               result.failures.size(), result.wall_time_s);
  if (as_json) {
    cli::printJson({{"out", out_file},
                    {"source", result.source},
                    {"runs", parts.size()},
                    {"runs_planned", plan.size()},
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

int main(int argc, char** argv) { return stride_model::run(argc, argv); }

// train --bag FILE... --out MODEL [--seed S] [--config FILE] [--plot-dir DIR] [--json]
#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>

#include "stride_model/cli.h"
#include "stride_model/json_io.h"
#include "stride_model/ros/stride_bag.h"
#include "stride_model/training.h"

namespace stride_model {
namespace {

constexpr const char* kTool = "train";

void printR2Table(const TrainingReport& r) {
  std::fprintf(stderr, "train: R^2        omega      vx       vy       power    overall\n");
  const std::pair<const char*, const R2Scores*> rows[] = {
      {"train", &r.r2_train}, {"validation", &r.r2_validation}, {"test", &r.r2_test}};
  for (const auto& [name, s] : rows)
    std::fprintf(stderr, "train: %-10s %8.5f %8.5f %8.5f %8.5f %8.5f\n", name, s->per_output[0], s->per_output[1],
                 s->per_output[2], s->per_output[3], s->overall);
}

/// Provenance of the data: the labels the bags carry ("unlabelled-recording" for bags without one,
/// e.g. from `rosbag record`), unique, joined by '+'.
std::string dataSource(const std::vector<std::vector<std::string>>& per_bag) {
  std::set<std::string> labels;
  for (const auto& sources : per_bag) {
    if (sources.empty()) labels.insert("unlabelled-recording");
    labels.insert(sources.begin(), sources.end());
  }
  std::string joined;
  for (const std::string& l : labels) joined += (joined.empty() ? "" : "+") + l;
  return joined;
}

std::string baseName(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

/// CSVs for the plot script: the training curve (Fig. 7) and data vs model (Fig. 5).
Status writePlotData(const std::string& dir, const TrainingData& data, const TrainingReport& report,
                     const StrideModel& model) {
  {
    std::ofstream os(dir + "/training_curve.csv");
    if (!os) return Status::failure("cannot write " + dir + "/training_curve.csv");
    os << "epoch,mu,train_mse,validation_mse,test_mse\n";
    os.precision(10);
    for (const EpochRecord& e : report.lm.history)
      os << e.epoch << ',' << e.mu << ',' << e.train_mse << ',' << e.validation_mse << ',' << e.test_mse << '\n';
    os << "# best_epoch=" << report.lm.best_epoch << "\n";
  }
  {
    std::ofstream os(dir + "/samples.csv");
    if (!os) return Status::failure("cannot write " + dir + "/samples.csv");
    os << "split,f,dy,omega,vx,vy,power,omega_model,vx_model,vy_model,power_model\n";
    os.precision(10);
    Eigen::Matrix4Xd predicted;
    model.predictBatch(data.inputs, &predicted);
    const std::pair<const char*, const std::vector<std::size_t>*> splits[] = {
        {"train", &report.split.train}, {"validation", &report.split.validation}, {"test", &report.split.test}};
    for (const auto& [name, idx] : splits) {
      for (std::size_t i : *idx) {
        const auto c = static_cast<Eigen::Index>(i);
        os << name << ',' << data.inputs(0, c) << ',' << data.inputs(1, c);
        for (int k = 0; k < 4; ++k) os << ',' << data.targets(k, c);
        for (int k = 0; k < 4; ++k) os << ',' << predicted(k, c);
        os << '\n';
      }
    }
  }
  {
    std::ofstream os(dir + "/model_grid.csv");
    if (!os) return Status::failure("cannot write " + dir + "/model_grid.csv");
    os << "f,dy,omega,vx,vy,power\n";
    os.precision(10);
    const ControlDomain& d = model.domain();
    for (double f : {2.5, 3.0, 3.5, 4.0, 4.5, 4.74}) {
      if (f < d.f_min || f > d.f_max) continue;
      constexpr int kSteps = 49;
      for (int i = 0; i < kSteps; ++i) {
        const double dy = d.dy_min + (d.dy_max - d.dy_min) * i / (kSteps - 1);
        const Prediction p = model.predict(f, std::min(dy, d.dy_max));
        os << f << ',' << dy << ',' << p.omega << ',' << p.vx << ',' << p.vy << ',' << p.power << '\n';
      }
    }
  }
  return Status::success();
}

/// The command line.
struct Options {
  std::vector<std::string> bags;
  std::string out_file, config_file, plot_dir, gait;
  std::uint64_t seed = 0;
  bool has_seed = false;    //!< --seed given: it replaces the config's
  int settle_strides = -1;  //!< >= 0: replaces the config's
  bool as_json = false;
};

/// What a training produced.
struct Result {
  TrainingData data;
  SampleFilterReport filter;
  TrainingReport report;
  StrideModel model;
};

/// Parses the command line; a non-negative @p exit_code means exit with it (help, or bad usage).
Options parse(int argc, char** argv, int* exit_code) {
  CLI::App app{"Trains the stride model (2-20-20-4 MLP, Levenberg-Marquardt) on strides from rosbags.", kTool};
  Options o;
  app.add_option("--bag", o.bags, "bags with llama_msgs/StrideReport messages")->required();
  app.add_option("--out", o.out_file, "model file to write (JSON)")->required();
  auto* seed_opt = app.add_option("--seed", o.seed, "split and weight-initialisation seed (default: config)");
  app.add_option("--config", o.config_file, "training parameters (YAML, default: the installed config/train.yaml)");
  app.add_option("--gait", o.gait, "gait to train for: trot, turn or sidestep (default: the config's gait)");
  app.add_option("--settle-strides", o.settle_strides,
                 "strides after a change left out (default: the config's; a switch of gait settles over about 5)");
  app.add_option("--plot-dir", o.plot_dir, "write CSVs and PNG plots (Fig. 5, Fig. 7) into this directory");
  app.add_flag("--json", o.as_json, "print a JSON report on stdout");
  *exit_code = cli::parse(app, argc, argv);
  o.has_seed = seed_opt->count() > 0;
  if (o.config_file.empty()) o.config_file = std::string(STRIDE_MODEL_SHARE_DIR) + "/config/train.yaml";
  return o;
}

/// Reads the bags, selects the strides and trains (progress on stderr); the error is what to report.
Status run(const Options& o, Result* out) {
  TrainingParams params;
  Status s = loadTrainingParams(o.config_file, &params);
  if (!s.ok()) return s;
  if (o.has_seed) params.seed = o.seed;
  if (o.settle_strides >= 0) params.settle_strides = o.settle_strides;
  if (!o.gait.empty() && !llama_world::parseGait(o.gait, &params.gait))
    return Status::failure("--gait " + o.gait + " is not one of trot, turn, sidestep");
  s = params.validate();
  if (!s.ok()) return s;

  StrideBagContents contents;
  std::vector<std::vector<std::string>> sources;
  std::vector<std::string> names;
  for (const std::string& bag : o.bags) {
    StrideBagContents one;
    s = readStrideBag(bag, &one);
    if (!s.ok()) return s;
    std::fprintf(stderr, "train: %s: %zu strides\n", bag.c_str(), one.samples.size());
    contents.samples.insert(contents.samples.end(), one.samples.begin(), one.samples.end());
    sources.push_back(one.sources);
    names.push_back(baseName(bag));
  }
  SampleFilterReport& filter = out->filter;
  out->data = selectTrainingData(contents.samples, params.domain(), params.settle_strides, &filter);
  std::fprintf(stderr,
               "train: %zu %s strides used, excluded %zu of other gaits, %zu start-up, %zu settling (fewer than %d "
               "strides since a change), %zu non-finite, %zu out of domain\n",
               filter.kept, llama_world::gaitName(params.gait), filter.other_gait, filter.startup, filter.settling,
               params.settle_strides, filter.non_finite, filter.out_of_domain);
  const std::string source = dataSource(sources);

  return trainStrideModel(
      out->data, params, source, names,
      [](const EpochRecord& e) {
        std::fprintf(stderr, "train: epoch %4d  mu %8.1e  mse train %.6g  validation %.6g  test %.6g\n", e.epoch, e.mu,
                     e.train_mse, e.validation_mse, e.test_mse);
      },
      &out->model, &out->report);
}

/// Prints the fit on stderr, writes the model and the plots, prints the JSON report; returns the exit code.
int write(const Options& o, const Result& r) {
  const TrainingReport& report = r.report;
  const StrideModel& model = r.model;
  std::fprintf(stderr, "train: stopped after %d epochs (%s); kept epoch %d\n", report.lm.epochs,
               report.lm.stop_reason.c_str(), report.lm.best_epoch);
  printR2Table(report);
  Status s = model.save(o.out_file);
  if (!s.ok()) return cli::fail(kTool, s.error);
  std::fprintf(stderr, "train: wrote %s\n", o.out_file.c_str());

  if (!o.plot_dir.empty()) {
    if (::mkdir(o.plot_dir.c_str(), 0755) != 0 && errno != EEXIST)
      return cli::fail(kTool, "cannot create plot directory " + o.plot_dir);
    s = writePlotData(o.plot_dir, r.data, report, model);
    if (!s.ok()) return cli::fail(kTool, s.error);
    const std::string cmd = std::string("/usr/bin/python3 '") + STRIDE_MODEL_PLOT_SCRIPT + "' '" + o.plot_dir + "'";
    if (std::system(cmd.c_str()) != 0) return cli::fail(kTool, "plot script failed: " + cmd);
  }

  if (o.as_json) {
    const ModelMetadata& md = model.metadata();
    const SampleFilterReport& filter = r.filter;
    cli::printJson(
        {{"model", o.out_file},
         {"gait", llama_world::gaitName(model.domain().gait)},
         {"source", md.source},
         {"samples", md.samples},
         {"excluded",
          {{"other_gait", filter.other_gait},
           {"startup", filter.startup},
           {"settling", filter.settling},
           {"non_finite", filter.non_finite},
           {"out_of_domain", filter.out_of_domain}}},
         {"split_samples",
          {{"train", md.train_samples}, {"validation", md.validation_samples}, {"test", md.test_samples}}},
         {"epochs", md.epochs},
         {"best_epoch", md.best_epoch},
         {"stop_reason", md.stop_reason},
         {"validation_mse", report.validation_mse},
         {"r2_validation", md.r2_validation},
         {"r2",
          {{"train", r2ToJson(md.r2_train)}, {"validation", r2ToJson(md.r2_val)}, {"test", r2ToJson(md.r2_test)}}},
         {"dataset_hash", md.dataset_hash},
         {"seed", md.seed}});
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

// gait_optimize: Nelder-Mead (NLopt LN_NELDERMEAD) over the 11 Table II
// parameters within the gait file's bounds, cost Eq. 5 of the paper evaluated by
// a headless straight run (gaitCost()), one progress line per evaluation on
// stderr, the best parameters written as a gait file (config/gait.yaml format).
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <nlopt.hpp>
#include <sstream>

#include "gait_tools.h"
#include "llama_controller/gait_params.h"

namespace fs = std::filesystem;
using llama_controller::GaitParams;
using llama_controller::gaitParamTable;
using llama_controller::kNumGaitParams;
using llama_experiments::Status;
using llama_experiments::tools::fail;

namespace {

struct Evaluation {
  double cost = 0.0;
  llama_experiments::GaitMetrics metrics;
  GaitParams params;
  std::string error;  //!< why the parameters could not run (cost 10)
};

/// The optimiser's state: the gait file's bounds, the 11 optimised entries, the best so far.
class GaitObjective {
 public:
  GaitObjective(const llama_experiments::GaitExperiment& base, const GaitParams& start,
                const llama_controller::GaitBounds& bounds)
      : base_(base), start_(start), bounds_(bounds) {
    for (int i = 0; i < kNumGaitParams; ++i) {
      if (gaitParamTable()[i].optimised) index_.push_back(i);
    }
    temp_file_ = (fs::temp_directory_path() / ("gait_optimize_" + std::to_string(::getpid()) + ".yaml")).string();
  }
  ~GaitObjective() { std::remove(temp_file_.c_str()); }

  size_t dimension() const { return index_.size(); }
  /// Parameters -> unit box (each bound mapped to [0, 1]; a zero-width bound to 0).
  std::vector<double> toUnit(const GaitParams& p) const {
    std::vector<double> x;
    for (int i : index_) {
      const auto& b = bounds_[i];
      x.push_back(b.max > b.min ? (p.*gaitParamTable()[i].member - b.min) / (b.max - b.min) : 0.0);
    }
    return x;
  }
  GaitParams fromUnit(const std::vector<double>& x) const {
    GaitParams p = start_;
    for (size_t k = 0; k < index_.size(); ++k) {
      const auto& b = bounds_[index_[k]];
      p.*gaitParamTable()[index_[k]].member = b.min + std::clamp(x[k], 0.0, 1.0) * (b.max - b.min);
    }
    return p;
  }

  Evaluation evaluate(const std::vector<double>& x) {
    Evaluation ev;
    ev.params = fromUnit(x);
    ev.cost = 10.0;  // worse than any run, fallen ones included (gaitCost() <= 10)
    llama_experiments::GaitExperiment e = base_;
    e.controller.gait_file = temp_file_;
    Status s = llama_controller::saveGaitParams(temp_file_, ev.params, bounds_, "gait_optimize candidate");
    llama_experiments::GaitRunResult r;
    if (s.ok()) s = llama_experiments::runGaitExperiment(e, &r);
    if (!s.ok()) {
      ev.error = s.error;
    } else {
      ev.metrics = r.metrics;
      ev.cost = llama_experiments::gaitCost(r.metrics, e.duration);
    }
    ++evaluations_;
    if (evaluations_ == 1) first_ = ev;
    if (evaluations_ == 1 || ev.cost < best_.cost) best_ = ev;
    report(ev);
    return ev;
  }

  int evaluations() const { return evaluations_; }
  const Evaluation& best() const { return best_; }
  const Evaluation& first() const { return first_; }
  const std::vector<int>& index() const { return index_; }
  const llama_controller::GaitBounds& bounds() const { return bounds_; }

 private:
  void report(const Evaluation& ev) const {
    std::ostringstream line;
    line.setf(std::ios::fixed);
    line.precision(4);
    line << "gait_optimize: iter " << evaluations_ << " cost " << ev.cost << " best " << best_.cost;
    if (ev.error.empty()) {
      line.precision(3);
      line << " | V " << ev.metrics.forward_speed << " m/s yaw " << ev.metrics.max_yaw_deviation << " rad P "
           << ev.metrics.power << " W" << (ev.metrics.fell ? " FELL" : "");
    } else {
      line << " | rejected: " << ev.error;
    }
    line.precision(4);
    line << " |";
    for (int i : index_) line << " " << gaitParamTable()[i].key << "=" << ev.params.*gaitParamTable()[i].member;
    std::cerr << line.str() << std::endl;
  }

  llama_experiments::GaitExperiment base_;
  GaitParams start_;
  llama_controller::GaitBounds bounds_;
  std::vector<int> index_;
  std::string temp_file_;
  int evaluations_ = 0;
  Evaluation best_, first_;
};

double objective(const std::vector<double>& x, std::vector<double>& /*grad*/, void* data) {
  return static_cast<GaitObjective*>(data)->evaluate(x).cost;
}

nlohmann::json evaluationJson(const Evaluation& ev, const std::vector<int>& index) {
  nlohmann::json params;
  for (int i : index) params[gaitParamTable()[i].key] = ev.params.*gaitParamTable()[i].member;
  return {{"cost", ev.cost},
          {"forward_speed_mps", ev.metrics.forward_speed},
          {"max_yaw_deviation_rad", ev.metrics.max_yaw_deviation},
          {"power_W", ev.metrics.power},
          {"fell", ev.metrics.fell},
          {"error", ev.error},
          {"params", params}};
}

/// The command line.
struct Options {
  llama_experiments::tools::CommonOptions common;
  std::string out_file;
  int max_evals = 200;
  double max_time = 1200.0, initial_step = 0.1, xtol = 1e-3;
  bool json = false;
};

/// What an optimisation produced.
struct Result {
  std::string start_file;  //!< the gait file it started from
  llama_controller::GaitBounds bounds;
  std::vector<int> index;  //!< the optimised entries of gaitParamTable()
  int evaluations = 0;
  Evaluation first, best;
  std::string stop;  //!< why it stopped
  double wall_time_s = 0.0;
};

/// Parses the command line; a non-negative @p exit_code means exit with it (help, or bad usage).
Options parse(int argc, char** argv, int* exit_code) {
  CLI::App app{"Nelder-Mead over the 11 Table II gait parameters, cost Eq. 5 by headless simulation."};
  Options o;
  o.common.add(&app, 10.0);
  app.add_option("--out", o.out_file, "write the best parameters here (gait.yaml format)")->required();
  app.add_option("--max-evals", o.max_evals, "evaluation budget")->capture_default_str();
  app.add_option("--max-time", o.max_time, "wall-clock budget [s]")->capture_default_str();
  app.add_option("--initial-step", o.initial_step, "initial simplex size as a fraction of each bound")
      ->capture_default_str();
  app.add_option("--xtol", o.xtol, "stop when the simplex moves less than this (fraction of each bound)")
      ->capture_default_str();
  app.add_flag("--json", o.json, "print the result as JSON");
  *exit_code = llama_experiments::tools::parse(&app, argc, argv, "gait_optimize");
  if (*exit_code < 0 &&
      (o.max_evals < 1 || !(o.max_time > 0.0) || !(o.initial_step > 0.0 && o.initial_step <= 1.0) || !(o.xtol > 0.0))) {
    *exit_code =
        fail("gait_optimize", "--max-evals >= 1, --max-time > 0, 0 < --initial-step <= 1 and --xtol > 0 are required");
  }
  return o;
}

/// Loads the start gait and runs NLopt, one progress line per evaluation on stderr; the error is what to report.
Status run(const Options& o, Result* out) {
  llama_experiments::GaitExperiment base;
  Status s = o.common.experiment(&base);
  if (!s.ok()) return s;
  GaitParams start;
  s = llama_controller::loadGaitParams(base.controller.gait_file, &start, &out->bounds);
  if (!s.ok()) return s;
  out->start_file = base.controller.gait_file;

  GaitObjective objective_state(base, start, out->bounds);
  const size_t n = objective_state.dimension();
  nlopt::opt opt(nlopt::LN_NELDERMEAD, static_cast<unsigned>(n));
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_min_objective(objective, &objective_state);
  opt.set_maxeval(o.max_evals);
  opt.set_maxtime(o.max_time);
  opt.set_xtol_abs(o.xtol);
  opt.set_initial_step(o.initial_step);
  std::vector<double> x = objective_state.toUnit(start);
  double value = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    const nlopt::result r = opt.optimize(x, value);
    switch (r) {
      case nlopt::MAXEVAL_REACHED:
        out->stop = "evaluation budget";
        break;
      case nlopt::MAXTIME_REACHED:
        out->stop = "time budget";
        break;
      case nlopt::XTOL_REACHED:
        out->stop = "simplex converged (xtol)";
        break;
      case nlopt::FTOL_REACHED:
        out->stop = "cost converged (ftol)";
        break;
      default:
        out->stop = "nlopt result " + std::to_string(static_cast<int>(r));
    }
  } catch (const std::exception& e) {
    // NLopt reports budgets as results; anything thrown is a real failure, but
    // the best point found so far is still worth writing.
    out->stop = std::string("nlopt stopped: ") + e.what();
  }
  out->wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out->index = objective_state.index();
  out->evaluations = objective_state.evaluations();
  out->first = objective_state.first();
  out->best = objective_state.best();
  return Status::success();
}

/// Writes the best gait to --out and prints the result; returns the exit code.
int write(const Options& o, const Result& r) {
  const Evaluation& best = r.best;
  std::ostringstream header;
  header << "Best gait found by gait_optimize (NLopt LN_NELDERMEAD, cost Eq. 5 by simulation).\n"
         << "Start: " << r.start_file << "; " << r.evaluations << " evaluations of " << o.common.duration
         << " s runs; stop: " << r.stop << ".\n"
         << "Cost " << best.cost << " (start " << r.first.cost << "), V " << best.metrics.forward_speed
         << " m/s, max yaw " << best.metrics.max_yaw_deviation << " rad, P " << best.metrics.power << " W.";
  const Status s = llama_controller::saveGaitParams(o.out_file, best.params, r.bounds, header.str());
  if (!s.ok()) return fail("gait_optimize", s.error);

  const nlohmann::json out = {{"evaluations", r.evaluations},
                              {"stop", r.stop},
                              {"wall_time_s", r.wall_time_s},
                              {"duration_s", o.common.duration},
                              {"start", evaluationJson(r.first, r.index)},
                              {"best", evaluationJson(best, r.index)},
                              {"out", o.out_file}};
  if (o.json) {
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << "evaluations: " << out["evaluations"] << "\nstop: " << r.stop << "\nstart cost: " << r.first.cost
              << "\nbest cost: " << best.cost << "\nbest V: " << best.metrics.forward_speed
              << " m/s\nwritten: " << o.out_file << "\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  int exit_code;
  const Options options = parse(argc, argv, &exit_code);
  if (exit_code >= 0) return exit_code;
  Result result;
  const Status s = run(options, &result);
  if (!s.ok()) return fail("gait_optimize", s.error);
  return write(options, result);
}

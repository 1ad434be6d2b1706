// gait_sweep: the range-of-motion grid of the paper (Fig. 4, Fig. 5) for any gait: one run per
// (f, value), 1 s standing, straight trot at f, then the gait at (f, value) (the trot: turning at
// (f, DY)); writes sweep.csv, trajectories.csv and summary.json into --out-dir and plots them with
// plot_gait_sweep.py (installed beside this executable).
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>

#include "gait_tools.h"

namespace fs = std::filesystem;
using llama_experiments::Status;
using llama_experiments::SweepPoint;
using llama_experiments::tools::fail;

namespace {

Status writeCsv(const fs::path& dir, const std::vector<SweepPoint>& points) {
  std::ofstream sweep(dir / "sweep.csv");
  sweep.precision(10);
  sweep << "gait,f,value,fell,fall_time_s,window_start_s,window_end_s,strides,forward_speed_mps,lateral_speed_mps,"
           "yaw_rate_radps,power_W,energy_J,cost_of_transport,lateral_drift_m,max_tilt_rad,max_displacement_m\n";
  std::ofstream traj(dir / "trajectories.csv");
  traj.precision(8);
  traj << "gait,f,value,t,x,y,yaw\n";
  for (const SweepPoint& p : points) {
    const llama_experiments::GaitMetrics& m = p.result.metrics;
    const bool down = m.fell || !m.window_reached;
    const std::string gait = llama_world::gaitName(p.command.gait);
    const double value = p.command.parameter();
    sweep << gait << "," << p.command.f << "," << value << "," << (down ? 1 : 0) << "," << m.fall_time << ","
          << m.window_start << "," << m.window_end << "," << m.strides << "," << m.forward_speed << ","
          << m.lateral_speed << "," << m.yaw_rate << "," << m.power << "," << m.energy << ","
          << (std::isfinite(m.cost_of_transport) ? std::to_string(m.cost_of_transport) : std::string("nan")) << ","
          << m.lateral_drift << "," << m.max_tilt << "," << m.max_displacement << "\n";
    for (const auto& t : p.result.trace)
      traj << gait << "," << p.command.f << "," << value << "," << t.t << "," << t.x << "," << t.y << "," << t.yaw
           << "\n";
  }
  if (!sweep || !traj) return Status::failure((dir / "sweep.csv").string() + ": cannot write");
  return Status::success();
}

fs::path selfDirectory() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

/// The command line.
struct Options {
  llama_experiments::tools::CommonOptions common;
  std::string out_dir;
  int jobs = 1;
  double straight = 3.0, trace_period = 0.05;
  std::vector<double> frequencies = llama_experiments::rangeOfMotionFrequencies();
  std::string gait = "trot";
  std::vector<double> values;  // empty: rangeOfMotionValues()
  bool no_plot = false, json = false;
  std::string plot_script = (selfDirectory() / "plot_gait_sweep.py").string();
};

/// Parses the command line; a non-negative @p exit_code means exit with it (help, or bad usage).
Options parse(int argc, char** argv, int* exit_code) {
  CLI::App app{"Runs the range-of-motion grid (f x the gait's parameter) headless and plots Fig. 4 and Fig. 5."};
  Options o;
  o.common.add(&app, 30.0);
  app.add_option("--out-dir", o.out_dir, "directory for sweep.csv, trajectories.csv, summary.json and the PNGs")
      ->required();
  app.add_option("--jobs", o.jobs, "runs in parallel")->capture_default_str();
  app.add_option("--straight", o.straight, "seconds of straight trotting after the start-up before the turn")
      ->capture_default_str();
  app.add_option("--trace-period", o.trace_period, "trajectory sampling [s]")->capture_default_str();
  app.add_option("--f", o.frequencies, "frequencies (comma separated; default: the paper's six)")->delimiter(',');
  app.add_option("--gait", o.gait, "trot, turn or sidestep")->capture_default_str();
  app.add_option("--values,--dy", o.values,
                 "the gait's parameter, comma separated (default: trot DY -0.12:0.02:0.12, turn yaw -0.3:0.05:0.3, "
                 "sidestep lateral -0.08:0.08/6:0.08)")
      ->delimiter(',');
  app.add_flag("--no-plot", o.no_plot, "write the CSV files only");
  app.add_option("--plot-script", o.plot_script, "plot script (default: plot_gait_sweep.py beside this executable)");
  app.add_flag("--json", o.json, "print the summary as JSON");
  *exit_code = llama_experiments::tools::parse(&app, argc, argv, "gait_sweep");
  llama_world::Gait gait;
  if (*exit_code < 0 && !llama_world::parseGait(o.gait, &gait)) {
    *exit_code = fail("gait_sweep", "--gait " + o.gait + " is not one of trot, turn, sidestep");
  }
  return o;
}

/// Runs the grid, one progress line per run on stderr; the error is what to report.
Status run(const Options& o, std::vector<SweepPoint>* points) {
  llama_experiments::GaitExperiment base;
  Status s = o.common.experiment(&base);
  if (!s.ok()) return s;
  base.straight_duration = o.straight;
  base.trace_period = o.trace_period;
  // Before the runs, so that an unwritable --out-dir does not cost a whole sweep.
  std::error_code ec;
  fs::create_directories(o.out_dir, ec);
  if (ec) return Status::failure(o.out_dir + ": " + ec.message());

  auto progress = [](const SweepPoint& p, int done, int total) {
    const auto& m = p.result.metrics;
    std::cerr << "gait_sweep: [" << done << "/" << total << "] " << llama_world::gaitName(p.command.gait) << " f "
              << p.command.f << " " << llama_world::gaitParameterName(p.command.gait) << " " << p.command.parameter()
              << ": "
              << (m.fell
                      ? "FELL at " + std::to_string(m.fall_time) + " s (" + m.fall_reason + ")"
                      : "v " + std::to_string(m.forward_speed) + " m/s, lateral " + std::to_string(m.lateral_speed) +
                            " m/s, omega " + std::to_string(m.yaw_rate) + " rad/s, P " + std::to_string(m.power) + " W")
              << "\n";
  };
  llama_world::Gait gait = llama_world::Gait::kTrot;
  llama_world::parseGait(o.gait, &gait);  // checked in parse()
  const std::vector<double> values = o.values.empty() ? llama_experiments::rangeOfMotionValues(gait) : o.values;
  return llama_experiments::runGaitSweep(base, gait, o.frequencies, values, o.jobs, progress, points);
}

/// Writes the CSVs and summary.json, plots them and prints the summary; returns the exit code.
int write(const Options& o, const std::vector<SweepPoint>& points) {
  const Status s = writeCsv(o.out_dir, points);
  if (!s.ok()) return fail("gait_sweep", s.error);

  const llama_experiments::SweepTrends t = llama_experiments::checkSweepTrends(points);
  nlohmann::json summary = {{"runs", t.runs},
                            {"falls", t.falls},
                            {"sign_violations", t.sign_violations},
                            {"monotony_violations", t.monotony_violations},
                            {"pairs", t.pairs},
                            {"speed_violations", t.speed_violations},
                            {"power_violations", t.power_violations},
                            {"gait", o.gait},
                            {"duration_s", o.common.duration},
                            {"straight_s", o.straight}};
  std::ofstream(fs::path(o.out_dir) / "summary.json") << summary.dump(2) << "\n";
  if (!o.no_plot) {
    const std::string cmd = "/usr/bin/python3 '" + o.plot_script + "' '" + o.out_dir + "' > /dev/null";
    if (std::system(cmd.c_str()) != 0) return fail("gait_sweep", "plotting failed: " + cmd);
  }
  llama_experiments::tools::print(summary, o.json);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  int exit_code;
  const Options options = parse(argc, argv, &exit_code);
  if (exit_code >= 0) return exit_code;
  std::vector<SweepPoint> points;
  const Status s = run(options, &points);
  if (!s.ok()) return fail("gait_sweep", s.error);
  return write(options, points);
}

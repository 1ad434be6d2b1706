// gait_eval: one headless trot run with the metrics of docs/gait_calibration.md
// (forward speed, power, cost of transport, sideways drift, yaw deviation).
#include <fstream>

#include "gait_tools.h"

using llama_experiments::Status;
using llama_experiments::tools::fail;

namespace {

/// The command line.
struct Options {
  llama_experiments::tools::CommonOptions common;
  double f = std::nan(""), dy = 0.0, yaw = 0.0, lateral = 0.0, turn_after = -1.0;
  std::string gait = "trot";
  std::string trace_file, joint_file;
  double trace_period = 0.01;
  bool json = false;
};

/// Parses the command line; a non-negative @p exit_code means exit with it (help, or bad usage).
Options parse(int argc, char** argv, int* exit_code) {
  CLI::App app{"Runs one trot experiment headless and prints what it measured."};
  Options o;
  o.common.add(&app, 30.0);
  app.add_option("--f", o.f, "stride frequency from stride 1 (default: the gait file's)");
  app.add_option("--gait", o.gait, "gait from stride 1 (with --f): trot, turn or sidestep")->capture_default_str();
  app.add_option("--dy", o.dy, "trot: turn gain (with --f)")->capture_default_str();
  app.add_option("--yaw", o.yaw, "turn: toe sweep rotation [rad] (with --f)")->capture_default_str();
  app.add_option("--lateral", o.lateral, "sidestep: lateral toe sweep [m] (with --f)")->capture_default_str();
  app.add_option("--turn-after", o.turn_after,
                 "trot (f, 0) for this many seconds after the start-up, then the command (Fig. 4: 3)");
  app.add_option("--trace", o.trace_file, "write the base_link trajectory (t, x, y, yaw) as CSV");
  app.add_option("--trace-period", o.trace_period, "trace sampling [s]")->capture_default_str();
  app.add_option("--joint-trace", o.joint_file,
                 "write every step's joint angles, speeds and applied torques (t, q0..q11, qd0.., tau0..) as CSV");
  app.add_flag("--json", o.json, "print a JSON object");
  *exit_code = llama_experiments::tools::parse(&app, argc, argv, "gait_eval");
  llama_world::Gait gait;
  if (*exit_code < 0 && !llama_world::parseGait(o.gait, &gait)) {
    *exit_code = fail("gait_eval", "--gait " + o.gait + " is not one of trot, turn, sidestep");
  } else if (*exit_code < 0 && std::isnan(o.f) &&
             (o.dy != 0.0 || o.yaw != 0.0 || o.lateral != 0.0 || o.gait != "trot" || o.turn_after >= 0.0)) {
    *exit_code = fail("gait_eval", "--gait, --dy, --yaw, --lateral and --turn-after need --f");
  }
  return o;
}

/// Runs the experiment, streaming --joint-trace; the error is what to report.
Status run(const Options& o, llama_experiments::GaitRunResult* out) {
  llama_experiments::GaitExperiment e;
  Status s = o.common.experiment(&e);
  if (!s.ok()) return s;
  if (!std::isnan(o.f)) {
    llama_world::Gait gait = llama_world::Gait::kTrot;
    llama_world::parseGait(o.gait, &gait);  // checked in parse()
    const llama_bullet_sim::GaitCommand command{o.f, o.dy, gait, o.yaw, o.lateral};
    if (o.turn_after >= 0.0) {
      e.initial_command = llama_bullet_sim::GaitCommand{o.f, 0.0};
      e.turn_command = command;
      e.straight_duration = o.turn_after;
    } else {
      e.initial_command = command;
    }
  }
  e.trace_period = o.trace_file.empty() ? 0.0 : o.trace_period;
  std::ofstream joints;
  if (!o.joint_file.empty()) {
    joints.open(o.joint_file);
    joints << "t";
    for (const char* name : {"q", "qd", "tau"}) {
      for (int j = 0; j < llama_bullet_sim::kNumJoints; ++j) joints << "," << name << j;
    }
    joints << "\n";
    e.on_step = [&joints](const llama_bullet_sim::Simulator& sim) {
      const auto& st = sim.state();
      joints << st.time;
      for (int j = 0; j < llama_bullet_sim::kNumJoints; ++j) joints << "," << st.q[j];
      for (int j = 0; j < llama_bullet_sim::kNumJoints; ++j) joints << "," << st.qd[j];
      for (int j = 0; j < llama_bullet_sim::kNumJoints; ++j) joints << "," << sim.appliedTorques()[j];
      joints << "\n";
    };
  }
  s = llama_experiments::runGaitExperiment(e, out);
  if (!s.ok()) return s;
  if (joints.is_open() && !joints) return Status::failure(o.joint_file + ": cannot write the joint trace");
  return Status::success();
}

/// Writes --trace and prints the metrics; returns the exit code.
int write(const Options& o, const llama_experiments::GaitRunResult& r) {
  if (!o.trace_file.empty()) {
    std::ofstream out(o.trace_file);
    out << "t,x,y,yaw\n";
    for (const auto& p : r.trace) out << p.t << "," << p.x << "," << p.y << "," << p.yaw << "\n";
    if (!out) return fail("gait_eval", o.trace_file + ": cannot write the trace");
  }
  llama_experiments::tools::print(llama_experiments::tools::toJson(r.metrics), o.json);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  int exit_code;
  const Options options = parse(argc, argv, &exit_code);
  if (exit_code >= 0) return exit_code;
  llama_experiments::GaitRunResult result;
  const Status s = run(options, &result);
  if (!s.ok()) return fail("gait_eval", s.error);
  return write(options, result);
}

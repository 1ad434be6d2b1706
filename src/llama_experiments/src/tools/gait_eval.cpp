// gait_eval: one headless trot run with the metrics of docs/gait_calibration.md
// (forward speed, power, cost of transport, sideways drift, yaw deviation).
#include <fstream>

#include "gait_tools.h"

using llama_experiments::Status;
using llama_experiments::tools::fail;

int main(int argc, char** argv) {
  CLI::App app{"Runs one trot experiment headless and prints what it measured."};
  llama_experiments::tools::CommonOptions common;
  common.add(&app, 30.0);
  double f = std::nan(""), dy = 0.0, turn_after = -1.0;
  std::string trace_file, joint_file;
  double trace_period = 0.01;
  bool json = false;
  app.add_option("--f", f, "stride frequency from stride 1 (default: the gait file's)");
  app.add_option("--dy", dy, "turn gain (with --f)")->capture_default_str();
  app.add_option("--turn-after", turn_after,
                 "run (f, 0) for this many seconds after the start-up, then (f, dy) (Fig. 4: 3)");
  app.add_option("--trace", trace_file, "write the base_link trajectory (t, x, y, yaw) as CSV");
  app.add_option("--trace-period", trace_period, "trace sampling [s]")->capture_default_str();
  app.add_option("--joint-trace", joint_file,
                 "write every step's joint angles, speeds and applied torques (t, q0..q11, qd0.., tau0..) as CSV");
  app.add_flag("--json", json, "print a JSON object");
  if (const int code = llama_experiments::tools::parse(&app, argc, argv, "gait_eval"); code >= 0) return code;
  llama_experiments::GaitExperiment e;
  Status s = common.experiment(&e);
  if (!s.ok()) return fail("gait_eval", s.error);
  if (std::isnan(f) && (dy != 0.0 || turn_after >= 0.0)) return fail("gait_eval", "--dy and --turn-after need --f");
  if (!std::isnan(f)) {
    if (turn_after >= 0.0) {
      e.initial_command = llama_bullet_sim::GaitCommand{f, 0.0};
      e.turn_command = llama_bullet_sim::GaitCommand{f, dy};
      e.straight_duration = turn_after;
    } else {
      e.initial_command = llama_bullet_sim::GaitCommand{f, dy};
    }
  }
  e.trace_period = trace_file.empty() ? 0.0 : trace_period;
  std::ofstream joints;
  if (!joint_file.empty()) {
    joints.open(joint_file);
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
  llama_experiments::GaitRunResult r;
  s = llama_experiments::runGaitExperiment(e, &r);
  if (!s.ok()) return fail("gait_eval", s.error);
  if (joints.is_open() && !joints) return fail("gait_eval", joint_file + ": cannot write the joint trace");
  if (!trace_file.empty()) {
    std::ofstream out(trace_file);
    out << "t,x,y,yaw\n";
    for (const auto& p : r.trace) out << p.t << "," << p.x << "," << p.y << "," << p.yaw << "\n";
    if (!out) return fail("gait_eval", trace_file + ": cannot write the trace");
  }
  const nlohmann::json out = llama_experiments::tools::toJson(r.metrics);
  if (json) {
    std::cout << out.dump(2) << "\n";
  } else {
    for (const auto& [key, value] : out.items()) std::cout << key << ": " << value << "\n";
  }
  return 0;
}

#include "llama_experiments/sim_stride_source.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "llama_bullet_sim/controller_factory.h"
#include "llama_bullet_sim/simulator.h"

namespace llama_experiments {

using stride_model::RunSpec;
using stride_model::Segment;
using stride_model::Status;
using stride_model::StrideRecord;
using stride_model::StrideSink;
using stride_model::StrideSource;

namespace {

/// Runs the headless simulator (Table I motors and contact, open ground) with the trot
/// controller (Table II gait) through the strides of a RunSpec.
class SimulatorStrideSource : public StrideSource {
 public:
  explicit SimulatorStrideSource(llama_bullet_sim::SimConfig config) : config_(std::move(config)) {}

  Status run(const RunSpec& spec, const StrideSink& sink) override {
    // One command per stride, in order.
    std::vector<llama_world::GaitCommand> commands;
    double planned_time = 0.0;
    for (const Segment& seg : spec.segments) {
      for (int k = 0; k < seg.strides; ++k) commands.push_back(seg.command);
      planned_time += seg.strides / seg.command.f;
    }
    if (commands.empty()) return Status::success();
    std::unique_ptr<llama_bullet_sim::Simulator> sim;
    Status s = llama_bullet_sim::createSimulation(config_, llama_bullet_sim::ControllerChoice(), &sim);
    if (!s.ok()) return s;

    std::size_t started = 0, finished = 0;
    Status sink_status;
    sim->setCommand(commands[0]);
    sim->setStrideCallback([&](const StrideRecord& record) {
      if (!sink_status.ok() || finished >= commands.size()) return;
      StrideRecord sample = record;
      sample.startup = sample.startup || static_cast<int>(finished) < spec.startup_strides;
      ++finished;
      sink_status = sink(sample);
    });
    // Generous bound: the plan's stride time twice over plus the start-up.
    const double time_limit = 10.0 + 2.0 * planned_time;
    int last_index = sim->controller()->strideIndex();
    while (finished < commands.size()) {
      sim->step();
      if (!sink_status.ok()) return sink_status;
      if (sim->fallen()) {
        std::ostringstream os;
        os << "the robot fell at t = " << sim->time() << " s after " << finished << " strides: " << sim->fall().reason;
        return Status::failure(os.str());
      }
      const int index = sim->controller()->strideIndex();
      if (index != last_index) {
        // Stride `started` has just begun with the command sent before; a command takes effect
        // at the next boundary, so send the one for the stride after it now.
        last_index = index;
        ++started;
        sim->setCommand(commands[std::min(started, commands.size() - 1)]);
      }
      if (sim->time() > time_limit) {
        std::ostringstream os;
        os << "only " << finished << " of " << commands.size() << " strides after " << sim->time() << " s";
        return Status::failure(os.str());
      }
    }
    return Status::success();
  }

  std::string source() const override { return "simulation"; }

 private:
  llama_bullet_sim::SimConfig config_;
};

}  // namespace

Status makeSimulatorStrideSource(std::unique_ptr<StrideSource>* source) {
  llama_bullet_sim::SimConfig config;
  Status s = llama_bullet_sim::loadTableOneParams(&config);
  if (!s.ok()) return Status::failure("simulator configuration: " + s.error);
  s = config.validate();
  if (!s.ok()) return Status::failure("simulator configuration: " + s.error);
  *source = std::make_unique<SimulatorStrideSource>(std::move(config));
  return Status::success();
}

}  // namespace llama_experiments

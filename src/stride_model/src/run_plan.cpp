#include "stride_model/run_plan.h"

#include <cmath>
#include <sstream>

#include "stride_model/random.h"
#include "stride_model/yaml_params.h"

namespace stride_model {

namespace {

/// Nearest double to a value given in whole micrometres, so that sweep values equal the
/// decimal literals (e.g. -0.12) instead of accumulating step errors.
double fromMicro(long long micro) { return static_cast<double>(micro) / 1e6; }
long long toMicro(double x) { return std::llround(x * 1e6); }

}  // namespace

int RunSpec::totalStrides() const {
  int n = 0;
  for (const Segment& s : segments) n += s.strides;
  return n;
}

std::string RunSpec::describe() const {
  std::ostringstream os;
  os << "run " << id << " " << kind;
  if (segments.size() == 1) {
    const llama_world::GaitCommand& c = segments[0].command;
    if (c.gait != Gait::kTrot) os << " " << llama_world::gaitName(c.gait);
    os << " f=" << c.f << " " << llama_world::gaitParameterName(c.gait) << "=" << c.parameter();
  } else
    os << " " << segments.size() << " segments";
  return os.str();
}

Status CollectParams::validate() const {
  if (gaits.empty()) return Status::failure("gaits must name at least one gait");
  for (const std::vector<Gait>* list : {&gaits, &randomGaits()}) {
    for (Gait g : *list) {
      const Status s = domains.of(g).validate();
      if (!s.ok()) return s;
    }
  }
  const ControlDomain domain = domains.of(Gait::kTrot);
  for (double f : sweep_f)
    if (!domain.contains(f, 0.5 * (domain.dy_min + domain.dy_max)))
      return Status::failure("sweep_f value " + std::to_string(f) + " is outside the control domain " +
                             domain.describe());
  if (!(sweep_dy_step > 0.0)) return Status::failure("sweep_dy_step must be positive");
  if (!(sweep_dy_min <= sweep_dy_max) || sweep_dy_min < domain.dy_min || sweep_dy_max > domain.dy_max)
    return Status::failure("sweep_dy_min..sweep_dy_max must be an interval inside the control domain " +
                           domain.describe());
  if (sweep_strides < 1 || random_strides < 1) return Status::failure("sweep_strides and random_strides must be >= 1");
  if (random_runs < 0) return Status::failure("random_runs must be >= 0");
  if (segment_min_strides < 1 || segment_max_strides < segment_min_strides)
    return Status::failure("need 1 <= segment_min_strides <= segment_max_strides");
  if (startup_strides < 0) return Status::failure("startup_strides must be >= 0");
  return Status::success();
}

Status loadCollectParams(const std::string& yaml_file, CollectParams* params) {
  CollectParams p = *params;
  YamlFields fields;
  fields.numberList("sweep_f", &p.sweep_f);
  fields.number("sweep_dy_min", &p.sweep_dy_min);
  fields.number("sweep_dy_max", &p.sweep_dy_max);
  fields.number("sweep_dy_step", &p.sweep_dy_step);
  fields.integer("sweep_strides", &p.sweep_strides);
  fields.integer("random_runs", &p.random_runs);
  fields.integer("random_strides", &p.random_strides);
  fields.integer("segment_min_strides", &p.segment_min_strides);
  fields.integer("segment_max_strides", &p.segment_max_strides);
  fields.integer("startup_strides", &p.startup_strides);
  fields.unsignedInteger("seed", &p.seed);
  fields.gaitList("gaits", &p.gaits);
  fields.gaitList("random_gaits", &p.random_gaits);
  fields.gaitDomains(&p.domains);
  return fields.readValidated(yaml_file, p, params);
}

std::vector<RunSpec> makeRunPlan(const CollectParams& params) {
  std::vector<RunSpec> plan;
  Random rng(params.seed);
  const long long dy_lo = toMicro(params.sweep_dy_min), dy_hi = toMicro(params.sweep_dy_max);
  const long long dy_step = std::max(1LL, toMicro(params.sweep_dy_step));
  std::vector<double> trot_values;
  for (long long dy = dy_lo; dy <= dy_hi; dy += dy_step) trot_values.push_back(fromMicro(dy));
  for (Gait gait : params.gaits) {
    std::vector<double> values = trot_values;
    if (gait != Gait::kTrot) {  // as many values, evenly over the gait's domain
      const ControlDomain d = params.domains.of(gait);
      const auto n = static_cast<int>(values.size());
      for (int i = 0; i < n; ++i)
        values[i] = n == 1 ? 0.5 * (d.dy_min + d.dy_max) : d.dy_min + (d.dy_max - d.dy_min) * i / (n - 1);
    }
    for (double f : params.sweep_f) {
      for (double value : values) {
        RunSpec run;
        run.id = static_cast<int>(plan.size());
        run.kind = "sweep";
        run.startup_strides = params.startup_strides;
        run.segments.push_back(
            {llama_world::GaitCommand::of(gait, f, value), params.startup_strides + params.sweep_strides});
        plan.push_back(run);
      }
    }
  }
  for (int r = 0; r < params.random_runs; ++r) {
    RunSpec run;
    run.id = static_cast<int>(plan.size());
    run.kind = "random";
    run.startup_strides = params.startup_strides;
    int remaining = params.startup_strides + params.random_strides;
    while (remaining > 0) {
      Segment s;
      // A trot-only plan draws no gait, so that its commands are those of before the gaits.
      const std::vector<Gait>& gaits = params.randomGaits();
      const Gait gait = gaits.size() == 1 ? gaits[0] : gaits[rng.uniformInt(0, static_cast<int>(gaits.size()) - 1)];
      const ControlDomain d = params.domains.of(gait);
      const double f = rng.uniform(d.f_min, d.f_max);
      s.command = llama_world::GaitCommand::of(gait, f, rng.uniform(d.dy_min, d.dy_max));
      s.strides = std::min(remaining, rng.uniformInt(params.segment_min_strides, params.segment_max_strides));
      // The start-up is trotted at the first command, so the first segment covers it as well.
      if (run.segments.empty()) s.strides = std::min(remaining, s.strides + params.startup_strides);
      remaining -= s.strides;
      run.segments.push_back(s);
    }
    plan.push_back(run);
  }
  for (RunSpec& run : plan) run.seed = params.seed * 1000003ULL + static_cast<std::uint64_t>(run.id);
  return plan;
}

}  // namespace stride_model

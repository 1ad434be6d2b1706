#include "sbmpo_planner/sbmpc_tracker.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <utility>

#include "llama_description/yaml_reader.h"

namespace sbmpo_planner {
namespace {

using llama_description::YamlReader;

constexpr double kInf = std::numeric_limits<double>::infinity();

bool sameControl(const GaitCommand& a, const GaitCommand& b) { return a.f == b.f && a.dy == b.dy; }

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

}  // namespace

// ---------------------------------------------------------------- parameters

Status TrackerParams::validate() const {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  auto nonNegative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!positive(position_tolerance)) return Status::failure("position_tolerance must be positive");
  if (!positive(heading_tolerance)) return Status::failure("heading_tolerance must be positive");
  if (!nonNegative(heading_weight)) return Status::failure("heading_weight must be >= 0");
  if (!nonNegative(along_track_weight)) return Status::failure("along_track_weight must be >= 0");
  if (horizon < 1 || horizon > 4) return Status::failure("horizon must be in [1, 4]");
  if (samples < 1 || samples > 1000) return Status::failure("samples must be in [1, 1000]");
  if (deep_samples < 1 || deep_samples > 1000) return Status::failure("deep_samples must be in [1, 1000]");
  if (refine_samples < 0 || refine_samples > 1000) return Status::failure("refine_samples must be in [0, 1000]");
  if (!nonNegative(cost_weight)) return Status::failure("cost_weight must be >= 0");
  if (!nonNegative(turn_change_weight)) return Status::failure("turn_change_weight must be >= 0");
  if (!nonNegative(frequency_change_weight)) return Status::failure("frequency_change_weight must be >= 0");
  if (!(positive(rejoin_distance) && rejoin_distance > position_tolerance)) {
    return Status::failure("rejoin_distance must exceed position_tolerance");
  }
  if (!(positive(rejoin_heading) && rejoin_heading > heading_tolerance)) {
    return Status::failure("rejoin_heading must exceed heading_tolerance");
  }
  if (lookahead_strides < 1 || lookahead_strides > 100) return Status::failure("lookahead_strides must be in [1, 100]");
  if (stall_strides < 1) return Status::failure("stall_strides must be at least 1");
  if (!nonNegative(stall_distance)) return Status::failure("stall_distance must be >= 0");
  if (!nonNegative(stand_margin)) return Status::failure("stand_margin must be >= 0");
  if (!nonNegative(goal_margin)) return Status::failure("goal_margin must be >= 0");
  return Status::success();
}

GoalRegion planningRegion(const GoalRegion& goal, double margin) {
  GoalRegion g = goal;
  g.tolerance = std::max(goal.tolerance - margin, 0.5 * goal.tolerance);
  return g;
}

Status loadTrackerParams(const std::string& yaml_file, TrackerParams* params) {
  YamlReader r;
  LLAMA_RETURN_IF_ERROR(YamlReader::open(yaml_file, &r, "a map of tracker parameters"));
  TrackerParams p = *params;
  for (const auto& [key, value] :
       std::initializer_list<std::pair<const char*, double*>>{{"position_tolerance", &p.position_tolerance},
                                                              {"heading_tolerance", &p.heading_tolerance},
                                                              {"heading_weight", &p.heading_weight},
                                                              {"along_track_weight", &p.along_track_weight},
                                                              {"cost_weight", &p.cost_weight},
                                                              {"turn_change_weight", &p.turn_change_weight},
                                                              {"frequency_change_weight", &p.frequency_change_weight},
                                                              {"rejoin_distance", &p.rejoin_distance},
                                                              {"rejoin_heading", &p.rejoin_heading},
                                                              {"stall_distance", &p.stall_distance},
                                                              {"stand_margin", &p.stand_margin},
                                                              {"goal_margin", &p.goal_margin}}) {
    LLAMA_RETURN_IF_ERROR(r.optional(key, value));
  }
  for (const auto& [key, value] :
       std::initializer_list<std::pair<const char*, int*>>{{"horizon", &p.horizon},
                                                           {"samples", &p.samples},
                                                           {"deep_samples", &p.deep_samples},
                                                           {"refine_samples", &p.refine_samples},
                                                           {"lookahead_strides", &p.lookahead_strides},
                                                           {"stall_strides", &p.stall_strides}}) {
    LLAMA_RETURN_IF_ERROR(r.optional(key, value));
  }
  LLAMA_RETURN_IF_ERROR(r.optional("repair", &p.repair));
  LLAMA_RETURN_IF_ERROR(r.finish());
  const Status s = p.validate();
  if (!s.ok()) return Status::failure(yaml_file + ": " + s.error);
  *params = p;
  return Status::success();
}

std::string defaultTrackerParamsFile() { return std::string(SBMPO_PLANNER_SHARE_DIR) + "/config/sbmpc_tracker.yaml"; }

const char* toString(TrackerAction action) {
  switch (action) {
    case TrackerAction::kFollow:
      return "follow";
    case TrackerAction::kCorrect:
      return "correct";
    case TrackerAction::kRepaired:
      return "repaired";
    case TrackerAction::kResolved:
      return "resolved";
    case TrackerAction::kStand:
      return "stand";
    case TrackerAction::kFailed:
      return "failed";
  }
  return "unknown";
}

// ---------------------------------------------------------------- tracker

/// A first-stride control with the total cost of its best continuation.
struct SbmpcTracker::Candidate {
  GaitCommand control;
  double cost = kInf;
};

Status SbmpcTracker::create(const PlannerParams& planner_params, const TrackerParams& params,
                            std::shared_ptr<const Model> model, std::unique_ptr<SbmpcTracker>* out) {
  Status s = params.validate();
  if (!s.ok()) return s;
  std::unique_ptr<Planner> planner;
  s = Planner::create(planner_params, model, &planner);
  if (!s.ok()) return s;
  // The same kind of sampler as the planner's; a turns sampler at the planner's frequency.
  PlannerParams sampler_params = planner_params;
  if (const auto* turns = dynamic_cast<const TurnSampler*>(&planner->sampler()))
    sampler_params.turn_frequency = turns->frequency();
  std::unique_ptr<Sampler> sampler;
  s = makePlannerSampler(sampler_params, *model, planner->costFunction(), model->domain(), params.samples, &sampler);
  if (!s.ok()) return s;
  out->reset(new SbmpcTracker(std::move(planner), std::move(sampler), params));
  return Status::success();
}

SbmpcTracker::SbmpcTracker(std::unique_ptr<Planner> planner, std::unique_ptr<Sampler> sampler,
                           const TrackerParams& params)
    : planner_(std::move(planner)), sampler_(std::move(sampler)), params_(params) {
  // A fixed set (Halton, grid) is predicted once; the deeper levels use its first deep_samples.
  if (sampler_->fixedSet()) {
    sampler_->sample(0, &set_);
    for (const GaitCommand& u : set_) set_predictions_.push_back(planner_->model().predict(u));
    const std::size_t n = std::min(set_.size(), static_cast<std::size_t>(params_.deep_samples));
    deep_set_.assign(set_.begin(), set_.begin() + static_cast<std::ptrdiff_t>(n));
    deep_predictions_.assign(set_predictions_.begin(), set_predictions_.begin() + static_cast<std::ptrdiff_t>(n));
  }
}

SbmpcTracker::~SbmpcTracker() = default;

Status SbmpcTracker::setMap(const OccupancyGrid& grid) {
  const Status s = planner_->setMap(grid);
  has_map_ = s.ok();
  return s;
}

Status SbmpcTracker::updateMap(const OccupancyGrid& grid) {
  const Status s = planner_->updateMap(grid);
  if (s.ok()) {
    has_map_ = true;
    map_changed_ = true;
  }
  return s;
}

void SbmpcTracker::setPlan(const Plan& plan) {
  const Model& model = planner_->model();
  plan_ = plan;
  nodes_.assign(1, plan.start);
  arc_.assign(1, 0.0);
  plan_predictions_.clear();
  plan_costs_.clear();
  for (const PlannedStride& st : plan.strides) {
    const Pose2D& from = nodes_.back();
    arc_.push_back(arc_.back() + std::hypot(st.end.x - from.x, st.end.y - from.y));
    const Prediction p = model.predict(st.control);
    plan_predictions_.push_back(p);
    const double c = planner_->costFunction().stepCost(model.propagate(from, st.control, p));
    plan_costs_.push_back(c > 0.0 ? c : 1.0);
    nodes_.push_back(st.end);
  }
  progress_ = 0.0;
}

int SbmpcTracker::strideAt(double s) const {
  const auto it = std::upper_bound(arc_.begin(), arc_.end(), s);
  const int k = static_cast<int>(it - arc_.begin()) - 1;
  return std::clamp(k, 0, static_cast<int>(plan_.strides.size()) - 1);
}

Pose2D SbmpcTracker::poseAt(double s) const {
  const int k = strideAt(s);
  const Pose2D& a = nodes_[static_cast<size_t>(k)];
  const Pose2D& b = nodes_[static_cast<size_t>(k) + 1];
  const double len = arc_[static_cast<size_t>(k) + 1] - arc_[static_cast<size_t>(k)];
  const double t = len > 0.0 ? std::clamp((s - arc_[static_cast<size_t>(k)]) / len, 0.0, 1.0) : 1.0;
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), wrapAngle(a.yaw + t * wrapAngle(b.yaw - a.yaw))};
}

double SbmpcTracker::locate(const Pose2D& q, bool whole_plan, double* cross_track, double* heading_error) const {
  const int n = static_cast<int>(plan_.strides.size());
  int first = 0, last = n - 1;
  if (!whole_plan) {
    const int k0 = strideAt(progress_);
    first = std::max(0, k0 - 1);
    last = std::min(n - 1, k0 + params_.lookahead_strides + 1);
  }
  double best = kInf, best_s = 0.0;
  for (int k = first; k <= last; ++k) {
    const Pose2D& a = nodes_[static_cast<size_t>(k)];
    const Pose2D& b = nodes_[static_cast<size_t>(k) + 1];
    const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
    const double t = len2 > 0.0 ? std::clamp(((q.x - a.x) * dx + (q.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
    const double d = std::hypot(a.x + t * dx - q.x, a.y + t * dy - q.y);
    if (d < best) {
      best = d;
      best_s = arc_[static_cast<size_t>(k)] + t * std::sqrt(len2);
    }
  }
  *cross_track = best;
  *heading_error = wrapAngle(q.yaw - poseAt(best_s).yaw);
  return best_s;
}

double SbmpcTracker::poseCost(const Pose2D& end, const Pose2D& target) const {
  const double dx = end.x - target.x, dy = end.y - target.y;
  const double c = std::cos(target.yaw), s = std::sin(target.yaw);
  const double along = params_.along_track_weight * (c * dx + s * dy);
  const double cross = -s * dx + c * dy;
  const double heading = params_.heading_weight * wrapAngle(end.yaw - target.yaw);
  return along * along + cross * cross + heading * heading;
}

double SbmpcTracker::stepCost(const Stride& st, int stride) const {
  return params_.cost_weight * planner_->costFunction().stepCost(st) / plan_costs_[static_cast<size_t>(stride)];
}

int SbmpcTracker::blockedPoses(const Pose2D& from, const GaitCommand& u) const {
  const Model& model = planner_->model();
  const CollisionChecker& checker = planner_->collisionChecker();
  const Prediction p = model.predict(u);
  const Stride st = model.propagate(from, u, p);
  // Poses as dense as the planner checks them: one cell apart, half a heading bin.
  const double turn = std::abs(wrapAngle(st.end.yaw - from.yaw));
  const int n = std::max(
      1, static_cast<int>(std::ceil(std::max(st.length / checker.positionStep(), turn / checker.headingStep()))));
  const double c = std::cos(from.yaw), sn = std::sin(from.yaw);
  int blocked = 0;
  for (int k = 1; k <= n; ++k) {
    const Eigen::Vector3d o = strideOffset(p, st.duration, static_cast<double>(k) / n, model.propagation());
    blocked += checker.blocked(from.x + c * o.x() - sn * o.y(), from.y + sn * o.x() + c * o.y(), from.yaw + o.z());
  }
  return blocked;
}

double SbmpcTracker::turnChangeCost(double from, double to) const {
  const ControlDomain& d = planner_->model().domain();
  const double r = (to - from) / (d.dy_max - d.dy_min);
  return params_.turn_change_weight * r * r;
}

double SbmpcTracker::changeCost(const GaitCommand& from, const GaitCommand& to, int stride) const {
  return turnChangeCost(from.dy, to.dy) + params_.frequency_change_weight * std::abs(to.f - from.f) +
         params_.cost_weight * planner_->transitionCost(from.f, to.f) / plan_costs_[static_cast<size_t>(stride)];
}

double SbmpcTracker::searchDeeper(const Pose2D& from, double s, int stride, int level,
                                  const GaitCommand& previous) const {
  if (level > params_.horizon) return 0.0;
  const int n = static_cast<int>(plan_.strides.size());
  const int k = std::min(stride, n - 1);
  const double target_s = s + (arc_[static_cast<size_t>(k) + 1] - arc_[static_cast<size_t>(k)]);
  const Pose2D target = poseAt(target_s);
  const Model& model = planner_->model();
  double best = kInf;
  auto consider = [&](const GaitCommand& u, const Prediction& p) {
    const Stride st = model.propagate(from, u, p);
    const double c = poseCost(st.end, target) + stepCost(st, k) + changeCost(previous, u, k);
    if (c >= best) return;  // the deeper levels only add cost: prune
    best = std::min(best, c + searchDeeper(st.end, target_s, stride + 1, level + 1, u));
  };
  consider(plan_.strides[static_cast<size_t>(k)].control, plan_predictions_[static_cast<size_t>(k)]);
  for (std::size_t i = 0; i < deep_set_.size(); ++i) consider(deep_set_[i], deep_predictions_[i]);
  return best;
}

TrackerDecision SbmpcTracker::correct(const Pose2D& from, double s, int stride, const GaitCommand& previous) {
  const Model& model = planner_->model();
  const PlannedStride& nominal = plan_.strides[static_cast<size_t>(stride)];
  const double target_s = s + (arc_[static_cast<size_t>(stride) + 1] - arc_[static_cast<size_t>(stride)]);
  const Pose2D target = poseAt(target_s);
  if (!sampler_->fixedSet()) {
    // A seeded sampler reseeded per decision: the same run gives the same corrections.
    sampler_->sample(static_cast<std::uint64_t>(stats_.decisions), &set_);
    set_predictions_.clear();
    for (const GaitCommand& u : set_) set_predictions_.push_back(model.predict(u));
    const std::size_t n = std::min(set_.size(), static_cast<std::size_t>(params_.deep_samples));
    deep_set_.assign(set_.begin(), set_.begin() + static_cast<std::ptrdiff_t>(n));
    deep_predictions_.assign(set_predictions_.begin(), set_predictions_.begin() + static_cast<std::ptrdiff_t>(n));
  }
  std::vector<Candidate> candidates;
  candidates.reserve(set_.size() + static_cast<std::size_t>(params_.refine_samples) + 1);
  auto evaluate = [&](const GaitCommand& u, const Prediction& p) {
    Candidate c;
    c.control = u;
    const Stride st = model.propagate(from, u, p);
    c.cost = poseCost(st.end, target) + stepCost(st, stride) + changeCost(previous, u, stride) +
             searchDeeper(st.end, target_s, stride + 1, 2, u);
    candidates.push_back(c);
  };
  evaluate(nominal.control, plan_predictions_[static_cast<size_t>(stride)]);
  for (std::size_t i = 0; i < set_.size(); ++i) evaluate(set_[i], set_predictions_[i]);
  if (params_.refine_samples > 0) {
    // A second, finer round in a box of about one sample spacing around the best control.
    const auto best = std::min_element(candidates.begin(), candidates.end(),
                                       [](const Candidate& a, const Candidate& b) { return a.cost < b.cost; });
    const ControlDomain& d = model.domain();
    const double spacing = 1.0 / std::sqrt(static_cast<double>(set_.size()));
    const double hf = spacing * (d.f_max - d.f_min), hdy = spacing * (d.dy_max - d.dy_min);
    ControlDomain box;
    box.f_min = std::max(d.f_min, best->control.f - hf);
    box.f_max = std::min(d.f_max, best->control.f + hf);
    box.dy_min = std::max(d.dy_min, best->control.dy - hdy);
    box.dy_max = std::min(d.dy_max, best->control.dy + hdy);
    HaltonSampler refine(box, params_.refine_samples);
    std::vector<GaitCommand> fine;
    refine.sample(0, &fine);
    for (const GaitCommand& u : fine) evaluate(u, model.predict(u));
  }
  std::sort(candidates.begin(), candidates.end(),
            [](const Candidate& a, const Candidate& b) { return a.cost < b.cost; });
  TrackerDecision d;
  d.stride = stride;
  const Candidate* chosen = &candidates.front();
  if (has_map_) {
    chosen = nullptr;
    for (const Candidate& c : candidates) {
      if (planner_->strideCollisionFree(from, c.control)) {
        chosen = &c;
        break;
      }
    }
    if (!chosen) {
      // Every candidate touches the inflated obstacles (the robot is already in the margin):
      // take the one with the fewest blocked poses, the best tracking cost among those.
      int fewest = std::numeric_limits<int>::max();
      for (const Candidate& c : candidates) {
        const int n = blockedPoses(from, c.control);
        if (n < fewest) {
          fewest = n;
          chosen = &c;
        }
      }
      ++stats_.blocked_corrections;
      d.message = "no collision-free correction (" + std::to_string(fewest) + " poses in the margin)";
    }
  }
  d.control = chosen->control;
  d.action = sameControl(chosen->control, nominal.control) ? TrackerAction::kFollow : TrackerAction::kCorrect;
  return d;
}

TrackerDecision SbmpcTracker::track(const Pose2D& predicted, double s, double cross_track, double heading_error) {
  // The plan stride for the stretch the next stride covers: the one holding its middle.
  const int here = strideAt(s);
  const int stride = strideAt(s + 0.5 * (arc_[static_cast<size_t>(here) + 1] - arc_[static_cast<size_t>(here)]));
  TrackerDecision d;
  if (cross_track <= params_.position_tolerance && std::abs(heading_error) <= params_.heading_tolerance) {
    d.action = TrackerAction::kFollow;
    d.control = plan_.strides[static_cast<size_t>(stride)].control;
    d.stride = stride;
  } else {
    d = correct(predicted, s, stride, queue_.back());
  }
  d.predicted = predicted;
  d.progress = s;
  d.cross_track_error = cross_track;
  d.heading_error = heading_error;
  progress_ = s;
  return d;
}

TrackerDecision SbmpcTracker::resolve(const Pose2D& from, const std::string& why) {
  const auto t0 = Clock::now();
  const Plan p = planner_->solve(from, planningRegion(goal_, params_.goal_margin));
  stats_.last_replan_ms = msSince(t0);
  TrackerDecision d;
  d.predicted = from;
  if (p.status == PlanStatus::kInvalidStart && !plan_.strides.empty()) {
    // The predicted pose lies in the obstacles' safety margin, where the planner refuses to
    // start: keep steering toward the plan followed so far, and try again next stride.
    double cross = 0.0, heading = 0.0;
    const double s = locate(from, false, &cross, &heading);
    d = track(from, s, cross, heading);
    d.message = why + "; re-planning refused (" + p.message + "), still correcting";
    return d;
  }
  if (!p.found() || p.strides.empty()) {
    d.action = TrackerAction::kFailed;
    d.stand = true;
    d.message = why + "; no new plan: " + toString(p.status) + ": " + p.message;
    return d;
  }
  setPlan(p);
  d = track(from, 0.0, 0.0, 0.0);
  d.action = TrackerAction::kResolved;
  d.message = why + "; new plan of " + std::to_string(p.strides.size()) + " strides";
  ++stats_.resolves;
  return d;
}

bool SbmpcTracker::remainingPlanBlocked() const {
  for (std::size_t k = static_cast<std::size_t>(strideAt(progress_)); k < plan_.strides.size(); ++k) {
    if (!planner_->strideCollisionFree(nodes_[k], plan_.strides[k].control)) return true;
  }
  return false;
}

TrackerDecision SbmpcTracker::repair(const Pose2D& from) {
  if (!params_.repair || !planner_->hasSearch()) return resolve(from, "the map change blocks the plan");
  const auto t0 = Clock::now();
  const Plan p = planner_->replan();
  stats_.last_replan_ms = msSince(t0);
  if (!p.found() || p.strides.empty()) {
    return resolve(from,
                   std::string("the map change blocks the plan and replan() found none (") + toString(p.status) + ")");
  }
  setPlan(p);
  double cross = 0.0, heading = 0.0;
  const double s = locate(from, true, &cross, &heading);
  if (cross > params_.rejoin_distance || std::abs(heading) > params_.rejoin_heading) {
    return resolve(from, "the repaired plan passes " + std::to_string(cross) + " m from the robot");
  }
  TrackerDecision d = track(from, s, cross, heading);
  d.action = TrackerAction::kRepaired;
  d.message = "replan() repaired the plan (" + std::to_string(p.expansions) + " expansions)";
  ++stats_.repairs;
  return d;
}

Status SbmpcTracker::start(const Plan& plan, std::array<GaitCommand, 2>* first) {
  if (!plan.found() || plan.strides.empty()) return Status::failure("the plan has no strides to follow");
  for (const PlannedStride& st : plan.strides) {
    if (!planner_->model().domain().contains(st.control)) {
      return Status::failure("a plan control (f " + std::to_string(st.control.f) + ", dy " +
                             std::to_string(st.control.dy) + ") lies outside the model's domain");
    }
  }
  goal_ = plan.goal;
  setPlan(plan);
  stats_ = TrackerStats();
  map_changed_ = false;
  stopped_ = false;
  last_measured_.reset();
  stalled_ = 0;
  failed_resolves_ = 0;
  const GaitCommand second = plan.strides.size() > 1 ? plan.strides[1].control : plan.strides[0].control;
  queue_.assign({plan.strides[0].control, second});
  // Progress starts one stride in: the first decision comes at the end of stride 1.
  progress_ = arc_[1];
  if (params_.repair && has_map_) {
    // The LPA* search a map change will repair (the same parameters reproduce the plan when it
    // was made for planningRegion(), as the navigation node asks for; a plan from elsewhere, say a
    // plan file for the whole region, is repaired into one that ends deeper).
    const auto t0 = Clock::now();
    planner_->solve(plan.start, planningRegion(goal_, params_.goal_margin));
    stats_.last_replan_ms = msSince(t0);
  }
  *first = {plan.strides[0].control, second};
  return Status::success();
}

TrackerDecision SbmpcTracker::finish(TrackerDecision d) {
  ++stats_.decisions;
  switch (d.action) {
    case TrackerAction::kFollow:
      ++stats_.follows;
      break;
    case TrackerAction::kCorrect:
      ++stats_.corrections;
      break;
    default:
      break;
  }
  if (d.stand) {
    stopped_ = true;
    // The stand request lets the robot run one slowest straight stride before it stands.
    const ControlDomain& dom = planner_->model().domain();
    queue_.push_back({dom.f_min, 0.0});
  } else {
    queue_.push_back(d.control);
  }
  return d;
}

TrackerDecision SbmpcTracker::next(const Pose2D& measured, const GaitCommand& executed) {
  // The report names what the finished stride ran; the front of the queue is what was chosen for it.
  if (!sameControl(queue_.front(), executed)) ++stats_.late_commands;
  if (queue_.size() > 1) queue_.pop_front();
  TrackerDecision d;
  const GaitCommand running = queue_.back();
  const Pose2D predicted =
      planner_->model().domain().contains(running) ? planner_->model().propagate(measured, running).end : measured;
  d.predicted = predicted;
  if (stopped_) {
    d.action = TrackerAction::kStand;
    d.stand = true;
    return finish(d);
  }
  if (last_measured_) {
    const bool moved =
        std::hypot(measured.x - last_measured_->x, measured.y - last_measured_->y) >= params_.stall_distance;
    stalled_ = moved ? 0 : stalled_ + 1;
  }
  last_measured_ = measured;
  if (stalled_ >= params_.stall_strides) {
    d.action = TrackerAction::kFailed;
    d.stand = true;
    d.message = "the robot has not advanced for " + std::to_string(stalled_) + " strides (blocked?)";
    return finish(d);
  }
  const double deep = std::max(goal_.tolerance - params_.stand_margin, 0.5 * goal_.tolerance);
  if (std::hypot(predicted.x - goal_.x, predicted.y - goal_.y) <= deep || goal_.contains(measured.x, measured.y)) {
    d.action = TrackerAction::kStand;
    d.stand = true;
    d.message = "the goal region is reached";
    return finish(d);
  }
  if (map_changed_) {
    map_changed_ = false;
    if (remainingPlanBlocked()) return finish(repair(predicted));
  }
  double cross = 0.0, heading = 0.0;
  const double s = locate(predicted, false, &cross, &heading);
  // The plan used up outside the goal region (the robot passed beside it): plan again from here
  // rather than run on until the error reaches rejoin_distance.
  const bool off = cross > params_.rejoin_distance || std::abs(heading) > params_.rejoin_heading;
  const bool used_up = s >= arc_.back() - 1e-9 && !goal_.contains(predicted.x, predicted.y);
  if (off || used_up) {
    const std::string why =
        off ? "the robot is " + std::to_string(cross) + " m and " + std::to_string(heading) + " rad off the plan"
            : "the plan is used up " + std::to_string(std::hypot(predicted.x - goal_.x, predicted.y - goal_.y)) +
                  " m from the goal, outside its region";
    TrackerDecision r = resolve(predicted, why);
    if (r.action != TrackerAction::kFailed) {
      failed_resolves_ = 0;
      return finish(r);
    }
    // No plan from this pose (e.g. every stride from it collides): the plan followed so far is
    // still clear, so keep steering back toward it, for at most stall_strides strides in a row.
    if (++failed_resolves_ <= params_.stall_strides) {
      const std::string why = r.message;
      r = track(predicted, s, cross, heading);
      r.message = why + "; still correcting toward the plan";
    }
    return finish(r);
  }
  failed_resolves_ = 0;
  return finish(track(predicted, s, cross, heading));
}

}  // namespace sbmpo_planner

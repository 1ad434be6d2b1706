#include "sbmpo_planner/stride_model_adapter.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <vector>

namespace sbmpo_planner {
namespace {

using stride_model::StrideMlp;

double logistic(double z) { return 1.0 / (1.0 + std::exp(-z)); }

struct Interval {
  double lo, hi;
};

/// Bounds of the four raw outputs over the control box [f0, f1] x [d0, d1].
std::array<Interval, 4> outputBounds(const stride_model::StrideModel& m, double f0, double f1, double d0, double d1) {
  const StrideMlp& net = m.network();
  const auto& in = m.inputNormalization();
  const auto& out = m.outputNormalization();
  Eigen::Vector2d lo((f0 - in.offset(0)) / in.scale(0), (d0 - in.offset(1)) / in.scale(1));
  Eigen::Vector2d hi((f1 - in.offset(0)) / in.scale(0), (d1 - in.offset(1)) / in.scale(1));
  const Eigen::Vector2d c1 = 0.5 * (lo + hi), r1 = 0.5 * (hi - lo).cwiseAbs();
  const Eigen::Matrix<double, StrideMlp::kHidden1, 1> z1c = net.w1() * c1 + net.b1();
  const Eigen::Matrix<double, StrideMlp::kHidden1, 1> z1r = net.w1().cwiseAbs() * r1;
  Eigen::Matrix<double, StrideMlp::kHidden1, 1> h1lo, h1hi;
  for (int i = 0; i < StrideMlp::kHidden1; ++i) {
    h1lo(i) = logistic(z1c(i) - z1r(i));
    h1hi(i) = logistic(z1c(i) + z1r(i));
  }
  const auto c2 = (0.5 * (h1lo + h1hi)).eval();
  const auto r2 = (0.5 * (h1hi - h1lo)).eval();
  const Eigen::Matrix<double, StrideMlp::kHidden2, 1> z2c = net.w2() * c2 + net.b2();
  const Eigen::Matrix<double, StrideMlp::kHidden2, 1> z2r = net.w2().cwiseAbs() * r2;
  Eigen::Matrix<double, StrideMlp::kHidden2, 1> h2lo, h2hi;
  for (int i = 0; i < StrideMlp::kHidden2; ++i) {
    h2lo(i) = logistic(z2c(i) - z2r(i));
    h2hi(i) = logistic(z2c(i) + z2r(i));
  }
  const auto c3 = (0.5 * (h2lo + h2hi)).eval();
  const auto r3 = (0.5 * (h2hi - h2lo)).eval();
  const Eigen::Vector4d yc = net.w3() * c3 + net.b3();
  const Eigen::Vector4d yr = net.w3().cwiseAbs() * r3;
  std::array<Interval, 4> result;
  for (int k = 0; k < 4; ++k) {
    const double a = (yc(k) - yr(k)) * out.scale(k) + out.offset(k);
    const double b = (yc(k) + yr(k)) * out.scale(k) + out.offset(k);
    result[static_cast<size_t>(k)] = {std::min(a, b), std::max(a, b)};
  }
  return result;
}

}  // namespace

StrideModelAdapter::StrideModelAdapter(stride_model::StrideModel model, std::string file, Propagation propagation)
    : Model(propagation), model_(std::move(model)), file_(std::move(file)) {
  const stride_model::ControlDomain& d = model_.domain();
  domain_ = {d.f_min, d.f_max, d.dy_min, d.dy_max};
}

Status StrideModelAdapter::load(const std::string& file, Propagation propagation,
                                std::shared_ptr<const StrideModelAdapter>* out) {
  stride_model::StrideModel m;
  const Status s = stride_model::StrideModel::load(file, &m);
  if (!s.ok()) return s;
  if (m.domain().gait != llama_world::Gait::kTrot) {  // its second input is not DY
    return Status::failure(file + " is a model of the " + llama_world::gaitName(m.domain().gait) +
                           "; the planner plans with the trot's model (docs/gaits.md)");
  }
  *out = std::make_shared<StrideModelAdapter>(std::move(m), file, propagation);
  return Status::success();
}

Prediction StrideModelAdapter::predict(const GaitCommand& u) const {
  const stride_model::Prediction p = model_.predict(u.f, u.dy);
  return {p.omega, p.vx, p.vy, p.power};
}

std::string StrideModelAdapter::describe() const {
  const auto& meta = model_.metadata();
  return "stride model " + file_ + " (source: " + (meta.source.empty() ? "unknown" : meta.source) + ")";
}

double StrideModelAdapter::energyPerMetreLowerBound() const {
  if (bound_ >= 0.0) return bound_;
  struct Box {
    double f0, f1, d0, d1, lower;
    bool operator<(const Box& o) const { return lower > o.lower; }  // min-heap on the bound
  };
  auto boxLower = [this](double f0, double f1, double d0, double d1) {
    const auto b = outputBounds(model_, f0, f1, d0, d1);
    const Interval vx = b[static_cast<size_t>(stride_model::Output::kVx)];
    const Interval vy = b[static_cast<size_t>(stride_model::Output::kVy)];
    const Interval p = b[static_cast<size_t>(stride_model::Output::kPower)];
    const double vmax =
        std::hypot(std::max(std::abs(vx.lo), std::abs(vx.hi)), std::max(std::abs(vy.lo), std::abs(vy.hi)));
    if (p.lo <= 0.0) return 0.0;
    return vmax > 0.0 ? p.lo / vmax : std::numeric_limits<double>::infinity();
  };
  auto centreValue = [this](double f0, double f1, double d0, double d1) {
    const Prediction p = predict({0.5 * (f0 + f1), 0.5 * (d0 + d1)});
    return p.power / std::max(p.speed(), 1e-12);
  };
  std::priority_queue<Box> queue;
  const ControlDomain& d = domain_;
  constexpr int kStart = 16;  // an initial 16 x 16 partition
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kStart; ++i) {
    for (int j = 0; j < kStart; ++j) {
      const double f0 = d.f_min + (d.f_max - d.f_min) * i / kStart,
                   f1 = d.f_min + (d.f_max - d.f_min) * (i + 1) / kStart;
      const double d0 = d.dy_min + (d.dy_max - d.dy_min) * j / kStart,
                   d1 = d.dy_min + (d.dy_max - d.dy_min) * (j + 1) / kStart;
      queue.push({f0, f1, d0, d1, boxLower(f0, f1, d0, d1)});
      best = std::min(best, centreValue(f0, f1, d0, d1));
    }
  }
  double lower = 0.0;
  for (int iter = 0; iter < 200000 && !queue.empty(); ++iter) {
    const Box b = queue.top();
    queue.pop();
    lower = b.lower;
    if (best - b.lower <= 5e-4 * best) break;
    // Split the longer side in normalised units.
    const bool split_f = (b.f1 - b.f0) / (d.f_max - d.f_min) >= (b.d1 - b.d0) / (d.dy_max - d.dy_min);
    Box c1 = b, c2 = b;
    if (split_f) {
      c1.f1 = c2.f0 = 0.5 * (b.f0 + b.f1);
    } else {
      c1.d1 = c2.d0 = 0.5 * (b.d0 + b.d1);
    }
    for (Box* c : {&c1, &c2}) {
      c->lower = std::max(b.lower, boxLower(c->f0, c->f1, c->d0, c->d1));
      best = std::min(best, centreValue(c->f0, c->f1, c->d0, c->d1));
      queue.push(*c);
    }
    lower = queue.top().lower;
  }
  // The network runtime and this bound evaluate the logistic differently (to ~1e-15 relative).
  bound_ = std::max(0.0, lower * (1.0 - 1e-9));
  return bound_;
}

std::string defaultStrideModelFile() { return stride_model::defaultModelFile(); }

}  // namespace sbmpo_planner

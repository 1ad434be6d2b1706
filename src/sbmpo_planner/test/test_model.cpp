#include <gtest/gtest.h>

#include <random>

#include "sbmpo_planner/cost.h"
#include "sbmpo_planner/model.h"

namespace sbmpo_planner {
namespace {

TEST(Model, PropagationIsEq6To8WithTheNewHeading) {
  AnalyticModel m;
  const Pose2D s{1.0, 2.0, 0.3};
  const GaitCommand u{4.0, 0.05};
  const Prediction p = m.predict(u);
  const Stride st = m.propagate(s, u);
  const double t = 0.25;
  const double th = 0.3 + p.omega * t;  // Eq. 6
  EXPECT_NEAR(st.end.yaw, th, 1e-12);
  EXPECT_NEAR(st.end.x, 1.0 + (p.vx * std::cos(th) - p.vy * std::sin(th)) * t, 1e-12);  // Eq. 7
  EXPECT_NEAR(st.end.y, 2.0 + (p.vx * std::sin(th) + p.vy * std::cos(th)) * t, 1e-12);  // Eq. 8
  EXPECT_DOUBLE_EQ(st.duration, t);
  EXPECT_NEAR(st.energy, p.power * t, 1e-9);  // Eq. 1 term
  EXPECT_NEAR(st.length, std::hypot(p.vx, p.vy) * t, 1e-12);
  // Analytic values of the test model.
  EXPECT_NEAR(p.vx, 0.33 * 4.0 * (1.0 - 8.0 * 0.0025), 1e-12);
  EXPECT_NEAR(p.omega, 1.5 * 4.0 * 0.05, 1e-12);
  EXPECT_NEAR(p.power, 400.0 + 30.0 * 16.0 + 3000.0 * 4.0 * 0.0025, 1e-9);
}

TEST(Model, ArcPropagationMatchesNumericalIntegration) {
  AnalyticModel m({}, Propagation::kArc);
  const Pose2D s{0.5, -1.0, 2.9};
  for (const GaitCommand u : {GaitCommand{2.5, 0.12}, GaitCommand{4.74, -0.07}, GaitCommand{3.3, 0.0}}) {
    const Prediction p = m.predict(u);
    const Stride st = m.propagate(s, u);
    // Constant body twist, RK4-free: tiny Euler steps of the exact heading.
    const int n = 20000;
    const double dt = (1.0 / u.f) / n;
    double x = s.x, y = s.y, th = s.yaw;
    for (int i = 0; i < n; ++i) {
      const double mid = th + 0.5 * p.omega * dt;
      x += (p.vx * std::cos(mid) - p.vy * std::sin(mid)) * dt;
      y += (p.vx * std::sin(mid) + p.vy * std::cos(mid)) * dt;
      th += p.omega * dt;
    }
    EXPECT_NEAR(st.end.x, x, 1e-9);
    EXPECT_NEAR(st.end.y, y, 1e-9);
    EXPECT_NEAR(st.end.yaw, wrapAngle(th), 1e-10);  // 20000 summed steps
    EXPECT_NEAR(st.length, std::hypot(p.vx, p.vy) / u.f, 1e-12);
  }
}

TEST(Model, StrideOffsetRunsFromZeroToTheEndPose) {
  AnalyticModel m;
  const GaitCommand u{3.0, -0.1};
  const Prediction p = m.predict(u);
  for (Propagation mode : {Propagation::kPaper, Propagation::kArc}) {
    EXPECT_NEAR(strideOffset(p, 1.0 / 3.0, 0.0, mode).norm(), 0.0, 1e-15);
    const Eigen::Vector3d half = strideOffset(p, 1.0 / 3.0, 0.5, mode);
    EXPECT_NEAR(half.z(), 0.5 * p.omega / 3.0, 1e-12);
  }
  const Stride st = m.propagate(Pose2D{}, u);
  const Eigen::Vector3d end = strideOffset(p, 1.0 / 3.0, 1.0, Propagation::kPaper);
  EXPECT_NEAR(end.x(), st.end.x, 1e-12);
  EXPECT_NEAR(end.y(), st.end.y, 1e-12);
}

TEST(Model, EnergyPerMetreBoundIsBelowEveryControlAndTight) {
  AnalyticModel m;
  const double bound = m.energyPerMetreLowerBound();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> uf(2.5, 4.74), ud(-0.12, 0.12);
  double sampled_min = 1e300;
  for (int i = 0; i < 200000; ++i) {
    const Prediction p = m.predict({uf(rng), ud(rng)});
    const double e = p.power / p.speed();
    EXPECT_GE(e, bound);
    sampled_min = std::min(sampled_min, e);
  }
  // The analytic minimum: P / v = (p0 / f + p1 f) / a at dy = 0, least at f = sqrt(p0 / p1).
  const double exact = 2.0 * std::sqrt(400.0 * 30.0) / 0.33;
  EXPECT_LE(bound, exact);
  EXPECT_GT(bound, 0.99 * exact);  // the margin costs well under 1 %
  EXPECT_NEAR(sampled_min, exact, 1e-3 * exact);
}

TEST(CostFunction, EnergyAndDistanceTermsAndBounds) {
  AnalyticModel m;
  const Stride st = m.propagate(Pose2D{}, {3.0, 0.02});
  EnergyCost e;
  DistanceCost d;
  EXPECT_DOUBLE_EQ(e.stepCost(st), st.energy);
  EXPECT_DOUBLE_EQ(d.stepCost(st), st.length);
  EXPECT_DOUBLE_EQ(d.costPerMetreLowerBound(m), 1.0);
  EXPECT_LE(e.costPerMetreLowerBound(m) * std::hypot(st.end.x, st.end.y), st.energy);
  EXPECT_EQ(makeCostFunction(CostKind::kEnergy)->name(), "energy");
  EXPECT_EQ(makeCostFunction(CostKind::kDistance)->name(), "distance");
}

TEST(GoalRegionHeuristic, DistanceToTheDiscTimesTheBound) {
  GoalRegionHeuristic h({3.0, 4.0, 1.0}, 2.0);
  EXPECT_DOUBLE_EQ(h.costToGo({0.0, 0.0, 0.0}), 2.0 * (5.0 - 1.0));
  EXPECT_DOUBLE_EQ(h.costToGo({3.5, 4.0, 0.0}), 0.0);
}

TEST(GoalRegionHeuristic, BelowAgreesWithCostToGoAwayFromTies) {
  // below(s, t) is costToGo(s) < t without the square root; it may say true within a relative 1e-12
  // of a tie, never false where costToGo(s) < t.
  for (const double w : {0.0, 1.0, 729.5}) {
    const GoalRegionHeuristic h({3.0, 4.0, 0.5}, w);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> pos(-20.0, 20.0), room(0.0, 30.0 * std::max(w, 1.0));
    int ties = 0;
    for (int i = 0; i < 20000; ++i) {
      const Pose2D s{pos(rng), pos(rng), 0.0};
      const double t = i % 2 ? room(rng) : h.costToGo(s) * (1.0 + ((i / 2) % 2 ? 1e-15 : -1e-15)) + 1e-300;
      const double c = h.costToGo(s);
      if (c < t) {
        EXPECT_TRUE(h.below(s, t)) << w << " " << s.x << " " << s.y << " " << t;
      } else if (c > t * (1.0 + 1e-9)) {
        EXPECT_FALSE(h.below(s, t)) << w << " " << s.x << " " << s.y << " " << t;
      } else {
        ++ties;
      }
    }
    if (w > 0.0) {
      EXPECT_GT(ties, 0);  // the near-ties were exercised
    }
  }
}

TEST(ControlDomain, Validates) {
  EXPECT_TRUE(ControlDomain().validate().ok());
  ControlDomain d;
  d.f_min = 0.0;
  EXPECT_FALSE(d.validate().ok());
  d = ControlDomain();
  d.dy_max = d.dy_min;
  EXPECT_FALSE(d.validate().ok());
  EXPECT_NEAR(wrapAngle(3.0 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(-M_PI), M_PI, 1e-12);
}

}  // namespace
}  // namespace sbmpo_planner

#include <gtest/gtest.h>

#include <set>

#include "sbmpo_planner/sampler.h"

namespace sbmpo_planner {
namespace {

TEST(RadicalInverse, VanDerCorputValues) {
  EXPECT_DOUBLE_EQ(radicalInverse(0, 2), 0.0);
  EXPECT_DOUBLE_EQ(radicalInverse(1, 2), 0.5);
  EXPECT_DOUBLE_EQ(radicalInverse(2, 2), 0.25);
  EXPECT_DOUBLE_EQ(radicalInverse(3, 2), 0.75);
  EXPECT_DOUBLE_EQ(radicalInverse(6, 2), 0.375);
  EXPECT_NEAR(radicalInverse(1, 3), 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(radicalInverse(2, 3), 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(radicalInverse(3, 3), 1.0 / 9.0, 1e-15);
  EXPECT_NEAR(radicalInverse(5, 3), 2.0 / 3.0 + 1.0 / 9.0, 1e-15);
}

TEST(HaltonSampler, FirstPointsScaledToTheDomain) {
  const ControlDomain d;
  HaltonSampler s(d, 4);
  std::vector<GaitCommand> u;
  s.sample(123, &u);
  ASSERT_EQ(u.size(), 4u);
  EXPECT_TRUE(s.fixedSet());
  EXPECT_NEAR(u[0].f, d.f_min + 0.5 * (d.f_max - d.f_min), 1e-12);
  EXPECT_NEAR(u[0].dy, d.dy_min + (1.0 / 3.0) * (d.dy_max - d.dy_min), 1e-12);
  EXPECT_NEAR(u[1].f, d.f_min + 0.25 * (d.f_max - d.f_min), 1e-12);
  EXPECT_NEAR(u[2].dy, d.dy_min + (1.0 / 9.0) * (d.dy_max - d.dy_min), 1e-12);
  std::vector<GaitCommand> again;
  s.sample(7, &again);  // same set for every node
  for (size_t i = 0; i < u.size(); ++i) EXPECT_EQ(u[i].f, again[i].f);
  HaltonSampler skipped(d, 4, 1);
  skipped.sample(0, &again);
  EXPECT_EQ(again[0].f, u[1].f);
}

TEST(GridSampler, CoversCornersAndStraightStrides) {
  const ControlDomain d;
  GridSampler s(d, 12);
  std::vector<GaitCommand> u;
  s.sample(0, &u);
  EXPECT_EQ(static_cast<int>(u.size()), s.samplesPerExpansion());
  EXPECT_EQ(u.size(), 15u);  // 3 frequencies x 5 turn gains (odd, so DY = 0 is present)
  std::set<double> fs, dys;
  for (const GaitCommand& c : u) {
    EXPECT_TRUE(d.contains(c));
    fs.insert(c.f);
    dys.insert(c.dy);
  }
  EXPECT_EQ(fs.size(), 3u);
  EXPECT_EQ(dys.size(), 5u);
  EXPECT_EQ(*fs.begin(), d.f_min);
  EXPECT_EQ(*fs.rbegin(), d.f_max);
  EXPECT_TRUE(dys.count(0.0));
}

TEST(RandomSampler, SeededPerNodeAndOrderIndependent) {
  const ControlDomain d;
  RandomSampler a(d, 10, 42), b(d, 10, 42), c(d, 10, 43);
  std::vector<GaitCommand> a1, a2, b2, b1, c1;
  a.sample(1, &a1);
  a.sample(2, &a2);
  b.sample(2, &b2);  // other order
  b.sample(1, &b1);
  c.sample(1, &c1);
  ASSERT_EQ(a1.size(), 10u);
  for (size_t i = 0; i < a1.size(); ++i) {
    EXPECT_TRUE(d.contains(a1[i]));
    EXPECT_EQ(a1[i].f, b1[i].f);
    EXPECT_EQ(a1[i].dy, b1[i].dy);
    EXPECT_EQ(a2[i].f, b2[i].f);
  }
  EXPECT_NE(a1[0].f, a2[0].f);
  EXPECT_NE(a1[0].f, c1[0].f);
  EXPECT_FALSE(a.fixedSet());
}

TEST(TurnSampler, EvenlySpacedTurnsAtOneFrequencyTheSameForEveryNode) {
  ControlDomain d;
  d.dy_min = -0.1;
  d.dy_max = 0.1;
  TurnSampler t(d, 5, 4.2);
  std::vector<GaitCommand> a, b;
  t.sample(1, &a);
  t.sample(77, &b);
  ASSERT_EQ(a.size(), 5u);
  const double expected[] = {-0.1, -0.05, 0.0, 0.05, 0.1};
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].f, 4.2);
    EXPECT_NEAR(a[i].dy, expected[i], 1e-15);
    EXPECT_EQ(a[i].dy, b[i].dy);
    EXPECT_TRUE(d.contains(a[i]));
  }
  EXPECT_EQ(a[2].dy, 0.0);  // odd counts hold the straight stride exactly
  EXPECT_TRUE(t.fixedSet());
  EXPECT_EQ(t.samplesPerExpansion(), 5);
  EXPECT_EQ(t.name(), "turns");
  TurnSampler one(d, 1, 3.0);
  one.sample(0, &a);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].dy, 0.0);
}

TEST(MakeSampler, RejectsUnknownKindAndEmptySets) {
  std::unique_ptr<Sampler> s;
  SamplerKind kind;
  EXPECT_EQ(parseSamplerKind("sobol", &kind).error,
            "sampler must be 'halton', 'grid', 'random' or 'turns', got 'sobol'");
  EXPECT_FALSE(makeSampler(SamplerKind::kHalton, ControlDomain(), 0, 0, &s).ok());
  ASSERT_TRUE(makeSampler(SamplerKind::kRandom, ControlDomain(), 5, 1, &s).ok());
  EXPECT_EQ(s->name(), "random");
  // The turns sampler needs a frequency inside the domain.
  const Status outside = makeSampler(SamplerKind::kTurns, ControlDomain(), 5, 0, &s, 5.0);
  EXPECT_NE(outside.error.find("frequency 5 Hz"), std::string::npos) << outside.error;
  EXPECT_FALSE(makeSampler(SamplerKind::kTurns, ControlDomain(), 5, 0, &s).ok());  // none given
  ASSERT_TRUE(makeSampler(SamplerKind::kTurns, ControlDomain(), 5, 0, &s, 4.0).ok());
  EXPECT_EQ(s->name(), "turns");
}

}  // namespace
}  // namespace sbmpo_planner

// Gait parameters: Table II defaults, the gait file, bad input, the command domain.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "llama_controller/gait_params.h"

namespace llama_controller {
namespace {

/// Writes a gait file from the defaults and Table II bounds, with some entries
/// replaced verbatim (an empty replacement drops the key).
std::string writeGaitFile(const std::string& name, const std::map<std::string, std::string>& replace,
                          const std::string& extra = "") {
  const std::string path = ::testing::TempDir() + "/" + name + ".yaml";
  std::ofstream out(path);
  const GaitParams defaults;
  for (const GaitParamInfo& info : gaitParamTable()) {
    auto it = replace.find(info.key);
    if (it == replace.end()) {
      out << info.key << ": {value: " << defaults.*info.member << ", min: " << info.bounds.min
          << ", max: " << info.bounds.max << "}\n";
    } else if (!it->second.empty()) {
      out << info.key << ": " << it->second << "\n";
    }
  }
  out << extra;
  return path;
}

bool mentions(const Status& s, const std::string& word) { return s.error.find(word) != std::string::npos; }

TEST(GaitParamsTest, DefaultsAreTableII) {
  const GaitParams p;
  EXPECT_TRUE(p.validate().ok());
  EXPECT_EQ(p.stroke_length, 0.156);
  EXPECT_EQ(p.nominal_leg_length, 0.40);
  EXPECT_EQ(p.flight_offset, 0.169);
  EXPECT_EQ(p.frequency, 4.74);
  EXPECT_EQ(p.duty_cycle, 0.40);
  EXPECT_EQ(p.k_r, 16000.0);
  EXPECT_EQ(p.k_phi, 695.0);
  EXPECT_EQ(p.k_psi, 500.0);
  EXPECT_EQ(p.b_r, 500.0);
  EXPECT_EQ(p.b_phi, 13.25);
  EXPECT_EQ(p.b_psi, 49.8);
  EXPECT_EQ(p.dy, 0.0);
  int optimised = 0;
  for (const GaitParamInfo& info : gaitParamTable()) optimised += info.optimised;
  EXPECT_EQ(optimised, 11);
}

TEST(GaitParamsTest, InstalledFileHoldsTableIIValuesAndBounds) {
  GaitParams p;
  p.k_r = 1.0;  // must be overwritten
  GaitBounds bounds;
  const Status s = loadGaitParams(defaultGaitFile(), &p, &bounds);
  ASSERT_TRUE(s.ok()) << s.error;
  const GaitParams defaults;
  for (int i = 0; i < kNumGaitParams; ++i) {
    const GaitParamInfo& info = gaitParamTable()[i];
    EXPECT_DOUBLE_EQ(p.*info.member, defaults.*info.member) << info.key;
    EXPECT_DOUBLE_EQ(bounds[i].min, info.bounds.min) << info.key;
    EXPECT_DOUBLE_EQ(bounds[i].max, info.bounds.max) << info.key;
  }
}

TEST(GaitParamsTest, TheInstalledEq5OptimumLoadsAsTheOpenLoopTrotItWasFoundWith) {
  const std::string dir = defaultGaitFile().substr(0, defaultGaitFile().rfind('/'));
  GaitParams p;
  const Status s = loadGaitParams(dir + "/gait_eq5_optimum.yaml", &p);
  ASSERT_TRUE(s.ok()) << s.error;
  EXPECT_GT(p.frequency, 9.0);
  EXPECT_EQ(p.lateral_velocity_gain, 0.0);
  EXPECT_EQ(p.attitude_gain, 0.0);
  EXPECT_EQ(p.attitude_damping, 0.0);
  EXPECT_EQ(p.inner_stroke_gain, 0.0);
}

TEST(GaitParamsTest, ValueOutsideItsBoundIsRejectedNamingTheKey) {
  for (const GaitParamInfo& info : gaitParamTable()) {
    const double span = info.bounds.max - info.bounds.min;
    for (double value : {info.bounds.max + 0.1 * span, info.bounds.min - 0.1 * span}) {
      std::ostringstream entry;
      entry << "{value: " << value << ", min: " << info.bounds.min << ", max: " << info.bounds.max << "}";
      GaitParams p;
      p.b_r = 777.0;
      const Status s = loadGaitParams(writeGaitFile("out_of_bound", {{info.key, entry.str()}}), &p);
      EXPECT_FALSE(s.ok()) << info.key << " = " << value;
      EXPECT_TRUE(mentions(s, info.key)) << s.error;
      EXPECT_EQ(p.b_r, 777.0) << "unchanged on failure";
    }
  }
}

TEST(GaitParamsTest, NaNIsRejectedNamingTheKey) {
  for (const GaitParamInfo& info : gaitParamTable()) {
    GaitParams p;
    const Status s = loadGaitParams(writeGaitFile("nan", {{info.key, "{value: .nan, min: 0, max: 1}"}}), &p);
    EXPECT_FALSE(s.ok()) << info.key;
    EXPECT_TRUE(mentions(s, info.key)) << s.error;
    EXPECT_TRUE(mentions(s, "finite")) << s.error;
  }
}

TEST(GaitParamsTest, StructuralErrorsNameTheKey) {
  GaitParams p;
  Status s = loadGaitParams(writeGaitFile("unknown", {}, "stroke_lenght: {value: 0.1, min: 0, max: 1}\n"), &p);
  EXPECT_TRUE(mentions(s, "unknown key 'stroke_lenght'")) << s.error;
  s = loadGaitParams(writeGaitFile("missing", {{"b_psi", ""}}), &p);
  EXPECT_TRUE(mentions(s, "missing key 'b_psi'")) << s.error;
  s = loadGaitParams(writeGaitFile("no_max", {{"k_phi", "{value: 695, min: 100}"}}), &p);
  EXPECT_TRUE(mentions(s, "k_phi")) << s.error;
  EXPECT_TRUE(mentions(s, "max")) << s.error;
  s = loadGaitParams(writeGaitFile("extra_sub", {{"k_phi", "{value: 695, min: 100, max: 1000, step: 1}"}}), &p);
  EXPECT_TRUE(mentions(s, "k_phi")) << s.error;
  EXPECT_TRUE(mentions(s, "step")) << s.error;
  s = loadGaitParams(writeGaitFile("wrong_type", {{"duty_cycle", "{value: forty, min: 0.3, max: 0.7}"}}), &p);
  EXPECT_TRUE(mentions(s, "duty_cycle")) << s.error;
  s = loadGaitParams(writeGaitFile("scalar", {{"frequency", "4.74"}}), &p);
  EXPECT_TRUE(mentions(s, "frequency")) << s.error;
  s = loadGaitParams(writeGaitFile("wide", {{"k_r", "{value: 16000, min: 5000, max: 20000}"}}), &p);
  EXPECT_TRUE(mentions(s, "k_r")) << s.error;
  EXPECT_TRUE(mentions(s, "exceed")) << s.error;
  s = loadGaitParams(writeGaitFile("inverted", {{"b_r", "{value: 600, min: 700, max: 600}"}}), &p);
  EXPECT_TRUE(mentions(s, "b_r")) << s.error;
  s = loadGaitParams("/nonexistent/gait.yaml", &p);
  EXPECT_TRUE(mentions(s, "/nonexistent/gait.yaml")) << s.error;
}

TEST(GaitParamsTest, NarrowedBoundsAreKeptAndEnforced) {
  GaitParams p;
  GaitBounds bounds;
  Status s = loadGaitParams(writeGaitFile("narrow", {{"frequency", "{value: 4.0, min: 3.0, max: 5.0}"}}), &p, &bounds);
  ASSERT_TRUE(s.ok()) << s.error;
  EXPECT_EQ(p.frequency, 4.0);
  EXPECT_EQ(bounds[3].min, 3.0);
  s = loadGaitParams(writeGaitFile("narrow_out", {{"frequency", "{value: 6.0, min: 3.0, max: 5.0}"}}), &p);
  EXPECT_TRUE(mentions(s, "frequency")) << s.error;
}

TEST(GaitParamsTest, SavedFileLoadsBackBitIdentical) {
  // Values with long expansions, narrowed bounds and a comment header.
  GaitParams p;
  p.stroke_length = 0.05 + 0.1 / 3.0;
  p.k_phi = 2000.0 / 3.0;
  p.b_phi = std::nextafter(13.25, 14.0);
  p.dy = -0.07;
  GaitBounds bounds = defaultGaitBounds();
  bounds[3] = {2.0, 6.0};
  const std::string path = ::testing::TempDir() + "/saved_gait.yaml";
  Status s = saveGaitParams(path, p, bounds, "written by a test\nsecond line");
  ASSERT_TRUE(s.ok()) << s.error;
  GaitParams q;
  GaitBounds read;
  s = loadGaitParams(path, &q, &read);
  ASSERT_TRUE(s.ok()) << s.error;
  for (int i = 0; i < kNumGaitParams; ++i) {
    const GaitParamInfo& info = gaitParamTable()[i];
    EXPECT_EQ(q.*info.member, p.*info.member) << info.key;
    EXPECT_EQ(read[i].min, bounds[i].min) << info.key;
    EXPECT_EQ(read[i].max, bounds[i].max) << info.key;
  }
  std::ifstream in(path);
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, "# written by a test");
}

TEST(GaitParamsTest, SavingAValueOutsideItsBoundFailsNamingTheKey) {
  GaitParams p;
  p.duty_cycle = 0.9;
  const Status s = saveGaitParams(::testing::TempDir() + "/bad_gait.yaml", p, defaultGaitBounds());
  EXPECT_TRUE(mentions(s, "duty_cycle")) << s.error;
  EXPECT_FALSE(saveGaitParams("/nonexistent/dir/gait.yaml", GaitParams(), defaultGaitBounds()).ok());
}

TEST(GaitParamsTest, ValidateNamesTheOffendingField) {
  for (const GaitParamInfo& info : gaitParamTable()) {
    GaitParams p;
    p.*info.member = info.bounds.max + 1.0;
    Status s = p.validate();
    EXPECT_TRUE(mentions(s, info.key)) << s.error;
    p.*info.member = std::nan("");
    s = p.validate();
    EXPECT_TRUE(mentions(s, info.key)) << s.error;
  }
}

TEST(ControlDomainTest, ClampReportsWhatItClamped) {
  std::string warning = "stale";
  GaitCommand c = clampToDomain({3.5, 0.05}, &warning);
  EXPECT_EQ(c.f, 3.5);
  EXPECT_EQ(c.dy, 0.05);
  EXPECT_TRUE(warning.empty()) << warning;

  c = clampToDomain({6.0, 0.05}, &warning);
  EXPECT_EQ(c.f, kControlDomain.frequency.max);
  EXPECT_EQ(c.dy, 0.05);
  EXPECT_NE(warning.find("f 6"), std::string::npos) << warning;
  EXPECT_EQ(warning.find("dy"), std::string::npos) << warning;

  c = clampToDomain({1.0, -0.3}, &warning);
  EXPECT_EQ(c.f, kControlDomain.frequency.min);
  EXPECT_EQ(c.dy, kControlDomain.dy.min);
  EXPECT_NE(warning.find("f 1"), std::string::npos) << warning;
  EXPECT_NE(warning.find("dy -0.3"), std::string::npos) << warning;

  c = clampToDomain({std::nan(""), std::numeric_limits<double>::infinity()}, &warning);
  EXPECT_EQ(c.f, GaitCommand().f);
  EXPECT_EQ(c.dy, kControlDomain.dy.max);
  EXPECT_NE(warning.find("f nan"), std::string::npos) << warning;

  c = clampToDomain({2.5, 0.12}, nullptr);  // the domain is closed
  EXPECT_EQ(c.f, 2.5);
  EXPECT_EQ(c.dy, 0.12);
}

TEST(ControlDomainTest, CheckRejectsOutsideNamingTheComponent) {
  EXPECT_TRUE(checkInDomain({4.74, -0.12}).ok());
  EXPECT_TRUE(mentions(checkInDomain({2.4, 0.0}), "f = 2.4"));
  EXPECT_TRUE(mentions(checkInDomain({3.0, 0.13}), "dy = 0.13"));
  EXPECT_TRUE(mentions(checkInDomain({3.0, std::nan("")}), "dy"));
}

TEST(ControlDomainTest, EachGaitHasItsOwnParameterAndTheOthersMustBeZero) {
  EXPECT_TRUE(checkInDomain(GaitCommand::turn(4.74, -0.3)).ok());
  EXPECT_TRUE(checkInDomain(GaitCommand::sidestep(2.5, 0.08)).ok());
  EXPECT_TRUE(mentions(checkInDomain(GaitCommand::turn(3.0, 0.31)), "yaw = 0.31"));
  EXPECT_TRUE(mentions(checkInDomain(GaitCommand::sidestep(3.0, -0.09)), "lateral = -0.09"));
  EXPECT_TRUE(mentions(checkInDomain(GaitCommand::sidestep(2.0, 0.05)), "f = 2"));
  GaitCommand mixed = GaitCommand::turn(3.0, 0.2);
  mixed.dy = 0.05;
  EXPECT_TRUE(mentions(checkInDomain(mixed), "dy is not a parameter of the turn"));
  GaitCommand unknown;
  unknown.gait = static_cast<Gait>(7);
  EXPECT_TRUE(mentions(checkInDomain(unknown), "gait 7 is not a gait"));
  EXPECT_STREQ(gaitParameter(Gait::kTrot).key, "dy");
  EXPECT_STREQ(gaitParameter(Gait::kTurn).key, "yaw");
  EXPECT_STREQ(gaitParameter(Gait::kSidestep).key, "lateral");
}

TEST(ControlDomainTest, ClampKeepsTheGaitClampsItsParameterAndClearsTheOthers) {
  std::string warning;
  GaitCommand c = clampToDomain(GaitCommand::turn(5.0, -0.5), &warning);
  EXPECT_EQ(c, GaitCommand::turn(kControlDomain.frequency.max, kControlDomain.yaw.min));
  EXPECT_NE(warning.find("yaw -0.5"), std::string::npos) << warning;

  GaitCommand mixed = GaitCommand::sidestep(3.0, 0.05);
  mixed.yaw = 0.1;
  c = clampToDomain(mixed, &warning);
  EXPECT_EQ(c, GaitCommand::sidestep(3.0, 0.05));
  EXPECT_NE(warning.find("yaw is not a parameter of the sidestep, using 0"), std::string::npos) << warning;

  GaitCommand unknown = GaitCommand::trot(3.0, 0.1);
  unknown.gait = static_cast<Gait>(200);
  c = clampToDomain(unknown, &warning);
  EXPECT_EQ(c, GaitCommand::trot(3.0, 0.1));
  EXPECT_NE(warning.find("gait 200 is not a gait, using the trot"), std::string::npos) << warning;

  c = clampToDomain(GaitCommand::sidestep(3.0, std::nan("")), &warning);
  EXPECT_EQ(c, GaitCommand::sidestep(3.0, 0.0));
  EXPECT_NE(warning.find("lateral nan"), std::string::npos) << warning;
}

TEST(GaitNames, RoundTripAndRejectUnknownNames) {
  for (int i = 0; i < llama_world::kNumGaits; ++i) {
    Gait g = Gait::kTrot;
    ASSERT_TRUE(llama_world::parseGait(llama_world::gaitName(static_cast<Gait>(i)), &g));
    EXPECT_EQ(g, static_cast<Gait>(i));
  }
  Gait g = Gait::kTurn;
  EXPECT_FALSE(llama_world::parseGait("gallop", &g));
  EXPECT_EQ(g, Gait::kTurn);
  EXPECT_STREQ(llama_world::gaitName(static_cast<Gait>(9)), "unknown");
}

}  // namespace
}  // namespace llama_controller

// End-to-end tests of the installed command-line tools (no roscore needed).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "stride_model/ros/stride_bag.h"
#include "stride_model/stride_model.h"
#include "test_helpers.h"

namespace stride_model {
namespace {

struct Output {
  int code = -1;
  std::string out, err;
};

std::string slurp(const std::string& file) {
  std::ifstream is(file);
  std::stringstream ss;
  ss << is.rdbuf();
  return ss.str();
}

/// Runs an installed tool with @p args (a shell fragment).
Output runTool(const std::string& tool, const std::string& args) {
  const std::string out = test::tempPath("stdout"), err = test::tempPath("stderr");
  const std::string cmd = std::string(STRIDE_MODEL_BIN_DIR) + "/" + tool + " " + args + " >" + out + " 2>" + err;
  const int status = std::system(cmd.c_str());
  Output o;
  o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  o.out = slurp(out);
  o.err = slurp(err);
  std::remove(out.c_str());
  std::remove(err.c_str());
  return o;
}

int lineCount(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

TEST(PredictTool, PrintsTheModelsPredictionAsJson) {
  StrideModel model;
  ASSERT_TRUE(StrideModel::load(defaultModelFile(), &model).ok());
  const Output o = runTool("predict", "--json 3.5 -0.05");
  ASSERT_EQ(o.code, 0) << o.err;
  const nlohmann::json j = nlohmann::json::parse(o.out);
  const Prediction p = model.predict(3.5, -0.05);
  EXPECT_EQ(j.at("f").get<double>(), 3.5);
  EXPECT_EQ(j.at("dy").get<double>(), -0.05);
  EXPECT_EQ(j.at("omega_radps").get<double>(), p.omega);
  EXPECT_EQ(j.at("vx_mps").get<double>(), p.vx);
  EXPECT_EQ(j.at("vy_mps").get<double>(), p.vy);
  EXPECT_EQ(j.at("power_W").get<double>(), p.power);
  const Output line = runTool("predict", "4.74 0");
  ASSERT_EQ(line.code, 0);
  EXPECT_NE(line.out.find("power="), std::string::npos);
}

TEST(PredictTool, RefusesOutOfDomainAndBadInputWithOneLine) {
  for (const char* args : {"5.0 0", "-- 3.0 -0.2", "3.0", "abc 0", "--model /nonexistent.json 3 0"}) {
    const Output o = runTool("predict", args);
    EXPECT_NE(o.code, 0) << args;
    EXPECT_EQ(lineCount(o.err), 1) << args << ": " << o.err;
    EXPECT_EQ(o.out, "") << args;
  }
  EXPECT_NE(runTool("predict", "5.0 0").err.find("outside the model's domain"), std::string::npos);
}

TEST(FitTransientsTool, RecoversTheTransitionAndStartEnergiesOfSyntheticRuns) {
  // Strides that spend exactly the default model's energy, plus 100 J per Hz of |df| over the two
  // strides after every change of command and 150 J per Hz of the first stride's f over the two
  // strides after the start-up one: the tool must find both coefficients.
  StrideModel model;
  ASSERT_TRUE(StrideModel::load(defaultModelFile(), &model).ok());
  const std::string dir = test::tempPath("transients");
  ASSERT_EQ(::mkdir(dir.c_str(), 0755), 0);
  const std::string bag = dir + "/strides.bag";
  std::unique_ptr<StrideBagWriter> w;
  ASSERT_TRUE(StrideBagWriter::open(bag, "unit-test", &w).ok());
  const double fs[] = {2.5, 3.0, 3.6, 4.2, 4.74}, dys[] = {-0.1, 0.0, 0.06};
  double stamp = 0.0;
  for (int run = 0; run < 12; ++run) {
    std::vector<std::pair<double, double>> commands;  // (f, dy) per stride, 4 strides each
    for (int c = 0; c < 5; ++c)
      for (int k = 0; k < 4; ++k) commands.emplace_back(fs[(run + 2 * c) % 5], dys[(run + c) % 3]);
    for (std::uint32_t i = 0; i <= commands.size(); ++i) {
      StrideRecord s;
      s.index = i + 1;
      s.startup = i == 0;
      s.strides_since_change = i == 0 ? 0 : (i - 1) % 4;  // every command holds 4 strides
      s.f = i == 0 ? commands[0].first : commands[i - 1].first;
      s.dy = i == 0 ? 0.0 : commands[i - 1].second;
      s.duration = 1.0 / s.f;
      s.energy = model.predict(s.f, s.dy).power * s.duration;
      if (i == 1 || i == 2) s.energy += 0.5 * 150.0 * commands[0].first;
      for (std::size_t j : {static_cast<std::size_t>(i) - 1, static_cast<std::size_t>(i) - 2}) {
        if (j < 1 || j >= commands.size()) continue;
        const auto& a = commands[j - 1];
        const auto& b = commands[j];
        if (a != b) s.energy += 0.5 * 100.0 * std::abs(b.first - a.first);
      }
      s.mean_power = s.energy / s.duration;
      s.start_time = stamp;
      stamp += s.duration;
      ASSERT_TRUE(w->write(s).ok());
    }
  }
  ASSERT_TRUE(w->close().ok());
  const Output o = runTool("fit_transients.py", "--json --bag " + bag);
  ASSERT_EQ(o.code, 0) << o.err;
  const nlohmann::json j = nlohmann::json::parse(o.out);
  EXPECT_EQ(j.at("runs").get<int>(), 12);
  EXPECT_NEAR(j.at("transition_energy_per_hz").get<double>(), 100.0, 1e-3);
  EXPECT_NEAR(j.at("start_energy_per_hz").get<double>(), 150.0, 1e-3);
  EXPECT_EQ(j.at("starts").get<int>(), 12);
  EXPECT_FALSE(j.contains("settling"));
  // By strides since the change: the excess is all in the first two.
  const Output settling = runTool("fit_transients.py", "--json --settling --bag " + bag);
  ASSERT_EQ(settling.code, 0) << settling.err;
  const nlohmann::json sj = nlohmann::json::parse(settling.out).at("settling");
  ASSERT_EQ(sj.size(), 4u);
  for (const auto& b : sj) {
    const int k = b.at("strides_since_change").get<int>();
    EXPECT_EQ(b.at("strides").get<int>(), 12 * 5) << k;
    if (k < 2)
      EXPECT_GT(b.at("mean_W").get<double>(), 50.0) << k;
    else
      EXPECT_NEAR(b.at("mean_W").get<double>(), 0.0, 1e-6) << k;
  }
  const Output bad = runTool("fit_transients.py", "--bag " + dir + "/missing.bag");
  EXPECT_NE(bad.code, 0);
  EXPECT_EQ(lineCount(bad.err), 1) << bad.err;
  // A trot-only bag has no switch of gait to price.
  const Output none = runTool("fit_transients.py", "--gaits --bag " + bag);
  EXPECT_EQ(none.code, 1);
  EXPECT_NE(none.err.find("no switch of gait"), std::string::npos) << none.err;
  std::system(("rm -rf '" + dir + "'").c_str());
}

TEST(FitTransientsTool, PricesEachSwitchOfGaitAgainstTheModelOfTheNewGait) {
  // Strides that cost exactly the installed models' power, plus 300 J on the two strides after each
  // switch from the trot to the turn and 40 J after each switch back: the tool finds those sums.
  StrideModel models[2];
  ASSERT_TRUE(StrideModel::load(defaultModelFile(Gait::kTrot), &models[0]).ok());
  ASSERT_TRUE(StrideModel::load(defaultModelFile(Gait::kTurn), &models[1]).ok());
  const std::string dir = test::tempPath("gait_switches");
  ASSERT_EQ(::mkdir(dir.c_str(), 0755), 0);
  const std::string bag = dir + "/gaits.bag";
  std::unique_ptr<StrideBagWriter> w;
  ASSERT_TRUE(StrideBagWriter::open(bag, "unit-test", &w).ok());
  double stamp = 0.0;
  for (int run = 0; run < 3; ++run) {
    for (std::uint32_t i = 0; i < 40; ++i) {
      const bool turn = (i / 8) % 2 == 1;  // 8 strides of each gait
      StrideRecord s;
      s.index = i + 1;
      s.startup = i == 0;
      s.strides_since_change = i % 8;
      s.f = 3.0 + 0.1 * run;
      s.gait = turn ? Gait::kTurn : Gait::kTrot;
      (turn ? s.yaw : s.dy) = 0.05;
      s.duration = 1.0 / s.f;
      s.energy = models[turn ? 1 : 0].predict(s.f, 0.05).power * s.duration;
      if (i > 0 && i % 8 < 2) s.energy += 0.5 * (turn ? 300.0 : 40.0);
      s.mean_power = s.energy / s.duration;
      s.start_time = stamp;
      stamp += s.duration;
      ASSERT_TRUE(w->write(s).ok());
    }
  }
  ASSERT_TRUE(w->close().ok());
  const Output o = runTool("fit_transients.py", "--gaits --json --bag " + bag);
  ASSERT_EQ(o.code, 0) << o.err;
  const nlohmann::json j = nlohmann::json::parse(o.out);
  EXPECT_EQ(j.at("settle_strides").get<int>(), 5);
  ASSERT_EQ(j.at("gait_switches").size(), 2u);
  for (const auto& p : j.at("gait_switches")) {
    const bool to_turn = p.at("to") == "turn";
    EXPECT_EQ(p.at("from"), to_turn ? "trot" : "turn");
    EXPECT_EQ(p.at("switches").get<int>(), 6);  // two each way per run
    EXPECT_NEAR(p.at("mean_excess_J").get<double>(), to_turn ? 300.0 : 40.0, 1e-6);
  }
  std::system(("rm -rf '" + dir + "'").c_str());
}

}  // namespace
}  // namespace stride_model

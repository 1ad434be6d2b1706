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

TEST(CollectTool, CollectsSimulatedStridesAndResumes) {
  const std::string dir = test::tempPath("simcollect");
  ASSERT_EQ(::mkdir(dir.c_str(), 0755), 0);
  {
    std::ofstream os(dir + "/collect.yaml");
    os << "sweep_f: [4.74]\nsweep_dy_step: 0.12\nsweep_strides: 3\nrandom_runs: 1\nrandom_strides: 4\n"
          "startup_strides: 2\n";
  }
  const std::string bag = dir + "/sim.bag";
  const std::string args = "--jobs 2 --json --keep-parts --config " + dir + "/collect.yaml --out " + bag;
  const Output c = runTool("collect", args);
  ASSERT_EQ(c.code, 0) << c.err;
  const nlohmann::json j = nlohmann::json::parse(c.out);
  EXPECT_EQ(j.at("source").get<std::string>(), "simulation");
  EXPECT_EQ(j.at("runs").get<int>(), 4);
  EXPECT_EQ(j.at("strides").get<int>(), 3 * (2 + 3) + (2 + 4));
  // A second collection into the same parts finds every run recorded.
  const Output again = runTool("collect", args);
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(nlohmann::json::parse(again.out).at("runs_resumed").get<int>(), 4);
  EXPECT_EQ(nlohmann::json::parse(again.out).at("strides").get<int>(), j.at("strides").get<int>());
  const Output bad = runTool("collect", "--jobs 0 --out " + bag);
  EXPECT_NE(bad.code, 0);
  EXPECT_EQ(lineCount(bad.err), 1) << bad.err;
  std::system(("rm -rf '" + dir + "'").c_str());
}

TEST(Tools, CollectSyntheticThenTrainThenPredictWithTheNewModel) {
  const std::string dir = test::tempPath("pipeline");
  ASSERT_EQ(::mkdir(dir.c_str(), 0755), 0);
  {
    std::ofstream os(dir + "/collect.yaml");
    os << "sweep_f: [2.5, 3.5, 4.74]\nsweep_dy_step: 0.06\nsweep_strides: 6\nrandom_runs: 3\nrandom_strides: 8\n";
    std::ofstream ts(dir + "/train.yaml");
    ts << "max_epochs: 8\nsettle_strides: 0\n";
  }
  const std::string bag = dir + "/strides.bag";
  const Output c = runTool("collect", "--source synthetic --jobs 2 --json --config " + dir + "/collect.yaml --out " + bag);
  ASSERT_EQ(c.code, 0) << c.err;
  const nlohmann::json cj = nlohmann::json::parse(c.out);
  EXPECT_EQ(cj.at("runs").get<int>(), 3 * 5 + 3);
  EXPECT_EQ(cj.at("strides").get<int>(), 3 * 5 * (3 + 6) + 3 * (3 + 8));
  EXPECT_EQ(cj.at("source").get<std::string>(), "synthetic-provisional");
  EXPECT_NE(c.err.find("[ 18/ 18]"), std::string::npos) << c.err;  // progress lines

  const std::string model = dir + "/model.json";
  const Output t = runTool("train", "--json --seed 5 --config " + dir + "/train.yaml --bag " + bag +
                                        " --out " + model + " --plot-dir " + dir + "/plots");
  ASSERT_EQ(t.code, 0) << t.err;
  const nlohmann::json tj = nlohmann::json::parse(t.out);
  EXPECT_EQ(tj.at("samples").get<int>(), 3 * 5 * 6 + 3 * 8);  // start-up strides excluded
  EXPECT_EQ(tj.at("excluded").at("startup").get<int>(), 18 * 3);
  EXPECT_EQ(tj.at("excluded").at("settling").get<int>(), 0);
  EXPECT_EQ(tj.at("seed").get<int>(), 5);
  EXPECT_EQ(tj.at("source").get<std::string>(), "synthetic-provisional");
  EXPECT_TRUE(tj.at("r2").at("test").contains("power"));
  EXPECT_NE(t.err.find("epoch    8"), std::string::npos) << t.err;  // a progress line per epoch
  StrideModel trained;
  ASSERT_TRUE(StrideModel::load(model, &trained).ok());
  EXPECT_EQ(trained.metadata().r2_validation, tj.at("r2_validation").get<double>());
  struct stat st;
  EXPECT_EQ(::stat((dir + "/plots/fig7_training_curve.png").c_str(), &st), 0);
  EXPECT_EQ(::stat((dir + "/plots/fig5_relationships.png").c_str(), &st), 0);

  const Output p = runTool("predict", "--json --model " + model + " 3.0 0.0");
  ASSERT_EQ(p.code, 0) << p.err;
  EXPECT_EQ(nlohmann::json::parse(p.out).at("power_W").get<double>(), trained.predict(3.0, 0.0).power);

  // The installed default (settle_strides: 2) also leaves out the two strides after every change:
  // at least the two after each sweep run's start-up.
  {
    std::ofstream ts(dir + "/train2.yaml");
    ts << "max_epochs: 2\n";
  }
  const Output t2 = runTool("train", "--json --config " + dir + "/train2.yaml --bag " + bag + " --out " + dir + "/m2.json");
  ASSERT_EQ(t2.code, 0) << t2.err;
  const nlohmann::json t2j = nlohmann::json::parse(t2.out);
  const int settling = t2j.at("excluded").at("settling").get<int>();
  EXPECT_GE(settling, 3 * 5 * 2);
  EXPECT_EQ(t2j.at("samples").get<int>(), 3 * 5 * 6 + 3 * 8 - settling);
  EXPECT_NE(t2.err.find("settling (fewer than 2 strides since a change)"), std::string::npos) << t2.err;

  const Output bad = runTool("train", "--bag /nonexistent.bag --out " + model);
  EXPECT_NE(bad.code, 0);
  EXPECT_EQ(lineCount(bad.err), 1) << bad.err;
  std::system(("rm -rf '" + dir + "'").c_str());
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
      StrideSample s;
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
      s.power = s.energy / s.duration;
      stamp += s.duration;
      s.stamp = stamp;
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
    if (k < 2) EXPECT_GT(b.at("mean_W").get<double>(), 50.0) << k;
    else EXPECT_NEAR(b.at("mean_W").get<double>(), 0.0, 1e-6) << k;
  }
  const Output bad = runTool("fit_transients.py", "--bag " + dir + "/missing.bag");
  EXPECT_NE(bad.code, 0);
  EXPECT_EQ(lineCount(bad.err), 1) << bad.err;
  std::system(("rm -rf '" + dir + "'").c_str());
}

}  // namespace
}  // namespace stride_model

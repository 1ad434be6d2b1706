// End-to-end tests of the installed collect tool, alone and followed by stride_model's train and
// predict (no roscore needed).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "stride_model/stride_model.h"

namespace llama_experiments {
namespace {

using stride_model::StrideModel;

struct Output {
  int code = -1;
  std::string out, err;
};

std::string tempPath(const std::string& name) {
  return "/tmp/llama_experiments_test_" + std::to_string(::getpid()) + "_" + name;
}

std::string slurp(const std::string& file) {
  std::ifstream is(file);
  std::stringstream ss;
  ss << is.rdbuf();
  return ss.str();
}

/// Runs an installed tool (collect is ours, the others stride_model's, found by rosrun in the sourced
/// workspace) with @p args (a shell fragment).
Output runTool(const std::string& tool, const std::string& args) {
  const std::string exe = tool == "collect" || tool == "llama_sim_run"
                              ? std::string(LLAMA_EXPERIMENTS_BIN_DIR) + "/" + tool
                              : "rosrun stride_model " + tool;
  const std::string out = tempPath("stdout"), err = tempPath("stderr");
  const std::string cmd = exe + " " + args + " >" + out + " 2>" + err;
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

TEST(CollectTool, CollectsSimulatedStridesAndResumes) {
  const std::string dir = tempPath("simcollect");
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

TEST(Tools, RecordingOntoAFullDiskOrADeviceIsAOneLineErrorAndTheOldBagSurvives) {
  // llama_sim_run --record aborted (rc 134) on both: rosbag's exception escaped.
  const std::string bag = tempPath("record.bag");
  {
    std::ofstream old(bag);
    old << "old";
  }
  ASSERT_EQ(::symlink("/dev/full", (bag + ".partial").c_str()), 0);  // every write fails: ENOSPC
  Output o = runTool("llama_sim_run", "--gait 4.74,0 --duration 10 --record " + bag);
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_EQ(lineCount(o.err), 1) << o.err;
  EXPECT_NE(o.err.find(bag + ".partial"), std::string::npos) << o.err;
  EXPECT_EQ(slurp(bag), "old");
  std::remove((bag + ".partial").c_str());
  std::remove(bag.c_str());
  o = runTool("llama_sim_run", "--gait 4.74,0 --duration 1 --record /dev/full");
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_NE(o.err.find("not a regular file"), std::string::npos) << o.err;
}

TEST(Tools, CollectSyntheticThenTrainThenPredictWithTheNewModel) {
  const std::string dir = tempPath("pipeline");
  ASSERT_EQ(::mkdir(dir.c_str(), 0755), 0);
  {
    std::ofstream os(dir + "/collect.yaml");
    os << "sweep_f: [2.5, 3.5, 4.74]\nsweep_dy_step: 0.06\nsweep_strides: 6\nrandom_runs: 3\nrandom_strides: 8\n";
    std::ofstream ts(dir + "/train.yaml");
    ts << "max_epochs: 8\nsettle_strides: 0\n";
  }
  const std::string bag = dir + "/strides.bag";
  const Output c =
      runTool("collect", "--source synthetic --jobs 2 --json --config " + dir + "/collect.yaml --out " + bag);
  ASSERT_EQ(c.code, 0) << c.err;
  const nlohmann::json cj = nlohmann::json::parse(c.out);
  EXPECT_EQ(cj.at("runs").get<int>(), 3 * 5 + 3);
  EXPECT_EQ(cj.at("strides").get<int>(), 3 * 5 * (3 + 6) + 3 * (3 + 8));
  EXPECT_EQ(cj.at("source").get<std::string>(), "synthetic-provisional");
  EXPECT_NE(c.err.find("[ 18/ 18]"), std::string::npos) << c.err;  // progress lines

  const std::string model = dir + "/model.json";
  const Output t = runTool("train", "--json --seed 5 --config " + dir + "/train.yaml --bag " + bag + " --out " + model +
                                        " --plot-dir " + dir + "/plots");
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
  const Output t2 =
      runTool("train", "--json --config " + dir + "/train2.yaml --bag " + bag + " --out " + dir + "/m2.json");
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

}  // namespace
}  // namespace llama_experiments

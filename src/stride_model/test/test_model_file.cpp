#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

#include "stride_model/stride_model.h"
#include "test_helpers.h"

namespace stride_model {
namespace {

using nlohmann::json;

template <typename M>
bool sameBits(const M& a, const M& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

TEST(ModelFile, SaveLoadRoundTripIsBitExact) {
  const StrideModel model = test::randomModel(42);
  const std::string file = test::tempPath("roundtrip.json");
  ASSERT_TRUE(model.save(file).ok());
  StrideModel loaded;
  const Status s = StrideModel::load(file, &loaded);
  ASSERT_TRUE(s.ok()) << s.error;
  EXPECT_TRUE(sameBits(model.network().parameters(), loaded.network().parameters()));
  EXPECT_TRUE(sameBits(model.inputNormalization().offset, loaded.inputNormalization().offset));
  EXPECT_TRUE(sameBits(model.inputNormalization().scale, loaded.inputNormalization().scale));
  EXPECT_TRUE(sameBits(model.outputNormalization().offset, loaded.outputNormalization().offset));
  EXPECT_TRUE(sameBits(model.outputNormalization().scale, loaded.outputNormalization().scale));
  const ModelMetadata &a = model.metadata(), &b = loaded.metadata();
  EXPECT_EQ(a.source, b.source);
  EXPECT_EQ(a.samples, b.samples);
  EXPECT_EQ(a.validation_samples, b.validation_samples);
  EXPECT_EQ(a.r2_validation, b.r2_validation);
  EXPECT_EQ(a.r2_test.per_output, b.r2_test.per_output);
  EXPECT_EQ(a.dataset_hash, b.dataset_hash);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.training_date, b.training_date);
  EXPECT_EQ(a.best_epoch, b.best_epoch);
  EXPECT_EQ(a.data_files, b.data_files);
  const Prediction p = model.predict(3.3, -0.05), q = loaded.predict(3.3, -0.05);
  EXPECT_EQ(std::memcmp(&p, &q, sizeof p), 0);
  // Saving the loaded model gives the same text.
  EXPECT_EQ(model.toJson(), loaded.toJson());
  std::remove(file.c_str());
}

TEST(ModelFile, AModelOfAnotherGaitNamesItsGaitAndItsParameter) {
  const StrideModel turn = test::randomModel(5, GaitDomains().of(Gait::kTurn));
  const json j = json::parse(turn.toJson());
  EXPECT_EQ(j["domain"]["gait"], "turn");
  EXPECT_EQ(j["inputs"], json::array({"f", "yaw"}));
  EXPECT_EQ(j["domain"]["yaw_max"], 0.30);
  EXPECT_FALSE(j["domain"].contains("dy_max"));
  StrideModel loaded;
  ASSERT_TRUE(StrideModel::parse(turn.toJson(), "turn.json", &loaded).ok());
  EXPECT_EQ(loaded.domain().gait, Gait::kTurn);
  EXPECT_EQ(loaded.domain().dy_min, -0.30);
  EXPECT_EQ(loaded.toJson(), turn.toJson());
  Prediction p;
  const Status s = loaded.predictChecked(3.0, 0.31, &p);
  EXPECT_NE(s.error.find("yaw=0.31"), std::string::npos) << s.error;
  EXPECT_NE(s.error.find("turn: f in [2.5, 4.74] Hz, yaw in [-0.3, 0.3]"), std::string::npos) << s.error;
  // A trot model's file has no gait key, as before the gaits.
  EXPECT_FALSE(json::parse(test::randomModel(5).toJson())["domain"].contains("gait"));
}

/// Text of a valid model file, edited by @p edit, then parsed; returns the error ("" if it loaded).
std::string loadEdited(const std::function<void(json&)>& edit) {
  json root = json::parse(test::randomModel(1).toJson());
  edit(root);
  StrideModel m;
  return StrideModel::parse(root.dump(), "edited.json", &m).error;
}

void expectError(const std::function<void(json&)>& edit, const std::string& fragment) {
  const std::string error = loadEdited(edit);
  EXPECT_NE(error.find(fragment), std::string::npos)
      << "error: '" << error << "', expected to contain '" << fragment << "'";
  EXPECT_NE(error.find("edited.json"), std::string::npos) << error;
}

TEST(ModelFile, UnchangedTextLoads) {
  EXPECT_EQ(loadEdited([](json&) {}), "");
}

TEST(ModelFile, AnUnknownGaitOrAnInputThatIsNotTheGaitsIsRejected) {
  expectError([](json& j) { j["domain"]["gait"] = "gallop"; }, "'domain.gait' is 'gallop'");
  expectError([](json& j) { j["domain"]["gait"] = "turn"; }, "inputs");  // a trot file's inputs and keys
}

TEST(ModelFile, WrongLayerSizesAreRejected) {
  expectError([](json& j) { j["layers"] = {2, 10, 20, 4}; }, "layers must be [2,20,20,4]");
  expectError([](json& j) { j["weights"][1]["W"].erase(0); }, "weights[1].W has 19 rows, expected 20");
  expectError([](json& j) { j["weights"][0]["W"][3].push_back(1.0); }, "weights[0].W[3] has 3 columns, expected 2");
  expectError([](json& j) { j["weights"][2]["b"].erase(0); }, "weights[2].b has 3 entries, expected 4");
  expectError([](json& j) { j["input_normalization"]["scale"].push_back(1.0); },
              "input_normalization.scale has 3 entries");
  expectError([](json& j) { j["activations"][0] = "tanh"; }, "activations must be");
}

TEST(ModelFile, MissingFieldsAreRejected) {
  expectError([](json& j) { j.erase("weights"); }, "missing field 'weights'");
  expectError([](json& j) { j["metadata"].erase("dataset_hash"); }, "missing field 'metadata.dataset_hash'");
  expectError([](json& j) { j["metadata"].erase("r2_validation"); }, "missing field 'metadata.r2_validation'");
  expectError([](json& j) { j["metadata"]["r2"]["test"].erase("power"); }, "missing field 'metadata.r2.test.power'");
  expectError([](json& j) { j["weights"][0].erase("b"); }, "missing field 'weights[0].b'");
  expectError([](json& j) { j["domain"].erase("f_max"); }, "missing field 'domain.f_max'");
}

TEST(ModelFile, NonFiniteNumbersAreRejected) {
  // JSON has no NaN: a writer would emit null, and 1e999 parses to infinity.
  expectError([](json& j) { j["weights"][1]["W"][2][3] = nullptr; }, "weights[1].W[2][3] must be a number");
  expectError([](json& j) { j["weights"][1]["b"][5] = std::numeric_limits<double>::infinity(); },
              "weights[1].b[5] must be a number, got null");  // nlohmann writes inf as null
  expectError([](json& j) { j["output_normalization"]["scale"][0] = 0.0; },
              "output_normalization.scale[0] must be positive");
  const std::string text = test::randomModel(1).toJson();
  std::string edited = text;
  const auto pos = edited.find("\"f_min\": 2.5");
  ASSERT_NE(pos, std::string::npos);
  edited.replace(pos, 12, "\"f_min\": 1e999");
  StrideModel m;
  const Status s = StrideModel::parse(edited, "inf.json", &m);
  EXPECT_NE(s.error.find("number overflow parsing '1e999'"), std::string::npos) << s.error;
}

TEST(ModelFile, OtherBadFilesAreRejectedAndTheModelIsUnchanged) {
  StrideModel m = test::randomModel(3);
  const Eigen::VectorXd before = m.network().parameters();
  EXPECT_NE(StrideModel::parse("{not json", "x.json", &m).error.find("not valid JSON"), std::string::npos);
  EXPECT_NE(
      StrideModel::load("/nonexistent/model.json", &m).error.find("cannot open model file /nonexistent/model.json"),
      std::string::npos);
  expectError([](json& j) { j["format_version"] = 2; }, "format_version 2 is not supported");
  expectError([](json& j) { j["domain"]["f_min"] = 5.0; }, "f_min < f_max");
  EXPECT_EQ(m.network().parameters(), before);
}

TEST(ModelFile, SaveRefusesNonFiniteNumbers) {
  const StrideModel good = test::randomModel(4);
  StrideMlp net = good.network();
  net.w2()(0, 0) = std::nan("");
  const StrideModel bad(net, good.inputNormalization(), good.outputNormalization(), good.domain(), good.metadata());
  const std::string file = test::tempPath("bad.json");
  EXPECT_NE(bad.save(file).error.find("non-finite"), std::string::npos);
  std::ifstream is(file);
  EXPECT_FALSE(is.good());
}

// train --out onto a device or a pipe must not replace it with a regular file.
TEST(ModelFile, SaveRefusesToReplaceWhatIsNotARegularFile) {
  const std::string fifo = test::tempPath("model_pipe");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const Status s = test::randomModel(5).save(fifo);
  EXPECT_NE(s.error.find("not a regular file"), std::string::npos) << s.error;
  struct stat st;
  EXPECT_TRUE(::stat(fifo.c_str(), &st) == 0 && S_ISFIFO(st.st_mode));
  std::remove(fifo.c_str());
}

TEST(ModelFile, ADirectoryIsRefusedByName) {
  StrideModel m;
  const std::string dir = ::testing::TempDir();
  EXPECT_EQ(StrideModel::load(dir, &m).error, dir + ": not a regular file");
}

TEST(ModelFile, InstalledDefaultModelLoadsAndIsLabelled) {
  StrideModel m;
  const Status s = StrideModel::load(defaultModelFile(), &m);
  ASSERT_TRUE(s.ok()) << s.error;
  EXPECT_FALSE(m.metadata().source.empty());
  EXPECT_GT(m.metadata().samples, 0u);
  EXPECT_EQ(m.domain().f_min, 2.5);
  EXPECT_EQ(m.domain().f_max, 4.74);
  const Prediction p = m.predict(4.74, 0.0);
  EXPECT_GT(p.vx, 0.0);
  EXPECT_GT(p.power, 0.0);
}

TEST(ModelFile, TheInstalledTurnAndSidestepModelsPredictTheirGaits) {
  StrideModel turn, sidestep;
  ASSERT_TRUE(StrideModel::load(defaultModelFile(Gait::kTurn), &turn).ok());
  ASSERT_TRUE(StrideModel::load(defaultModelFile(Gait::kSidestep), &sidestep).ok());
  EXPECT_EQ(turn.domain().gait, Gait::kTurn);
  EXPECT_EQ(sidestep.domain().gait, Gait::kSidestep);
  EXPECT_EQ(turn.metadata().source, "simulation");
  // The turn turns on the spot: omega ~ 2.2 yaw f (docs/gaits.md), the trunk still.
  const Prediction t = turn.predict(3.5, 0.2);
  EXPECT_NEAR(t.omega, 2.2 * 0.2 * 3.5, 0.1);
  EXPECT_LT(std::abs(t.vx), 0.02);
  EXPECT_LT(std::abs(t.vy), 0.02);
  EXPECT_LT(turn.predict(3.5, -0.2).omega, 0.0);
  // The sidestep moves sideways: vy ~ 2.2 lateral f.
  const Prediction s = sidestep.predict(4.0, -0.06);
  EXPECT_NEAR(s.vy, 2.2 * -0.06 * 4.0, 0.05);
  EXPECT_LT(std::abs(s.vx), 0.02);
  EXPECT_LT(std::abs(s.omega), 0.05);
  // Each fits its driven outputs well on held-out strides (the noise-limited ones: docs/gaits.md).
  EXPECT_GT(turn.metadata().r2_test.per_output[0], 0.99);
  EXPECT_GT(sidestep.metadata().r2_test.per_output[2], 0.99);
}

}  // namespace
}  // namespace stride_model

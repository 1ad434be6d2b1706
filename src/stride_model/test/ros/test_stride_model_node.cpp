// rostest of stride_model_node: ~predict, domain refusal, ~reload keeping the old model on failure.
#include <gtest/gtest.h>
#include <llama_msgs/PredictStride.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>

#include <fstream>

#include "stride_model/stride_model.h"

namespace stride_model {
namespace {

class StrideModelNodeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(waitForService("/stride_model/predict"));
    ASSERT_TRUE(waitForService("/stride_model/reload"));
  }
  static bool waitForService(const std::string& name) {
    return ros::service::waitForService(name, ros::Duration(20.0));
  }

  llama_msgs::PredictStride::Response predict(double f, double dy) {
    llama_msgs::PredictStride srv;
    srv.request.f = f;
    srv.request.dy = dy;
    EXPECT_TRUE(ros::service::call("/stride_model/predict", srv));
    return srv.response;
  }
  std_srvs::Trigger::Response reload(const std::string& path) {
    nh_.setParam("/stride_model/model_path", path);
    std_srvs::Trigger srv;
    EXPECT_TRUE(ros::service::call("/stride_model/reload", srv));
    return srv.response;
  }
  static void expectPrediction(const llama_msgs::PredictStride::Response& r, const Prediction& p) {
    EXPECT_TRUE(r.success) << r.message;
    EXPECT_EQ(r.omega, p.omega);
    EXPECT_EQ(r.vx, p.vx);
    EXPECT_EQ(r.vy, p.vy);
    EXPECT_EQ(r.power, p.power);
  }

  ros::NodeHandle nh_;
};

TEST_F(StrideModelNodeTest, AnswersPredictWithTheDefaultModel) {
  StrideModel model;
  ASSERT_TRUE(StrideModel::load(defaultModelFile(), &model).ok());
  expectPrediction(predict(4.0, 0.08), model.predict(4.0, 0.08));
  expectPrediction(predict(2.5, -0.12), model.predict(2.5, -0.12));
}

TEST_F(StrideModelNodeTest, AnswersEachGaitWithItsModelAndRefusesAMixedOrUnknownGait) {
  for (Gait gait : {Gait::kTurn, Gait::kSidestep}) {
    StrideModel model;
    ASSERT_TRUE(StrideModel::load(defaultModelFile(gait), &model).ok());
    llama_msgs::PredictStride srv;
    srv.request.gait = static_cast<std::uint8_t>(gait);
    srv.request.f = 3.5;
    (gait == Gait::kTurn ? srv.request.yaw : srv.request.lateral) = -0.05;
    ASSERT_TRUE(ros::service::call("/stride_model/predict", srv));
    expectPrediction(srv.response, model.predict(3.5, -0.05));
    srv.request.dy = 0.05;  // the trot's parameter in a turn or sidestep request
    ASSERT_TRUE(ros::service::call("/stride_model/predict", srv));
    EXPECT_FALSE(srv.response.success);
    EXPECT_NE(srv.response.message.find("dy is not a parameter"), std::string::npos) << srv.response.message;
  }
  llama_msgs::PredictStride unknown;
  unknown.request.gait = 3;
  unknown.request.f = 3.0;
  ASSERT_TRUE(ros::service::call("/stride_model/predict", unknown));
  EXPECT_FALSE(unknown.response.success);
  EXPECT_NE(unknown.response.message.find("gait 3"), std::string::npos) << unknown.response.message;
}

TEST_F(StrideModelNodeTest, RefusesOutOfDomainControls) {
  for (const auto& [f, dy] : std::vector<std::pair<double, double>>{{5.5, 0.0}, {3.0, 0.2}, {1.0, -0.5}}) {
    const auto r = predict(f, dy);
    EXPECT_FALSE(r.success);
    EXPECT_NE(r.message.find("outside the model's domain"), std::string::npos) << r.message;
  }
}

TEST_F(StrideModelNodeTest, FailedReloadKeepsServingTheOldModelAndAGoodOneSwapsIn) {
  StrideModel original;
  ASSERT_TRUE(StrideModel::load(defaultModelFile(), &original).ok());
  const std::string broken = "/tmp/stride_model_node_test_broken.json";
  {
    std::ofstream os(broken);
    os << "{\"format\": \"stride_model/mlp\", \"layers\": [2, 3, 4]}";
  }
  auto r = reload(broken);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.message.find("still serving the previous model"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find(broken), std::string::npos) << r.message;
  expectPrediction(predict(3.0, 0.05), original.predict(3.0, 0.05));
  r = reload("/nonexistent/model.json");
  EXPECT_FALSE(r.success);
  expectPrediction(predict(3.0, 0.05), original.predict(3.0, 0.05));

  // A retrained model (here: the same one with shifted output offsets) swaps in without restart.
  Normalization<4> shifted = original.outputNormalization();
  shifted.offset(3) += 100.0;
  const StrideModel retrained(original.network(), original.inputNormalization(), shifted, original.domain(),
                              original.metadata());
  const std::string good = "/tmp/stride_model_node_test_retrained.json";
  ASSERT_TRUE(retrained.save(good).ok());
  r = reload(good);
  EXPECT_TRUE(r.success) << r.message;
  expectPrediction(predict(3.0, 0.05), retrained.predict(3.0, 0.05));
  EXPECT_NEAR(predict(3.0, 0.05).power, original.predict(3.0, 0.05).power + 100.0, 1e-9);
  std::remove(broken.c_str());
  std::remove(good.c_str());
}

}  // namespace
}  // namespace stride_model

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_stride_model_node");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}

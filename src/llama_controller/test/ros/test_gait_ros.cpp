// The ROS wrapper's GaitCommand conversion (no roscore needed).
#include <gtest/gtest.h>

#include <cmath>

#include "llama_controller/ros/gait_ros.h"

namespace llama_controller {
namespace {

llama_msgs::GaitCommand message(double f, double dy) {
  llama_msgs::GaitCommand m;
  m.f = f;
  m.dy = dy;
  return m;
}

TEST(GaitRosTest, InDomainCommandPassesUnchanged) {
  GaitCommand c;
  std::string warning = "stale";
  ASSERT_TRUE(fromMsg(message(3.2, -0.04), &c, &warning).ok());
  EXPECT_EQ(c.f, 3.2);
  EXPECT_EQ(c.dy, -0.04);
  EXPECT_TRUE(warning.empty());
}

TEST(GaitRosTest, OutOfDomainCommandIsClampedWithAWarning) {
  GaitCommand c;
  std::string warning;
  ASSERT_TRUE(fromMsg(message(9.0, 0.2), &c, &warning).ok());
  EXPECT_EQ(c.f, kControlDomain.frequency.max);
  EXPECT_EQ(c.dy, kControlDomain.dy.max);
  EXPECT_NE(warning.find("f 9"), std::string::npos) << warning;
  EXPECT_NE(warning.find("dy 0.2"), std::string::npos) << warning;
}

TEST(GaitRosTest, NaNCommandIsRejectedAndNotApplied) {
  GaitCommand c{3.0, 0.05};
  std::string warning;
  EXPECT_FALSE(fromMsg(message(std::nan(""), 0.0), &c, &warning).ok());
  EXPECT_FALSE(fromMsg(message(3.0, std::nan("")), &c, &warning).ok());
  EXPECT_EQ(c.f, 3.0);
  EXPECT_EQ(c.dy, 0.05);
}

TEST(GaitRosTest, GaitsRoundTripAndAnUnknownGaitIsRejected) {
  for (const GaitCommand& in : {GaitCommand::turn(3.0, -0.2), GaitCommand::sidestep(4.0, 0.05)}) {
    GaitCommand out;
    std::string warning;
    ASSERT_TRUE(fromMsg(toMsg(in), &out, &warning).ok());
    EXPECT_EQ(out, in);
    EXPECT_TRUE(warning.empty()) << warning;
  }
  llama_msgs::GaitCommand m = toMsg(GaitCommand::turn(3.0, 0.4));
  GaitCommand out;
  std::string warning;
  ASSERT_TRUE(fromMsg(m, &out, &warning).ok());
  EXPECT_EQ(out.yaw, kControlDomain.yaw.max);
  EXPECT_NE(warning.find("yaw 0.4"), std::string::npos) << warning;
  m.gait = 5;
  out = GaitCommand::trot(2.5, 0.0);
  const Status s = fromMsg(m, &out, &warning);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.error.find("gait 5"), std::string::npos) << s.error;
  EXPECT_EQ(out, GaitCommand::trot(2.5, 0.0));
  m = toMsg(GaitCommand::sidestep(3.0, 0.0));
  m.lateral = std::nan("");
  EXPECT_FALSE(fromMsg(m, &out, &warning).ok());
}

}  // namespace
}  // namespace llama_controller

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

}  // namespace
}  // namespace llama_controller

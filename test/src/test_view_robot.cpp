// view_robot.launch, headless: every foot frame is in tf within 5 s.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <tf2_ros/transform_listener.h>

#include "llama_description/robot_description.h"

TEST(ViewRobot, AllFeetInTfWithinFiveSeconds) {
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(5.0);
  for (llama_description::Leg leg : llama_description::kAllLegs) {
    const std::string foot = llama_description::footLinkName(leg);
    bool found = false;
    while (!found && ros::WallTime::now() < deadline) {
      found = buffer.canTransform("base_link", foot, ros::Time(0));
      if (!found) ros::WallDuration(0.05).sleep();
    }
    ASSERT_TRUE(found) << foot << " not in tf within 5 s";
    const auto t = buffer.lookupTransform("base_link", foot, ros::Time(0));
    // Standing pose: the foot is about the nominal leg length below the hip.
    EXPECT_NEAR(t.transform.translation.z, -0.40, 0.02) << foot;
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_view_robot");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}

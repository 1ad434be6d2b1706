// The tracker node when nothing subscribes to its gait commands (the simulator is not listening).
#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <ros/ros.h>

#include <string>

namespace {

using Client = actionlib::SimpleActionClient<move_base_msgs::MoveBaseAction>;

TEST(TrackerUnheard, AGoalAbortsNamingTheUnheardCommandTopic) {
  ros::NodeHandle nh;
  Client client("move_base", true);
  ASSERT_TRUE(client.waitForServer(ros::Duration(30.0))) << "no move_base action server";
  ASSERT_TRUE(ros::service::waitForService("/sbmpo_planner/make_stride_plan", ros::Duration(30.0)));
  move_base_msgs::MoveBaseGoal goal;
  goal.target_pose.header.frame_id = "map";
  goal.target_pose.header.stamp = ros::Time::now();
  goal.target_pose.pose.position.x = 3.0;
  goal.target_pose.pose.orientation.w = 1.0;
  const ros::WallTime sent = ros::WallTime::now();
  client.sendGoal(goal);
  ASSERT_TRUE(client.waitForResult(ros::Duration(40.0)));
  EXPECT_EQ(client.getState(), actionlib::SimpleClientGoalState::ABORTED);
  const std::string text = client.getState().getText();
  EXPECT_NE(text.find("nobody subscribes to"), std::string::npos) << text;
  EXPECT_NE(text.find("gait_command"), std::string::npos) << text;
  // It waited ~plan_timeout (2 s wall) for a subscriber, not forever and not at once.
  EXPECT_GT((ros::WallTime::now() - sent).toSec(), 1.5);
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_tracker_unheard");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}

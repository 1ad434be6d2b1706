// The tracker node when the simulator dies during a goal: the goal ends, aborted with the reason.
#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include <atomic>
#include <cstdlib>
#include <string>

namespace {

using Client = actionlib::SimpleActionClient<move_base_msgs::MoveBaseAction>;

TEST(TrackerSimKilled, AGoalAbortsNamingTheStaleOdometryWhenTheSimulatorDies) {
  ros::NodeHandle nh;
  std::atomic<int> odom{0};
  const ros::Subscriber sub =
      nh.subscribe<nav_msgs::Odometry>("odom", 10, [&odom](const nav_msgs::OdometryConstPtr&) { ++odom; });
  Client client("move_base", true);
  ASSERT_TRUE(client.waitForServer(ros::Duration(30.0))) << "no move_base action server";
  ASSERT_TRUE(ros::service::waitForService("/sbmpo_planner/make_stride_plan", ros::Duration(30.0)));
  move_base_msgs::MoveBaseGoal goal;
  goal.target_pose.header.frame_id = "map";
  goal.target_pose.header.stamp = ros::Time::now();
  goal.target_pose.pose.position.x = 10.0;  // far enough to be under way when the simulator dies
  goal.target_pose.pose.orientation.w = 1.0;
  client.sendGoal(goal);
  // Under way: the goal is active and the robot has moved for a while.
  const ros::WallTime start = ros::WallTime::now();
  while (client.getState() != actionlib::SimpleClientGoalState::ACTIVE || odom < 300) {
    ASSERT_LT((ros::WallTime::now() - start).toSec(), 60.0) << "the goal did not get under way";
    ros::WallDuration(0.05).sleep();
  }
  ASSERT_EQ(std::system("rosnode kill /llama_sim > /dev/null 2>&1"), 0);
  const ros::WallTime killed = ros::WallTime::now();
  // Sim time stops with the simulator, so wait on the wall clock.
  while (!client.getState().isDone()) {
    ASSERT_LT((ros::WallTime::now() - killed).toSec(), 40.0) << "the goal is still " << client.getState().toString();
    ros::WallDuration(0.05).sleep();
  }
  EXPECT_EQ(client.getState(), actionlib::SimpleClientGoalState::ABORTED);
  const std::string text = client.getState().getText();
  EXPECT_NE(text.find("odometry stale"), std::string::npos) << text;
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_tracker_sim_killed");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}

// The tracker node when its map comes after the goal: the goal waits for it.
#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>

#include <string>

namespace {

using Client = actionlib::SimpleActionClient<move_base_msgs::MoveBaseAction>;
using actionlib::SimpleClientGoalState;

TEST(TrackerMapWait, AGoalBeforeTheMapWaitsForItAndSucceeds) {
  ros::NodeHandle nh;
  nav_msgs::OccupancyGrid::ConstPtr map;
  const ros::Subscriber map_sub =
      nh.subscribe<nav_msgs::OccupancyGrid>("/map", 1, [&](const nav_msgs::OccupancyGrid::ConstPtr& m) { map = m; });
  Client client("move_base", true);
  ASSERT_TRUE(client.waitForServer(ros::Duration(30.0))) << "no move_base action server";
  ASSERT_TRUE(ros::service::waitForService("/sbmpo_planner/make_stride_plan", ros::Duration(30.0)));
  const ros::WallTime map_deadline = ros::WallTime::now() + ros::WallDuration(30.0);
  while (!map && ros::WallTime::now() < map_deadline) ros::WallDuration(0.01).sleep();
  ASSERT_TRUE(map) << "no map from the simulator on /map";

  move_base_msgs::MoveBaseGoal goal;
  goal.target_pose.header.frame_id = "map";
  goal.target_pose.header.stamp = ros::Time::now();
  goal.target_pose.pose.position.x = 3.0;
  goal.target_pose.pose.orientation.w = 1.0;
  client.sendGoal(goal);
  // Two seconds without a map: the goal is still pending, not aborted.
  ros::WallDuration(2.0).sleep();
  EXPECT_FALSE(client.getState().isDone()) << client.getState().toString() << ": " << client.getState().getText();

  ros::Publisher late = nh.advertise<nav_msgs::OccupancyGrid>("/map_late", 1, true);
  late.publish(*map);
  ASSERT_TRUE(client.waitForResult(ros::Duration(60.0))) << "the goal did not end after the map came";
  EXPECT_EQ(client.getState(), SimpleClientGoalState::SUCCEEDED) << client.getState().getText();
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_tracker_map_wait");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}

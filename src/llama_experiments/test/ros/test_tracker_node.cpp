// The tracker node through its move_base action, on the simulator with the planner node.
#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <llama_msgs/GaitCommand.h>
#include <llama_msgs/StrideReport.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>

#include <cmath>
#include <string>
#include <vector>

namespace {

using Client = actionlib::SimpleActionClient<move_base_msgs::MoveBaseAction>;
using actionlib::SimpleClientGoalState;

class TrackerNodeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    stride_sub_ = nh_.subscribe("/llama/stride", 100, &TrackerNodeTest::onStride, this);
    odom_sub_ = nh_.subscribe("/odom", 10, &TrackerNodeTest::onOdom, this);
    path_sub_ = nh_.subscribe("/sbmpc_tracker/executed_path", 1, &TrackerNodeTest::onPath, this);
    command_sub_ = nh_.subscribe("/llama/gait_command", 100, &TrackerNodeTest::onCommand, this);
    ASSERT_TRUE(waitFor([&] { return client_.isServerConnected(); }, 30.0)) << "no move_base action server";
    ASSERT_TRUE(ros::service::waitForService("/sbmpo_planner/make_stride_plan", ros::Duration(30.0)));
    ASSERT_TRUE(waitFor([&] { return have_odom_; }, 30.0));
  }

  template <typename Predicate>
  bool waitFor(Predicate done, double seconds) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
    while (!done() && ros::WallTime::now() < end) {
      ros::spinOnce();
      ros::WallDuration(0.005).sleep();
    }
    return done();
  }

  static move_base_msgs::MoveBaseGoal goal(double x, double y, const std::string& frame = "map") {
    move_base_msgs::MoveBaseGoal g;
    g.target_pose.header.frame_id = frame;
    g.target_pose.header.stamp = ros::Time::now();
    g.target_pose.pose.position.x = x;
    g.target_pose.pose.position.y = y;
    g.target_pose.pose.orientation.w = 1.0;
    return g;
  }

  bool done() { return client_.getState().isDone(); }

  void onStride(const llama_msgs::StrideReport::ConstPtr& m) { strides_.push_back(*m); }
  void onOdom(const nav_msgs::Odometry::ConstPtr& m) {
    odom_ = *m;
    have_odom_ = true;
  }
  void onPath(const nav_msgs::Path::ConstPtr& m) { path_ = *m; }
  void onCommand(const llama_msgs::GaitCommand::ConstPtr& m) { commands_.push_back(*m); }
  double speed() const { return std::hypot(odom_.twist.twist.linear.x, odom_.twist.twist.linear.y); }

  ros::NodeHandle nh_;
  Client client_{"move_base", false};
  ros::Subscriber stride_sub_, odom_sub_, path_sub_, command_sub_;
  std::vector<llama_msgs::StrideReport> strides_;
  std::vector<llama_msgs::GaitCommand> commands_;
  nav_msgs::Odometry odom_;
  nav_msgs::Path path_;
  bool have_odom_ = false;
};

TEST_F(TrackerNodeTest, ImpossibleGoalAbortsGoalsSucceedCancelStops) {
  // 1. A goal inside the cylinder: aborted, the reason names the missing plan; the robot stays.
  //    So is one in a frame tf does not know, naming it.
  client_.sendGoal(goal(12.0, 2.5));
  ASSERT_TRUE(waitFor([&] { return done(); }, 60.0));
  EXPECT_EQ(client_.getState(), SimpleClientGoalState::ABORTED);
  EXPECT_NE(client_.getState().getText().find("no plan"), std::string::npos) << client_.getState().getText();
  client_.sendGoal(goal(3.0, 0.0, "nowhere"));
  ASSERT_TRUE(waitFor([&] { return done(); }, 30.0));
  EXPECT_EQ(client_.getState(), SimpleClientGoalState::ABORTED);
  EXPECT_NE(client_.getState().getText().find("'nowhere'"), std::string::npos) << client_.getState().getText();
  EXPECT_TRUE(strides_.empty());

  // 2. A goal 3 m ahead through the action, given in the robot's own frame (tf moves it into the
  //    map, as move_base does; the robot stands near the origin facing +x): succeeded, the executed
  //    path ends in the goal disc, and the goal's end stands the robot (GaitCommand f = 0).
  client_.sendGoal(goal(3.0, 0.0, "base_link"));
  ASSERT_TRUE(waitFor([&] { return done(); }, 60.0)) << client_.getState().toString();
  EXPECT_EQ(client_.getState(), SimpleClientGoalState::SUCCEEDED) << client_.getState().getText();
  ASSERT_TRUE(waitFor([&] { return !path_.poses.empty(); }, 5.0));
  EXPECT_LT(std::hypot(path_.poses.back().pose.position.x - 3.0, path_.poses.back().pose.position.y), 0.45);
  EXPECT_GE(strides_.size(), 3u);
  ASSERT_FALSE(commands_.empty());
  EXPECT_EQ(commands_.back().f, 0.0);
  ASSERT_TRUE(waitFor([&] { return speed() < 0.05; }, 20.0));
  const std::size_t after_first = strides_.size();
  const double t_still = odom_.header.stamp.toSec();
  ASSERT_TRUE(waitFor([&] { return odom_.header.stamp.toSec() > t_still + 1.0; }, 20.0));
  EXPECT_EQ(strides_.size(), after_first);  // standing: no strides
  // A goal where the robot stands: succeeded at once, as move_base does, without a stride.
  client_.sendGoal(goal(0.0, 0.0, "base_link"));
  ASSERT_TRUE(waitFor([&] { return done(); }, 20.0)) << client_.getState().toString();
  EXPECT_EQ(client_.getState(), SimpleClientGoalState::SUCCEEDED) << client_.getState().getText();
  EXPECT_NE(client_.getState().getText().find("already in the goal region"), std::string::npos)
      << client_.getState().getText();
  EXPECT_EQ(strides_.size(), after_first);

  // 3. A far goal, canceled after three strides: preempted, at most two more strides begin (see
  //    below), then the robot stands.
  client_.sendGoal(goal(10.0, 0.0));
  ASSERT_TRUE(waitFor([&] { return strides_.size() >= after_first + 3; }, 60.0));
  client_.cancelGoal();
  const double t_cancel = odom_.header.stamp.toSec();
  ASSERT_TRUE(waitFor([&] { return done(); }, 20.0));
  EXPECT_EQ(client_.getState(), SimpleClientGoalState::PREEMPTED) << client_.getState().getText();
  ASSERT_TRUE(waitFor([&] { return odom_.header.stamp.toSec() > t_cancel + 3.0; }, 30.0));
  // Counted by their start (end stamp - duration): t_cancel is the last odometry stamp, which may
  // lag the simulator by an odometry period. Within two strides: at most two begin after the
  // cancel (the stop's slow stride, and one the tracker may have commanded at a stride boundary
  // before the cancel reached it); the stride running at the cancel finishes.
  int began_after_cancel = 0;
  std::string after;
  for (const auto& s : strides_) {
    if (s.header.stamp.toSec() <= t_cancel) continue;
    after += " [f " + std::to_string(s.f) + ", ends " + std::to_string(s.header.stamp.toSec()) + ", " +
             std::to_string(s.duration) + " s]";
    began_after_cancel += s.header.stamp.toSec() - s.duration > t_cancel;
  }
  EXPECT_LE(began_after_cancel, 2) << "strides that began after the cancel at " << t_cancel << ":" << after;
  EXPECT_LT(speed(), 0.1);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_tracker_node");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}

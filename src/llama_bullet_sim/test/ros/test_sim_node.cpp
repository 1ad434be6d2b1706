// llama_sim_node: starts, publishes /clock, /joint_states, /map, /llama/power
// (and a first /llama/stride), takes a gait command, stops cleanly on SIGINT.
#include <gtest/gtest.h>
#include <llama_msgs/GaitCommand.h>
#include <llama_msgs/PowerState.h>
#include <llama_msgs/StrideReport.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/JointState.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <functional>
#include <string>

namespace {

/// Owns the node process and the subscriptions to its topics.
class SimNodeTest : public testing::Test {
 protected:
  void SetUp() override {
    clock_sub_ = nh_.subscribe("/clock", 100, &SimNodeTest::onClock, this);
    joint_sub_ = nh_.subscribe("/joint_states", 10, &SimNodeTest::onJoints, this);
    map_sub_ = nh_.subscribe("/map", 1, &SimNodeTest::onMap, this);
    power_sub_ = nh_.subscribe("/llama/power", 10, &SimNodeTest::onPower, this);
    stride_sub_ = nh_.subscribe("/llama/stride", 10, &SimNodeTest::onStride, this);
    command_pub_ = nh_.advertise<llama_msgs::GaitCommand>("/llama/gait_command", 1, true);
  }
  void TearDown() override {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }

  void startNode(const std::string& scenario) {
    pid_ = fork();
    ASSERT_GE(pid_, 0);
    if (pid_ == 0) {
      const std::string arg = "_scenario:=" + scenario;
      execl(LLAMA_SIM_NODE, LLAMA_SIM_NODE, "__name:=llama_sim", arg.c_str(), "_real_time_factor:=1.0",
            static_cast<char*>(nullptr));
      _exit(127);
    }
  }

  /// Spins until @p done or @p timeout wall seconds pass.
  bool waitFor(const std::function<bool()>& done, double timeout) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout);
    while (ros::ok() && ros::WallTime::now() < end) {
      ros::spinOnce();
      if (done()) return true;
      ros::WallDuration(0.01).sleep();
    }
    return done();
  }

  /// SIGINT, then the exit status within @p timeout wall seconds (-1: still running).
  int interruptAndWait(double timeout) {
    kill(pid_, SIGINT);
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout);
    while (ros::WallTime::now() < end) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      ros::WallDuration(0.02).sleep();
    }
    return -1;
  }

  void onClock(const rosgraph_msgs::Clock& c) {
    if (clocks_ == 0) first_clock_ = c.clock.toSec();
    last_clock_ = c.clock.toSec();
    ++clocks_;
  }
  void onJoints(const sensor_msgs::JointState& m) {
    joints_ = m;
    ++joint_msgs_;
  }
  void onMap(const nav_msgs::OccupancyGrid& m) {
    map_ = m;
    ++maps_;
  }
  void onPower(const llama_msgs::PowerState& m) {
    power_ = m;
    ++powers_;
  }
  void onStride(const llama_msgs::StrideReport& m) {
    stride_ = m;
    ++strides_;
  }

  ros::NodeHandle nh_;
  ros::Subscriber clock_sub_, joint_sub_, map_sub_, power_sub_, stride_sub_;
  ros::Publisher command_pub_;
  pid_t pid_ = -1;
  int clocks_ = 0, joint_msgs_ = 0, maps_ = 0, powers_ = 0, strides_ = 0;
  double first_clock_ = 0.0, last_clock_ = 0.0;
  sensor_msgs::JointState joints_;
  nav_msgs::OccupancyGrid map_;
  llama_msgs::PowerState power_;
  llama_msgs::StrideReport stride_;
};

TEST_F(SimNodeTest, PublishesItsTopicsAndStopsOnSigint) {
  startNode(std::string(LLAMA_BULLET_SIM_TEST_DATA) + "/wall_scenario.yaml");
  ASSERT_TRUE(waitFor([&] { return clocks_ > 10 && joint_msgs_ > 0 && maps_ > 0 && powers_ > 0; }, 30.0))
      << "clock " << clocks_ << " joints " << joint_msgs_ << " map " << maps_ << " power " << powers_;
  // A command outside the domain: clamped by the node to (2.5 Hz, 0.12 m), applied
  // from the next stride boundary on.
  llama_msgs::GaitCommand command;
  command.f = 2.0;
  command.dy = 0.5;
  command_pub_.publish(command);
  // Sim time runs at about the wall-clock pace.
  EXPECT_GT(last_clock_, first_clock_);
  ASSERT_EQ(joints_.name.size(), 12u);
  EXPECT_EQ(joints_.name[0], "fl_hip_abad");
  EXPECT_EQ(joints_.position.size(), 12u);
  EXPECT_EQ(power_.power.size(), 12u);
  EXPECT_GE(power_.total_power, 0.0);
  // The scenario's 0.05 m grid over 6 x 4 m with its wall.
  EXPECT_EQ(map_.info.width, 120u);
  EXPECT_EQ(map_.info.height, 80u);
  EXPECT_FLOAT_EQ(map_.info.resolution, 0.05f);
  const int wall_cell = 40 * 120 + 80;  // (x, y) = (2.0, 0.0) m
  EXPECT_EQ(map_.data[wall_cell], 100);
  EXPECT_EQ(map_.data[40 * 120 + 20], 0);
  // The trot starts after its 1 s stand; strides at the commanded 2.5 Hz last 0.4 s.
  ASSERT_TRUE(waitFor([&] { return strides_ > 0 && stride_.f == 2.5; }, 20.0)) << "strides " << strides_;
  EXPECT_DOUBLE_EQ(stride_.dy, 0.12);
  EXPECT_NEAR(stride_.duration, 0.4, 1e-3);
  EXPECT_EQ(interruptAndWait(10.0), 0) << "llama_sim_node must exit cleanly on SIGINT";
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_sim_node");
  return RUN_ALL_TESTS();
}

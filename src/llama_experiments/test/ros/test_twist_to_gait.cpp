// The twist_to_gait node driving the simulator from cmd_vel: each gait where the twist asks for it,
// and the robot stands on a zero twist and when the twists stop.
#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>
#include <llama_msgs/GaitCommand.h>
#include <llama_msgs/StrideReport.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include <cmath>
#include <cstdio>
#include <vector>

namespace {

constexpr double kTimeout = 0.5;  // the node's ~timeout in twist_to_gait.test [s]

double yawOf(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

class TwistToGaitTest : public ::testing::Test {
 protected:
  void SetUp() override {
    twist_pub_ = nh_.advertise<geometry_msgs::Twist>("/cmd_vel", 10);
    odom_sub_ = nh_.subscribe("/odom", 1000, &TwistToGaitTest::onOdom, this);
    stride_sub_ = nh_.subscribe("/llama/stride", 100, &TwistToGaitTest::onStride, this);
    command_sub_ = nh_.subscribe("/llama/gait_command", 100, &TwistToGaitTest::onCommand, this);
    ASSERT_TRUE(waitFor([&] { return have_odom_; }, 60.0)) << "no odometry";
    ASSERT_TRUE(waitFor([&] { return twist_pub_.getNumSubscribers() > 0; }, 30.0)) << "twist_to_gait not up";
    ASSERT_TRUE(waitFor([&] { return command_sub_.getNumPublishers() > 0; }, 30.0));
    ASSERT_TRUE(waitStanding()) << "the robot does not stand at the start of the test";
  }

  template <typename Predicate>
  bool waitFor(Predicate done, double wall_seconds) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(wall_seconds);
    while (!done() && ros::ok() && ros::WallTime::now() < end) {
      ros::spinOnce();
      ros::WallDuration(0.001).sleep();
    }
    return done();
  }
  double now() const { return odom_.header.stamp.toSec(); }
  // Sends (vx, vy, wz) with every odometry message (100 Hz of sim time) for @p seconds of sim time.
  void drive(double vx, double vy, double wz, double seconds) {
    twist_.linear.x = vx;
    twist_.linear.y = vy;
    twist_.angular.z = wz;
    driving_ = true;
    const double end = now() + seconds;
    ASSERT_TRUE(waitFor([&] { return now() >= end; }, 10.0 * seconds + 10.0));
    driving_ = false;
  }
  // Sends nothing for @p seconds of sim time.
  void idle(double seconds) {
    const double end = now() + seconds;
    ASSERT_TRUE(waitFor([&] { return now() >= end; }, 10.0 * seconds + 10.0));
  }
  // No stride ends for 1 s of sim time and the trunk is still.
  bool waitStanding() {
    return waitFor(
        [&] {
          const double last = strides_.empty() ? 0.0 : strides_.back().header.stamp.toSec();
          return now() > last + 1.0 && speed() < 0.05;
        },
        60.0);
  }
  // The strides that began after @p time.
  std::vector<llama_msgs::StrideReport> stridesAfter(double time) const {
    std::vector<llama_msgs::StrideReport> out;
    for (const auto& s : strides_) {
      if (s.header.stamp.toSec() - s.duration > time) out.push_back(s);
    }
    return out;
  }
  // Every stride that began after @p time ran @p gait (a stop's slow trot stride may close the list).
  void expectGait(double time, int gait) {
    const auto strides = stridesAfter(time);
    ASSERT_GE(strides.size(), 3u);
    for (std::size_t i = 0; i + 1 < strides.size(); ++i) EXPECT_EQ(strides[i].gait, gait) << "stride " << i;
  }
  // Stands within two strides of @p time: what began after it ended by @p time + 1 s (the running
  // stride and one slowest one, 0.4 s each at 2.5 Hz), and nothing more for 2 s.
  void expectStandsAfter(double time) {
    idle(3.0);
    for (const auto& s : strides_) EXPECT_LT(s.header.stamp.toSec(), time + 1.0) << "a stride ends late";
    EXPECT_LT(speed(), 0.1);
  }
  bool sentStandAfter(double time, double* stamp = nullptr) const {
    for (const auto& c : commands_) {
      if (c.f == 0.0 && c.header.stamp.toSec() >= time) {
        if (stamp) *stamp = c.header.stamp.toSec();
        return true;
      }
    }
    return false;
  }

  void onOdom(const nav_msgs::Odometry::ConstPtr& m) {
    if (have_odom_) {
      yaw_ += std::remainder(yawOf(m->pose.pose.orientation) - yawOf(odom_.pose.pose.orientation), 2.0 * M_PI);
    }
    odom_ = *m;
    have_odom_ = true;
    if (driving_) twist_pub_.publish(twist_);
  }
  void onStride(const llama_msgs::StrideReport::ConstPtr& m) { strides_.push_back(*m); }
  void onCommand(const llama_msgs::GaitCommand::ConstPtr& m) { commands_.push_back(*m); }
  double speed() const { return std::hypot(odom_.twist.twist.linear.x, odom_.twist.twist.linear.y); }
  double x() const { return odom_.pose.pose.position.x; }
  double y() const { return odom_.pose.pose.position.y; }
  double heading() const { return yawOf(odom_.pose.pose.orientation); }

  ros::NodeHandle nh_;
  ros::Publisher twist_pub_;
  ros::Subscriber odom_sub_, stride_sub_, command_sub_;
  nav_msgs::Odometry odom_;
  geometry_msgs::Twist twist_;
  double yaw_ = 0.0;  // heading change since the fixture's first odometry, unwrapped [rad]
  bool have_odom_ = false, driving_ = false;
  std::vector<llama_msgs::StrideReport> strides_;
  std::vector<llama_msgs::GaitCommand> commands_;
};

TEST_F(TwistToGaitTest, AYawRateAloneTurnsInPlaceAndAZeroTwistStandsTheRobot) {
  const double t0 = now(), x0 = x(), y0 = y(), yaw0 = yaw_;
  double drift = 0.0;
  const double end = t0 + 4.0;
  twist_.angular.z = 1.0;
  driving_ = true;
  ASSERT_TRUE(waitFor(
      [&] {
        drift = std::max(drift, std::hypot(x() - x0, y() - y0));
        return now() >= end;
      },
      50.0));
  driving_ = false;
  std::printf("[ turn     ] wz 1.0 rad/s for 4 s: yaw %+.3f rad, trunk drift up to %.3f m\n", yaw_ - yaw0, drift);
  EXPECT_GT(yaw_ - yaw0, 1.0);  // counter-clockwise
  EXPECT_LT(drift, 0.3);
  expectGait(t0, llama_msgs::GaitCommand::TURN);
  EXPECT_FALSE(sentStandAfter(t0)) << "stood while the twists came";
  // A zero twist: one stand command at once, then the strides stop.
  const double t_zero = now();
  drive(0.0, 0.0, 0.0, 0.2);
  EXPECT_TRUE(sentStandAfter(t_zero));
  expectStandsAfter(t_zero);
}

TEST_F(TwistToGaitTest, ALateralSpeedAloneStepsLeftAndNoTwistForTheTimeoutStandsTheRobot) {
  const double t0 = now(), x0 = x(), y0 = y(), yaw0 = yaw_, heading0 = heading();
  drive(0.0, 0.5, 0.0, 4.0);
  // Displacement in the start heading's frame: + left.
  const double left = -std::sin(heading0) * (x() - x0) + std::cos(heading0) * (y() - y0);
  std::printf("[ sidestep ] vy 0.5 m/s for 4 s: left %+.3f m, heading change %+.3f rad\n", left, yaw_ - yaw0);
  EXPECT_GT(left, 0.5);
  EXPECT_LT(std::abs(yaw_ - yaw0), 0.3);
  expectGait(t0, llama_msgs::GaitCommand::SIDESTEP);
  EXPECT_FALSE(sentStandAfter(t0)) << "stood while the twists came";
  // Silence: the stand comes after the timeout, not before.
  const double t_last = now();
  idle(kTimeout + 0.5);
  double stamp = 0.0;
  ASSERT_TRUE(sentStandAfter(t_last, &stamp)) << "no stand command after the twists stopped";
  std::printf("[ timeout  ] stand sent %.3f s after the last twist\n", stamp - t_last);
  EXPECT_GE(stamp, t_last + kTimeout);
  expectStandsAfter(stamp);
}

TEST_F(TwistToGaitTest, AForwardSpeedTrotsForward) {
  const double t0 = now(), x0 = x(), y0 = y(), yaw0 = yaw_, heading0 = heading();
  drive(1.0, 0.0, 0.0, 4.0);
  const double ahead = std::cos(heading0) * (x() - x0) + std::sin(heading0) * (y() - y0);
  std::printf("[ trot     ] vx 1.0 m/s for 4 s: ahead %+.3f m, heading change %+.3f rad\n", ahead, yaw_ - yaw0);
  EXPECT_GT(ahead, 1.5);
  EXPECT_LT(std::abs(yaw_ - yaw0), 0.3);
  expectGait(t0, llama_msgs::GaitCommand::TROT);
  const double t_zero = now();
  drive(0.0, 0.0, 0.0, 0.2);
  EXPECT_TRUE(sentStandAfter(t_zero));
  expectStandsAfter(t_zero);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_twist_to_gait");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}

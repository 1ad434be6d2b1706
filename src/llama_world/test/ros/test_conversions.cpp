// The world types' message conversions: round trips, and the grids a planner must refuse.
#include <gtest/gtest.h>

#include <cmath>

#include "llama_world/ros/conversions.h"

namespace llama_world {
namespace {

TEST(Conversions, StrideRecordRoundTripsThroughItsMessage) {
  StrideRecord r;
  r.index = 7;
  r.strides_since_change = 2;
  r.f = 3.5;
  r.dy = -0.06;
  r.gait = Gait::kSidestep;  // a record names one parameter; the conversion does not care
  r.yaw = 0.25;
  r.lateral = -0.04;
  r.start_time = 12.25;
  r.duration = 0.28;
  r.start_pose = {1.0, -2.0, 0.5};
  r.end_pose = {1.3, -1.9, 0.55};
  r.vx = 1.1;
  r.vy = -0.02;
  r.omega = 0.18;
  r.mean_power = 910.0;
  r.energy = 254.8;
  const llama_msgs::StrideReport m = toMsg(r, "odom");
  EXPECT_DOUBLE_EQ(m.header.stamp.toSec(), 12.53);  // the stride's end
  EXPECT_EQ(m.header.frame_id, "odom");
  EXPECT_DOUBLE_EQ(m.end_pose.theta, 0.55);
  const StrideRecord back = fromMsg(m);
  EXPECT_EQ(back.index, 7);
  EXPECT_EQ(back.strides_since_change, 2);
  EXPECT_NEAR(back.start_time, r.start_time, 1e-9);  // ros::Time keeps whole nanoseconds
  EXPECT_TRUE(back.start_pose == r.start_pose);
  EXPECT_TRUE(back.end_pose == r.end_pose);
  EXPECT_EQ(back.mean_power, r.mean_power);
  EXPECT_EQ(back.energy, r.energy);
  EXPECT_EQ(back.command(), r.command());

  llama_msgs::StrideReport unknown = m;
  unknown.gait = 9;
  EXPECT_STREQ(gaitName(fromMsg(unknown).gait), "unknown");  // never read as a trot
}

TEST(Conversions, GridRoundTripsAndBadGridsAreRefused) {
  OccupancyGrid g;
  g.resolution = 0.5;
  g.origin_x = -1.0;
  g.origin_y = 2.0;
  g.width = 3;
  g.height = 2;
  g.data = {0, 100, -1, 0, 0, 100};
  nav_msgs::OccupancyGrid m = toMsg(g);
  OccupancyGrid back;
  ASSERT_TRUE(fromMsg(m, &back).ok());
  EXPECT_EQ(back.data, g.data);
  EXPECT_EQ(back.width, 3);
  EXPECT_DOUBLE_EQ(back.origin_y, 2.0);

  nav_msgs::OccupancyGrid rotated = m;
  rotated.info.origin.orientation.z = std::sin(0.25);
  rotated.info.origin.orientation.w = std::cos(0.25);
  EXPECT_EQ(fromMsg(rotated, &back).error, "map origin must not be rotated");
  nav_msgs::OccupancyGrid short_data = m;
  short_data.data.pop_back();
  EXPECT_EQ(fromMsg(short_data, &back).error, "map data size does not match width x height");
  nav_msgs::OccupancyGrid empty = m;
  empty.info.width = 0;
  EXPECT_FALSE(fromMsg(empty, &back).ok());
}

}  // namespace
}  // namespace llama_world

#include <gtest/gtest.h>
#include <cmath>

#include <llama_msgs/MakeStridePlan.h>
#include <nav_msgs/GetPlan.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <visualization_msgs/MarkerArray.h>

#include "sbmpo_planner/plan_io.h"
#include "sbmpo_planner/ros/conversions.h"

namespace sbmpo_planner {
namespace {

class PlannerNodeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    llama_world::Scenario sc;
    ASSERT_TRUE(llama_world::loadScenario(scenariosDir() + "/gap.yaml", &sc).ok());
    problem_ = problemFromScenario(sc);
    map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("/map", 1, true);
    nav_msgs::OccupancyGrid map = toMsg(problem_.grid);
    map.header.frame_id = "map";
    map.header.stamp = ros::Time::now();
    map_pub_.publish(map);
    path_sub_ = nh_.subscribe("/sbmpo_planner/plan", 1, &PlannerNodeTest::onPath, this);
    tree_sub_ = nh_.subscribe("/sbmpo_planner/search_tree", 1, &PlannerNodeTest::onTree, this);
    stride_sub_ = nh_.subscribe("/sbmpo_planner/stride_plan", 1, &PlannerNodeTest::onStridePlan, this);
    ASSERT_TRUE(ros::service::waitForService("/sbmpo_planner/make_plan", ros::Duration(30.0)));
    ASSERT_TRUE(ros::service::waitForService("/sbmpo_planner/make_stride_plan", ros::Duration(30.0)));
  }

  template <typename Predicate>
  bool waitFor(Predicate done, double seconds) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
    while (!done() && ros::WallTime::now() < end) {
      ros::spinOnce();
      ros::WallDuration(0.01).sleep();
    }
    return done();
  }

  nav_msgs::GetPlan request(const Pose2D& start, const Pose2D& goal) const {
    nav_msgs::GetPlan srv;
    srv.request.start = poseStamped(start, "map", ros::Time::now());
    srv.request.goal = poseStamped(goal, "map", ros::Time::now());
    srv.request.tolerance = static_cast<float>(problem_.goal.tolerance);
    return srv;
  }

  /// Calls ~make_plan until the node has received the map (the first call may come before it).
  bool planWhenMapArrived(nav_msgs::GetPlan* srv) {
    return waitFor(
        [&] { return ros::service::call("/sbmpo_planner/make_plan", *srv) && !srv->response.plan.poses.empty(); },
        20.0);
  }

  void onPath(const nav_msgs::Path::ConstPtr& m) { path_ = m; }
  void onTree(const visualization_msgs::MarkerArray::ConstPtr& m) { tree_ = m; }
  void onStridePlan(const llama_msgs::StridePlan::ConstPtr& m) { stride_plan_ = m; }

  ros::NodeHandle nh_;
  PlanningProblem problem_;
  ros::Publisher map_pub_;
  ros::Subscriber path_sub_, tree_sub_, stride_sub_;
  nav_msgs::Path::ConstPtr path_;
  visualization_msgs::MarkerArray::ConstPtr tree_;
  llama_msgs::StridePlan::ConstPtr stride_plan_;
};

TEST_F(PlannerNodeTest, PlansOnThePublishedMapAndPublishesPathAndTree) {
  nav_msgs::GetPlan srv = request(problem_.start, {problem_.goal.x, problem_.goal.y, 0.0});
  ASSERT_TRUE(planWhenMapArrived(&srv));
  const auto& poses = srv.response.plan.poses;
  EXPECT_EQ(srv.response.plan.header.frame_id, "map");
  EXPECT_NEAR(poses.front().pose.position.x, problem_.start.x, 1e-9);
  EXPECT_LT(std::hypot(poses.back().pose.position.x - problem_.goal.x, poses.back().pose.position.y - problem_.goal.y),
            problem_.goal.tolerance + 1e-9);
  // Through the gap of the wall at x = 8 m (between y = 2.4 and 3.6).
  for (size_t i = 1; i < poses.size(); ++i) {
    const auto& a = poses[i - 1].pose.position;
    const auto& b = poses[i].pose.position;
    if (a.x < 8.0 && b.x >= 8.0) {
      EXPECT_GT(a.y, 2.4);
      EXPECT_LT(a.y, 3.6);
    }
  }
  ASSERT_TRUE(waitFor([&] { return path_ && tree_ && stride_plan_; }, 10.0));
  EXPECT_EQ(path_->poses.size(), poses.size());
  ASSERT_GE(tree_->markers.size(), 2u);
  EXPECT_GT(tree_->markers[0].points.size(), 2 * poses.size());  // the tree holds more than the plan
  EXPECT_EQ(stride_plan_->status, "exact");
  EXPECT_EQ(stride_plan_->strides.size() + 1, poses.size());
  EXPECT_GT(stride_plan_->predicted_energy, 0.0);
}

TEST_F(PlannerNodeTest, MakeStridePlanHonoursTheCostAndRefusesBadStarts) {
  nav_msgs::GetPlan warmup = request(problem_.start, {problem_.goal.x, problem_.goal.y, 0.0});
  ASSERT_TRUE(planWhenMapArrived(&warmup));
  llama_msgs::MakeStridePlan srv;
  srv.request.start = poseStamped(problem_.start, "map", ros::Time::now());
  srv.request.goal = poseStamped({problem_.goal.x, problem_.goal.y, 0.0}, "map", ros::Time::now());
  srv.request.cost = "distance";
  ASSERT_TRUE(ros::service::call("/sbmpo_planner/make_stride_plan", srv));
  EXPECT_TRUE(srv.response.success) << srv.response.message;
  EXPECT_EQ(srv.response.plan.cost, "distance");
  ASSERT_FALSE(srv.response.plan.strides.empty());
  for (const auto& s : srv.response.plan.strides) {
    EXPECT_GE(s.f, 2.5);
    EXPECT_LE(s.f, 4.74);
    EXPECT_NEAR(s.duration, 1.0 / s.f, 1e-12);
  }
  // The request's tolerance is the goal radius the plan must end in (0: the planner's goal_tolerance).
  std::size_t strides_wide = 0, strides_narrow = 0;
  for (const float tolerance : {0.25f, 1.5f}) {
    srv.request.tolerance = tolerance;
    ASSERT_TRUE(ros::service::call("/sbmpo_planner/make_stride_plan", srv));
    ASSERT_TRUE(srv.response.success) << srv.response.message;
    ASSERT_FALSE(srv.response.plan.strides.empty());
    const geometry_msgs::Pose2D& end = srv.response.plan.strides.back().pose;
    EXPECT_LE(std::hypot(end.x - problem_.goal.x, end.y - problem_.goal.y), tolerance + 1e-6) << tolerance;
    (tolerance > 1.0f ? strides_wide : strides_narrow) = srv.response.plan.strides.size();
  }
  EXPECT_LT(strides_wide, strides_narrow);  // the wider region is reached sooner
  srv.request.tolerance = 0.0f;
  srv.request.start = poseStamped({8.0, 0.0, 0.0}, "map", ros::Time::now());  // inside the wall
  ASSERT_TRUE(ros::service::call("/sbmpo_planner/make_stride_plan", srv));
  EXPECT_FALSE(srv.response.success);
  EXPECT_NE(srv.response.message.find("invalid_start"), std::string::npos) << srv.response.message;
  nav_msgs::GetPlan bad = request({8.0, 0.0, 0.0}, {problem_.goal.x, problem_.goal.y, 0.0});
  ASSERT_TRUE(ros::service::call("/sbmpo_planner/make_plan", bad));
  EXPECT_TRUE(bad.response.plan.poses.empty());
}

TEST_F(PlannerNodeTest, TakesRequestPosesInOtherFramesThroughTf) {
  nav_msgs::GetPlan warmup = request(problem_.start, {problem_.goal.x, problem_.goal.y, 0.0});
  ASSERT_TRUE(planWhenMapArrived(&warmup));
  // "site": 2 m east and 1 m south of the map's origin, turned a quarter turn to the left, so a map
  // point (x, y) is the site point (y + 1, 2 - x) and a map heading h is h - pi/2 there.
  tf2_ros::StaticTransformBroadcaster broadcaster;
  geometry_msgs::TransformStamped site;
  site.header.stamp = ros::Time::now();
  site.header.frame_id = "map";
  site.child_frame_id = "site";
  site.transform.translation.x = 2.0;
  site.transform.translation.y = -1.0;
  site.transform.rotation.z = std::sin(M_PI / 4.0);
  site.transform.rotation.w = std::cos(M_PI / 4.0);
  broadcaster.sendTransform(site);
  auto in_site = [](const Pose2D& m) { return Pose2D{m.y + 1.0, 2.0 - m.x, m.yaw - M_PI / 2.0}; };
  nav_msgs::GetPlan srv = request(problem_.start, {problem_.goal.x, problem_.goal.y, 0.0});
  srv.request.start = poseStamped(in_site(problem_.start), "site", ros::Time::now());
  srv.request.goal = poseStamped(in_site({problem_.goal.x, problem_.goal.y, 0.0}), "site", ros::Time::now());
  // The listener may need a moment for the static transform.
  ASSERT_TRUE(waitFor(
      [&] { return ros::service::call("/sbmpo_planner/make_plan", srv) && !srv.response.plan.poses.empty(); }, 10.0));
  const auto& poses = srv.response.plan.poses;
  EXPECT_EQ(srv.response.plan.header.frame_id, "map");  // plans come in the map's frame
  EXPECT_NEAR(poses.front().pose.position.x, problem_.start.x, 1e-9);
  EXPECT_NEAR(poses.front().pose.position.y, problem_.start.y, 1e-9);
  EXPECT_NEAR(stateFromPose(poses.front().pose).yaw, problem_.start.yaw, 1e-9);
  EXPECT_EQ(poses.size(), warmup.response.plan.poses.size());  // the same problem as in the map's frame
  EXPECT_LT(std::hypot(poses.back().pose.position.x - problem_.goal.x, poses.back().pose.position.y - problem_.goal.y),
            problem_.goal.tolerance + 1e-9);
  // A frame tf does not know: no plan (make_stride_plan says why).
  llama_msgs::MakeStridePlan stride;
  stride.request.start = poseStamped(problem_.start, "map", ros::Time::now());
  stride.request.goal = poseStamped({problem_.goal.x, problem_.goal.y, 0.0}, "nowhere", ros::Time::now());
  ASSERT_TRUE(ros::service::call("/sbmpo_planner/make_stride_plan", stride));
  EXPECT_FALSE(stride.response.success);
  EXPECT_NE(stride.response.message.find("goal: no transform from 'nowhere' to 'map'"), std::string::npos)
      << stride.response.message;
}

}  // namespace
}  // namespace sbmpo_planner

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_planner_node");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}

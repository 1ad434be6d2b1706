#include <gtest/gtest.h>
#include <ros/ros.h>
#include <pluginlib/class_loader.hpp>

#include <algorithm>

#include "sbmpo_planner/plan_io.h"
#include "sbmpo_planner/ros/base_global_planner.h"
#include "sbmpo_planner/ros/conversions.h"

namespace sbmpo_planner {
namespace {

TEST(SbmpoGlobalPlannerPlugin, LoadsByNameAndPlans) {
  pluginlib::ClassLoader<BaseGlobalPlanner> loader("sbmpo_planner", "sbmpo_planner::BaseGlobalPlanner");
  const std::vector<std::string> classes = loader.getDeclaredClasses();
  EXPECT_NE(std::find(classes.begin(), classes.end(), "sbmpo_planner/SbmpoGlobalPlanner"), classes.end());
  std::shared_ptr<BaseGlobalPlanner> planner = loader.createSharedInstance("sbmpo_planner/SbmpoGlobalPlanner");
  ASSERT_TRUE(planner);

  llama_world::Scenario sc;
  ASSERT_TRUE(llama_world::loadScenario(scenariosDir() + "/scattered.yaml", &sc).ok());
  const PlanningProblem problem = problemFromScenario(sc);
  auto costmap = std::make_shared<Costmap>();
  costmap->update(problem.grid, "map");
  planner->initialize("sbmpo", costmap);

  std::vector<geometry_msgs::PoseStamped> plan;
  double cost = 0.0;
  const ros::Time now = ros::Time::now();
  ASSERT_TRUE(planner->makePlan(poseStamped(problem.start, "map", now),
                                poseStamped({sc.goal.x, sc.goal.y, 0.0}, "map", now), plan, cost));
  ASSERT_GE(plan.size(), 2u);
  EXPECT_GT(cost, 0.0);
  EXPECT_LT(std::hypot(plan.back().pose.position.x - sc.goal.x, plan.back().pose.position.y - sc.goal.y), 0.5 + 1e-9);
  std::vector<geometry_msgs::PoseStamped> plain;
  EXPECT_TRUE(planner->makePlan(poseStamped(problem.start, "map", now),
                                poseStamped({sc.goal.x, sc.goal.y, 0.0}, "map", now), plain));
  EXPECT_EQ(plain.size(), plan.size());
  // Inside a cylinder (3, 0.6): refused.
  EXPECT_FALSE(planner->makePlan(poseStamped({3.0, 0.6, 0.0}, "map", now),
                                 poseStamped({sc.goal.x, sc.goal.y, 0.0}, "map", now), plan));
  EXPECT_TRUE(plan.empty());
  // A pose in another frame: refused.
  EXPECT_FALSE(planner->makePlan(poseStamped(problem.start, "odom", now),
                                 poseStamped({sc.goal.x, sc.goal.y, 0.0}, "map", now), plan));
}

}  // namespace
}  // namespace sbmpo_planner

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_plugin");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}

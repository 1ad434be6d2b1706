// The pluginlib export of SbmpoGlobalPlanner, in its own library so that executables linking the
// wrapper directly do not also carry a plugin factory.
#include <pluginlib/class_list_macros.hpp>

#include "sbmpo_planner/ros/sbmpo_global_planner.h"

PLUGINLIB_EXPORT_CLASS(sbmpo_planner::SbmpoGlobalPlanner, sbmpo_planner::BaseGlobalPlanner)

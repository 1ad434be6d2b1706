// The pluginlib export of SbmpcFollower (sbmpc_follower_plugin.xml), which llama_sim_run loads as
// "sbmpo_planner/SbmpcFollower" through llama_bullet_sim's PlanFollower base class.
#include <pluginlib/class_list_macros.hpp>

#include "sbmpo_planner/sbmpc_follower.h"

PLUGINLIB_EXPORT_CLASS(sbmpo_planner::SbmpcFollower, llama_bullet_sim::PlanFollower)

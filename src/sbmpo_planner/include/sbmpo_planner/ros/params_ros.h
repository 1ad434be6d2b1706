#pragma once

#include <ros/node_handle.h>

#include <string>

#include "sbmpo_planner/params.h"

namespace sbmpo_planner {

/// Settings of the ROS wrapper around the planner.
struct PlannerRosParams {
  PlannerParams planner;                 //!< the keys of config/sbmpo.yaml
  std::string model_file;                //!< stride model; empty: the installed default
  std::string global_frame = "map";      //!< frame of plans and of the map
  std::string base_frame = "base_link";  //!< robot frame for requests without a start
  bool publish_tree = true;              //!< publish ~search_tree after each plan
  int tree_max_edges = 50000;            //!< cap of tree edges drawn
  Status validate() const;
};

/// Reads PlannerRosParams from @p nh (planner keys as in config/sbmpo.yaml, footprint as
/// footprint/length etc.); missing keys keep their defaults; the result is validated.
Status loadParams(const ros::NodeHandle& nh, PlannerRosParams* params);

}  // namespace sbmpo_planner

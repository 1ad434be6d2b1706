#pragma once

#include <llama_msgs/PredictStride.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>

#include <memory>
#include <mutex>
#include <string>

#include "stride_model/stride_model.h"

namespace stride_model {

/// Serves a StrideModel over ROS:
///  - ~predict (llama_msgs/PredictStride): success = false with a message for out-of-domain controls;
///  - ~reload (std_srvs/Trigger): loads the file named by ~model_path again (the parameter may have
///    been changed); on failure the previous model keeps serving.
/// Parameter ~model_path (default: defaultModelFile()).
class StrideModelRos {
 public:
  /// Loads the model; on failure status() holds the error (logged) and no service is offered.
  StrideModelRos(ros::NodeHandle nh, ros::NodeHandle pnh);
  const Status& status() const { return status_; }

 private:
  bool predict(llama_msgs::PredictStride::Request& req, llama_msgs::PredictStride::Response& res);
  bool reload(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  Status loadFromParam(std::string* path);
  std::shared_ptr<const StrideModel> current() const;

  ros::NodeHandle nh_, pnh_;
  mutable std::mutex mutex_;  // guards model_ (services may run on several spinner threads)
  std::shared_ptr<const StrideModel> model_;
  Status status_;
  ros::ServiceServer predict_srv_, reload_srv_;
};

}  // namespace stride_model

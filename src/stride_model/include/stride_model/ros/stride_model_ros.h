#pragma once

#include <llama_msgs/PredictStride.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>

#include <array>
#include <memory>
#include <mutex>
#include <string>

#include "stride_model/stride_model.h"

namespace stride_model {

/// Serves the StrideModel of every gait over ROS:
///  - ~predict (llama_msgs/PredictStride): the model of the request's gait at (f, its parameter);
///    success = false with a message for out-of-domain controls, another gait's parameter or an
///    unknown gait;
///  - ~reload (std_srvs/Trigger): loads the files named by the parameters again (they may have been
///    changed); on failure the previous models keep serving.
/// Parameters ~model_path (the trot's; default: defaultModelFile()), ~turn_model_path and
/// ~sidestep_model_path (default: defaultModelFile(gait)). Each file must hold its gait's model.
class StrideModelRos {
 public:
  /// Loads the model; on failure status() holds the error (logged) and no service is offered.
  StrideModelRos(ros::NodeHandle nh, ros::NodeHandle pnh);
  const Status& status() const { return status_; }

 private:
  bool predict(llama_msgs::PredictStride::Request& req, llama_msgs::PredictStride::Response& res);
  bool reload(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  Status loadFromParam(std::string* path);
  std::shared_ptr<const StrideModel> current(Gait gait) const;

  ros::NodeHandle nh_, pnh_;
  mutable std::mutex mutex_;  // guards model_ (services may run on several spinner threads)
  std::array<std::shared_ptr<const StrideModel>, llama_world::kNumGaits> models_;
  Status status_;
  ros::ServiceServer predict_srv_, reload_srv_;
};

}  // namespace stride_model

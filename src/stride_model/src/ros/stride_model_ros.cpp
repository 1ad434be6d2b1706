#include "stride_model/ros/stride_model_ros.h"

namespace stride_model {

StrideModelRos::StrideModelRos(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  std::string path;
  status_ = loadFromParam(&path);
  if (!status_.ok()) {
    ROS_FATAL_STREAM("stride_model_node: " << status_.error);
    return;
  }
  const ModelMetadata& md = current()->metadata();
  ROS_INFO_STREAM("stride_model_node: serving " << path << " (source " << md.source << ", " << md.samples
                                                << " samples, validation R^2 " << md.r2_validation << ")");
  predict_srv_ = pnh_.advertiseService("predict", &StrideModelRos::predict, this);
  reload_srv_ = pnh_.advertiseService("reload", &StrideModelRos::reload, this);
}

Status StrideModelRos::loadFromParam(std::string* path) {
  pnh_.param<std::string>("model_path", *path, defaultModelFile());
  auto model = std::make_shared<StrideModel>();
  const Status s = StrideModel::load(*path, model.get());
  if (!s.ok()) return s;
  std::lock_guard<std::mutex> lock(mutex_);
  model_ = std::move(model);
  return Status::success();
}

std::shared_ptr<const StrideModel> StrideModelRos::current() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return model_;
}

bool StrideModelRos::predict(llama_msgs::PredictStride::Request& req, llama_msgs::PredictStride::Response& res) {
  Prediction p{};
  const Status s = current()->predictChecked(req.f, req.dy, &p);
  res.success = s.ok();
  res.message = s.error;
  if (s.ok()) {
    res.omega = p.omega;
    res.vx = p.vx;
    res.vy = p.vy;
    res.power = p.power;
  }
  return true;
}

bool StrideModelRos::reload(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  std::string path;
  const Status s = loadFromParam(&path);
  res.success = s.ok();
  res.message = s.ok() ? "loaded " + path : "reload failed, still serving the previous model: " + s.error;
  if (s.ok())
    ROS_INFO_STREAM("stride_model_node: " << res.message);
  else
    ROS_ERROR_STREAM("stride_model_node: " << res.message);
  return true;
}

}  // namespace stride_model

#include "stride_model/ros/stride_model_ros.h"

namespace stride_model {

StrideModelRos::StrideModelRos(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  std::string path;
  status_ = loadFromParam(&path);
  if (!status_.ok()) {
    ROS_FATAL_STREAM("stride_model_node: " << status_.error);
    return;
  }
  for (int g = 0; g < llama_world::kNumGaits; ++g) {
    const ModelMetadata& md = current(static_cast<Gait>(g))->metadata();
    ROS_INFO_STREAM("stride_model_node: serving the " << llama_world::gaitName(static_cast<Gait>(g)) << " (source "
                                                      << md.source << ", " << md.samples << " samples, validation R^2 "
                                                      << md.r2_validation << ")");
  }
  ROS_INFO_STREAM("stride_model_node: trot model " << path);
  predict_srv_ = pnh_.advertiseService("predict", &StrideModelRos::predict, this);
  reload_srv_ = pnh_.advertiseService("reload", &StrideModelRos::reload, this);
}

Status StrideModelRos::loadFromParam(std::string* path) {
  std::array<std::shared_ptr<const StrideModel>, llama_world::kNumGaits> models;
  for (int g = 0; g < llama_world::kNumGaits; ++g) {
    const Gait gait = static_cast<Gait>(g);
    const std::string param =
        gait == Gait::kTrot ? "model_path" : std::string(llama_world::gaitName(gait)) + "_model_path";
    std::string file;
    pnh_.param<std::string>(param, file, defaultModelFile(gait));
    if (gait == Gait::kTrot) *path = file;
    auto model = std::make_shared<StrideModel>();
    const Status s = StrideModel::load(file, model.get());
    if (!s.ok()) return s;
    if (model->domain().gait != gait) {
      return Status::failure("~" + param + ": " + file + " is a model of the " +
                             llama_world::gaitName(model->domain().gait) + ", not of the " +
                             llama_world::gaitName(gait));
    }
    models[g] = std::move(model);
  }
  std::lock_guard<std::mutex> lock(mutex_);
  models_ = std::move(models);
  return Status::success();
}

std::shared_ptr<const StrideModel> StrideModelRos::current(Gait gait) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return models_[static_cast<int>(gait)];
}

bool StrideModelRos::predict(llama_msgs::PredictStride::Request& req, llama_msgs::PredictStride::Response& res) {
  Prediction p{};
  const llama_world::GaitCommand command{req.f, req.dy, static_cast<Gait>(req.gait), req.yaw, req.lateral};
  Status s;
  if (!llama_world::isGait(command.gait)) {
    s = Status::failure("gait " + std::to_string(req.gait) + " is not TROT (0), TURN (1) or SIDESTEP (2)");
  } else if (const char* stray = llama_world::strayParameter(command)) {
    s = Status::failure(std::string(stray) + " is not a parameter of the " + llama_world::gaitName(command.gait));
  } else {
    s = current(command.gait)->predictChecked(command.f, command.parameter(), &p);
  }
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

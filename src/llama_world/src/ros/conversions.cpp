#include "llama_world/ros/conversions.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace llama_world {

geometry_msgs::Pose2D toMsg(const Pose2D& pose) {
  geometry_msgs::Pose2D m;
  m.x = pose.x;
  m.y = pose.y;
  m.theta = pose.yaw;
  return m;
}

Pose2D fromMsg(const geometry_msgs::Pose2D& msg) { return {msg.x, msg.y, msg.theta}; }

llama_msgs::StrideReport toMsg(const StrideRecord& r, const std::string& frame_id) {
  llama_msgs::StrideReport m;
  m.header.stamp = ros::Time(r.endTime());
  m.header.frame_id = frame_id;
  m.index = static_cast<std::uint32_t>(std::max(0, r.index));
  m.startup = r.startup;
  m.strides_since_change = static_cast<std::uint32_t>(std::max(0, r.strides_since_change));
  m.f = r.f;
  m.dy = r.dy;
  m.gait = static_cast<std::uint8_t>(r.gait);
  m.yaw = r.yaw;
  m.lateral = r.lateral;
  m.duration = r.duration;
  m.start_pose = toMsg(r.start_pose);
  m.end_pose = toMsg(r.end_pose);
  m.vx = r.vx;
  m.vy = r.vy;
  m.omega = r.omega;
  m.mean_power = r.mean_power;
  m.energy = r.energy;
  return m;
}

StrideRecord fromMsg(const llama_msgs::StrideReport& m) {
  StrideRecord r;
  r.index = static_cast<int>(m.index);
  r.startup = m.startup;
  r.strides_since_change = static_cast<int>(m.strides_since_change);
  r.f = m.f;
  r.dy = m.dy;
  r.gait = static_cast<Gait>(m.gait);  // an unknown number stays unknown (gaitName(): "unknown"), never a trot
  r.yaw = m.yaw;
  r.lateral = m.lateral;
  r.duration = m.duration;
  r.start_time = m.header.stamp.toSec() - m.duration;
  r.start_pose = fromMsg(m.start_pose);
  r.end_pose = fromMsg(m.end_pose);
  r.vx = m.vx;
  r.vy = m.vy;
  r.omega = m.omega;
  r.mean_power = m.mean_power;
  r.energy = m.energy;
  return r;
}

nav_msgs::OccupancyGrid toMsg(const OccupancyGrid& grid) {
  nav_msgs::OccupancyGrid m;
  m.info.resolution = static_cast<float>(grid.resolution);
  m.info.width = static_cast<std::uint32_t>(grid.width);
  m.info.height = static_cast<std::uint32_t>(grid.height);
  m.info.origin.position.x = grid.origin_x;
  m.info.origin.position.y = grid.origin_y;
  m.info.origin.orientation.w = 1.0;
  m.data.assign(grid.data.begin(), grid.data.end());
  return m;
}

Status fromMsg(const nav_msgs::OccupancyGrid& msg, OccupancyGrid* grid) {
  const auto& o = msg.info.origin.orientation;
  const double yaw = std::atan2(2.0 * (o.w * o.z + o.x * o.y), 1.0 - 2.0 * (o.y * o.y + o.z * o.z));
  if (std::abs(yaw) > 1e-9 || std::abs(o.x) > 1e-9 || std::abs(o.y) > 1e-9) {
    return Status::failure("map origin must not be rotated");
  }
  if (msg.info.width == 0 || msg.info.height == 0 || !(msg.info.resolution > 0.0f)) {
    return Status::failure("map is empty or has no resolution");
  }
  if (msg.data.size() != static_cast<std::size_t>(msg.info.width) * msg.info.height) {
    return Status::failure("map data size does not match width x height");
  }
  OccupancyGrid g;
  g.resolution = msg.info.resolution;
  g.origin_x = msg.info.origin.position.x;
  g.origin_y = msg.info.origin.position.y;
  g.width = static_cast<int>(msg.info.width);
  g.height = static_cast<int>(msg.info.height);
  g.data.assign(msg.data.begin(), msg.data.end());
  *grid = std::move(g);
  return Status::success();
}

}  // namespace llama_world

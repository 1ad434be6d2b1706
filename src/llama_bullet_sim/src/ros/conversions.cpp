#include "llama_bullet_sim/ros/conversions.h"

#include <cmath>

namespace llama_bullet_sim {

llama_msgs::PowerState toPowerState(const PowerSample& power, double energy, double time) {
  llama_msgs::PowerState m;
  m.header.stamp = ros::Time(time);
  for (int i = 0; i < kNumJoints; ++i) {
    const MotorSample& s = power.motors[i];
    m.joint_names.push_back(llama_description::jointName(i));
    m.motor_torque.push_back(s.torque);
    m.motor_speed.push_back(s.speed);
    m.power.push_back(s.power);
  }
  m.total_power = power.total;
  m.energy = energy;
  return m;
}

visualization_msgs::MarkerArray toMarkers(const std::vector<Obstacle>& obstacles, const std::string& frame_id,
                                          double time) {
  visualization_msgs::MarkerArray array;
  for (size_t i = 0; i < obstacles.size(); ++i) {
    const Obstacle& o = obstacles[i];
    visualization_msgs::Marker m;
    m.header.stamp = ros::Time(time);
    m.header.frame_id = frame_id;
    m.ns = "obstacles";
    m.id = static_cast<int>(i);
    m.action = visualization_msgs::Marker::ADD;
    m.pose.position.x = o.x;
    m.pose.position.y = o.y;
    m.pose.position.z = o.height / 2;
    m.pose.orientation.z = std::sin(o.yaw / 2);
    m.pose.orientation.w = std::cos(o.yaw / 2);
    if (o.type == ObstacleType::kBox) {
      m.type = visualization_msgs::Marker::CUBE;
      m.scale.x = o.size_x;
      m.scale.y = o.size_y;
    } else {
      m.type = visualization_msgs::Marker::CYLINDER;
      m.scale.x = m.scale.y = 2 * o.radius;
    }
    m.scale.z = o.height;
    m.color.r = 0.55f;
    m.color.g = 0.35f;
    m.color.b = 0.2f;
    m.color.a = 0.8f;
    array.markers.push_back(m);
  }
  return array;
}

}  // namespace llama_bullet_sim

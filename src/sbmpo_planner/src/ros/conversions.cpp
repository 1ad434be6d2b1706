#include "sbmpo_planner/ros/conversions.h"

#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

#include <cmath>

namespace sbmpo_planner {
namespace {

geometry_msgs::Quaternion yawQuaternion(double yaw) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(0.5 * yaw);
  q.w = std::cos(0.5 * yaw);
  return q;
}

double quaternionYaw(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

geometry_msgs::Point point(double x, double y, double z = 0.05) {
  geometry_msgs::Point p;
  p.x = x;
  p.y = y;
  p.z = z;
  return p;
}

std_msgs::ColorRGBA rgba(float r, float g, float b, float a) {
  std_msgs::ColorRGBA c;
  c.r = r;
  c.g = g;
  c.b = b;
  c.a = a;
  return c;
}

}  // namespace

Pose2D stateFromPose(const geometry_msgs::Pose& pose) {
  return {pose.position.x, pose.position.y, quaternionYaw(pose.orientation)};
}

Status poseInFrame(const tf2_ros::Buffer& tf, const geometry_msgs::PoseStamped& in, const std::string& frame,
                   double timeout, geometry_msgs::Pose* out) {
  if (in.header.frame_id.empty() || in.header.frame_id == frame) {
    *out = in.pose;
    return Status::success();
  }
  try {
    const geometry_msgs::TransformStamped t =
        tf.lookupTransform(frame, in.header.frame_id, ros::Time(0), ros::Duration(timeout));
    geometry_msgs::Pose pose = in.pose;
    const geometry_msgs::Quaternion& q = pose.orientation;
    if (q.x == 0.0 && q.y == 0.0 && q.z == 0.0 && q.w == 0.0)
      pose.orientation.w = 1.0;  // no rotation, as stateFromPose()
    tf2::doTransform(pose, *out, t);
    return Status::success();
  } catch (const tf2::TransformException& e) {
    return Status::failure("no transform from '" + in.header.frame_id + "' to '" + frame + "': " + e.what());
  }
}

geometry_msgs::PoseStamped poseStamped(const Pose2D& s, const std::string& frame, const ros::Time& stamp) {
  geometry_msgs::PoseStamped p;
  p.header.frame_id = frame;
  p.header.stamp = stamp;
  p.pose.position.x = s.x;
  p.pose.position.y = s.y;
  p.pose.orientation = yawQuaternion(s.yaw);
  return p;
}

std::vector<geometry_msgs::PoseStamped> planPoses(const Plan& plan, const std::string& frame, const ros::Time& stamp) {
  std::vector<geometry_msgs::PoseStamped> poses;
  if (!plan.found()) return poses;
  poses.push_back(poseStamped(plan.start, frame, stamp));
  for (const PlannedStride& s : plan.strides) poses.push_back(poseStamped(s.end, frame, stamp));
  return poses;
}

nav_msgs::Path toPath(const Plan& plan, const std::string& frame, const ros::Time& stamp) {
  nav_msgs::Path path;
  path.header.frame_id = frame;
  path.header.stamp = stamp;
  path.poses = planPoses(plan, frame, stamp);
  return path;
}

llama_msgs::StridePlan toStridePlan(const Plan& plan, const std::string& cost, const std::string& frame,
                                    const ros::Time& stamp) {
  llama_msgs::StridePlan msg;
  msg.header.frame_id = frame;
  msg.header.stamp = stamp;
  msg.cost = cost;
  msg.status = toString(plan.status);
  msg.message = plan.message;
  msg.planning_time_ms = plan.planning_time_ms;
  msg.expansions = static_cast<uint32_t>(plan.expansions);
  msg.start.x = plan.start.x;
  msg.start.y = plan.start.y;
  msg.start.theta = plan.start.yaw;
  msg.predicted_distance = plan.distance;
  msg.predicted_energy = plan.energy;
  msg.predicted_duration = plan.duration;
  for (const PlannedStride& s : plan.strides) {
    llama_msgs::StridePlanElement e;
    e.f = s.control.f;
    e.dy = s.control.dy;
    e.duration = s.duration;
    e.pose.x = s.end.x;
    e.pose.y = s.end.y;
    e.pose.theta = s.end.yaw;
    e.energy = s.energy;
    e.distance = s.length;
    msg.strides.push_back(e);
  }
  return msg;
}

visualization_msgs::MarkerArray treeMarkers(const std::vector<TreeEdge>& tree, const Plan& plan,
                                            const std::string& frame, const ros::Time& stamp, int max_edges) {
  visualization_msgs::MarkerArray array;
  auto marker = [&](int id, const std::string& ns, int type, double scale, const std_msgs::ColorRGBA& color) {
    visualization_msgs::Marker m;
    m.header.frame_id = frame;
    m.header.stamp = stamp;
    m.ns = ns;
    m.id = id;
    m.type = type;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.orientation.w = 1.0;
    m.scale.x = scale;
    m.scale.y = scale;
    m.scale.z = scale;
    m.color = color;
    return m;
  };
  visualization_msgs::Marker free_edges =
      marker(0, "tree", visualization_msgs::Marker::LINE_LIST, 0.01, rgba(0.3f, 0.5f, 0.9f, 0.6f));
  visualization_msgs::Marker blocked =
      marker(1, "tree_blocked", visualization_msgs::Marker::LINE_LIST, 0.01, rgba(0.9f, 0.2f, 0.2f, 0.5f));
  int drawn = 0;
  for (const TreeEdge& e : tree) {
    if (drawn++ >= max_edges) break;
    visualization_msgs::Marker& m = e.blocked ? blocked : free_edges;
    m.points.push_back(point(e.from.x, e.from.y));
    m.points.push_back(point(e.to.x, e.to.y));
  }
  visualization_msgs::Marker path =
      marker(2, "plan", visualization_msgs::Marker::LINE_STRIP, 0.05, rgba(0.0f, 0.8f, 0.8f, 1.0f));
  visualization_msgs::Marker dots =
      marker(3, "plan_strides", visualization_msgs::Marker::SPHERE_LIST, 0.08, rgba(0.0f, 0.6f, 0.6f, 1.0f));
  if (plan.found()) {
    path.points.push_back(point(plan.start.x, plan.start.y, 0.08));
    for (const PlannedStride& s : plan.strides) {
      path.points.push_back(point(s.end.x, s.end.y, 0.08));
      dots.points.push_back(point(s.end.x, s.end.y, 0.08));
    }
  }
  // rviz rejects empty line lists; an empty marker is deleted instead.
  for (visualization_msgs::Marker* m : {&free_edges, &blocked, &path, &dots}) {
    if (m->points.empty() || (m->type == visualization_msgs::Marker::LINE_STRIP && m->points.size() < 2)) {
      m->action = visualization_msgs::Marker::DELETE;
      m->points.clear();
    }
    array.markers.push_back(*m);
  }
  return array;
}

}  // namespace sbmpo_planner

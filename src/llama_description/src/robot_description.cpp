#include "llama_description/robot_description.h"

#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "llama_description/files.h"

#ifndef LLAMA_DESCRIPTION_SHARE_DIR
#error "LLAMA_DESCRIPTION_SHARE_DIR must be defined by the build"
#endif

namespace llama_description {
namespace {

const char* const kJointSuffix[kJointsPerLeg] = {"hip_abad", "hip_pitch", "knee"};

Eigen::Vector3d toEigen(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

}  // namespace

const char* legPrefix(Leg leg) {
  static const char* const kPrefix[kNumLegs] = {"fl", "fr", "rl", "rr"};
  return kPrefix[static_cast<int>(leg)];
}

std::string jointName(int index) {
  return std::string(legPrefix(static_cast<Leg>(index / kJointsPerLeg))) + "_" + kJointSuffix[index % kJointsPerLeg];
}

std::string footLinkName(Leg leg) { return std::string(legPrefix(leg)) + "_foot"; }

std::string defaultUrdfFile() { return std::string(LLAMA_DESCRIPTION_SHARE_DIR) + "/urdf/llama.urdf"; }
std::string defaultMotorsFile() { return std::string(LLAMA_DESCRIPTION_SHARE_DIR) + "/config/motors.yaml"; }
std::string defaultContactFile() { return std::string(LLAMA_DESCRIPTION_SHARE_DIR) + "/config/contact.yaml"; }

JointVector standingPose(const RobotDescription& description, double leg_length) {
  JointVector q = JointVector::Zero();
  for (Leg leg : kAllLegs) {
    const LegGeometry& g = description.legs[static_cast<int>(leg)];
    const double l1 = g.thigh_length, l2 = g.shank_length;
    // Law of cosines for the knee; the hip pitch then puts the foot under the hip.
    const double c = std::clamp((leg_length * leg_length - l1 * l1 - l2 * l2) / (2 * l1 * l2), -1.0, 1.0);
    const double knee = -std::acos(c);
    const double pitch = std::atan2(l2 * std::sin(-knee), l1 + l2 * std::cos(knee));
    q(jointIndex(leg, LegJoint::kHipAbad)) = 0.0;
    q(jointIndex(leg, LegJoint::kHipPitch)) = pitch;
    q(jointIndex(leg, LegJoint::kKnee)) = knee;
  }
  return q;
}

Status loadRobotDescription(const std::string& urdf_file, RobotDescription* description) {
  LLAMA_RETURN_IF_ERROR(refuseNonRegularFile(urdf_file));
  std::ifstream in(urdf_file);
  if (!in) return Status::failure(urdf_file + ": cannot open URDF file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(buffer.str());
  if (!model) return Status::failure(urdf_file + ": not a valid URDF");

  RobotDescription d;
  d.urdf_file = urdf_file;
  std::vector<urdf::LinkSharedPtr> links;
  model->getLinks(links);
  for (const auto& link : links) {
    if (link->inertial) d.total_mass += link->inertial->mass;
  }
  auto base = model->getLink("base_link");
  if (!base || !base->inertial) return Status::failure(urdf_file + ": no base_link with inertia");
  d.trunk_mass = base->inertial->mass;
  auto base_box = base->collision ? std::dynamic_pointer_cast<urdf::Box>(base->collision->geometry) : nullptr;
  if (!base_box) return Status::failure(urdf_file + ": base_link needs a box collision");
  d.trunk_size = toEigen(base_box->dim);

  d.joint_effort_limit = std::numeric_limits<double>::infinity();
  d.joint_velocity_limit = std::numeric_limits<double>::infinity();
  for (Leg leg : kAllLegs) {
    LegGeometry& g = d.legs[static_cast<int>(leg)];
    urdf::JointConstSharedPtr joints[kJointsPerLeg];
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const std::string name = jointName(static_cast<int>(leg) * kJointsPerLeg + j);
      joints[j] = model->getJoint(name);
      if (!joints[j] || joints[j]->type != urdf::Joint::REVOLUTE || !joints[j]->limits) {
        return Status::failure(urdf_file + ": missing revolute joint with limits '" + name + "'");
      }
      d.joint_effort_limit = std::min(d.joint_effort_limit, joints[j]->limits->effort);
      d.joint_velocity_limit = std::min(d.joint_velocity_limit, joints[j]->limits->velocity);
    }
    g.abad_origin = toEigen(joints[0]->parent_to_joint_origin_transform.position);
    g.abad_offset = joints[1]->parent_to_joint_origin_transform.position.y;
    g.thigh_length = -joints[2]->parent_to_joint_origin_transform.position.z;
    g.abad_limits = {joints[0]->limits->lower, joints[0]->limits->upper};
    g.pitch_limits = {joints[1]->limits->lower, joints[1]->limits->upper};
    g.knee_limits = {joints[2]->limits->lower, joints[2]->limits->upper};
    auto foot = model->getLink(footLinkName(leg));
    if (!foot || !foot->parent_joint || !foot->collision) {
      return Status::failure(urdf_file + ": missing foot link '" + footLinkName(leg) + "'");
    }
    g.shank_length = -foot->parent_joint->parent_to_joint_origin_transform.position.z;
    auto sphere = std::dynamic_pointer_cast<urdf::Sphere>(foot->collision->geometry);
    if (!sphere) return Status::failure(urdf_file + ": foot '" + footLinkName(leg) + "' is not a sphere");
    g.foot_radius = sphere->radius;
    if (g.thigh_length <= 0.0 || g.shank_length <= 0.0) {
      return Status::failure(urdf_file + ": leg '" + legPrefix(leg) + "' must point down (-z)");
    }
  }
  *description = d;
  return Status::success();
}

}  // namespace llama_description

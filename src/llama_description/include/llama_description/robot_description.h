#pragma once

#include <Eigen/Core>
#include <array>
#include <string>

#include "llama_description/params.h"

namespace llama_description {

constexpr int kNumLegs = 4;
constexpr int kJointsPerLeg = 3;
constexpr int kNumJoints = kNumLegs * kJointsPerLeg;

/// Leg order used everywhere in the stack (joint vectors, foot arrays).
enum class Leg { kFrontLeft = 0, kFrontRight = 1, kRearLeft = 2, kRearRight = 3 };
/// Joint order inside a leg.
enum class LegJoint { kHipAbad = 0, kHipPitch = 1, kKnee = 2 };

/// Index of a joint in the 12-vector: leg-major, then hip ab/ad, hip pitch, knee.
constexpr int jointIndex(Leg leg, LegJoint joint) {
  return static_cast<int>(leg) * kJointsPerLeg + static_cast<int>(joint);
}
/// "fl", "fr", "rl", "rr".
const char* legPrefix(Leg leg);
/// URDF joint name, e.g. "fl_hip_abad", "fr_hip_pitch", "rl_knee".
std::string jointName(int index);
/// URDF foot link name, e.g. "fl_foot".
std::string footLinkName(Leg leg);
/// All four legs in order, for range-for loops.
constexpr std::array<Leg, kNumLegs> kAllLegs = {Leg::kFrontLeft, Leg::kFrontRight, Leg::kRearLeft, Leg::kRearRight};

/// Geometry of one leg read from the URDF, expressed in base_link at zero joint angles.
struct LegGeometry {
  Eigen::Vector3d abad_origin;  //!< hip ab/ad joint position in base_link [m]
  double abad_offset = 0.0;     //!< lateral (signed y) offset ab/ad axis -> hip pitch joint [m]
  double thigh_length = 0.0;    //!< hip pitch joint -> knee [m]
  double shank_length = 0.0;    //!< knee -> foot centre [m]
  double foot_radius = 0.0;     //!< foot sphere radius [m]
  Eigen::Vector2d abad_limits, pitch_limits, knee_limits;  //!< [rad] lower, upper
};

/// What the controller and simulator need to know of the robot, taken from the URDF.
struct RobotDescription {
  std::string urdf_file;       //!< where it was loaded from
  double total_mass = 0.0;     //!< [kg]
  double trunk_mass = 0.0;     //!< [kg]
  Eigen::Vector3d trunk_size;  //!< trunk collision box [m]
  std::array<LegGeometry, kNumLegs> legs;
  double joint_effort_limit = 0.0;    //!< smallest URDF effort limit [N m]
  double joint_velocity_limit = 0.0;  //!< smallest URDF velocity limit [rad/s]
};

using JointVector = Eigen::Matrix<double, kNumJoints, 1>;

/// Joint angles that put every foot straight below its hip pitch joint at
/// hip-to-toe distance @p leg_length [m] (zero ab/ad). The knee bends backwards
/// (negative knee angle). @pre leg_length is reachable by every leg.
JointVector standingPose(const RobotDescription& description, double leg_length);

/// Parses @p urdf_file with urdfdom and extracts the description. Fails with a
/// message naming the missing link or joint when the file is not a LLAMA model.
Status loadRobotDescription(const std::string& urdf_file, RobotDescription* description);

/// Installed (or source) paths of the package's data files, resolved from the
/// compile-time share directory.
std::string defaultUrdfFile();
std::string defaultMotorsFile();
std::string defaultContactFile();

}  // namespace llama_description

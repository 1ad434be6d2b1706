#include "llama_controller/gait_analysis.h"

#include <Eigen/LU>
#include <algorithm>
#include <limits>

#include "llama_controller/toe_trajectory.h"
#include "llama_controller/trot_controller.h"

namespace llama_controller {

GaitAnalysis analyseGait(const llama_description::RobotDescription& description, const GaitParams& params,
                         const GaitCommand& command, int samples) {
  GaitAnalysis a;
  a.workspace = TrotController::checkWorkspace(description, params);
  a.joint_velocity_limit = description.joint_velocity_limit;
  a.stance_toe_speed = 0.0;
  a.min_leg_length = a.min_u = std::numeric_limits<double>::infinity();
  a.max_leg_length = a.max_u = -std::numeric_limits<double>::infinity();
  const ToeTrajectory trajectory(params.shape());
  for (Leg leg : llama_description::kAllLegs) {
    const LegKinematics k(description.legs[static_cast<int>(leg)]);
    const Eigen::Vector3d& hip = k.geometry().abad_origin;
    const Eigen::Vector2d stroke =
        legStroke(params.shape(), command, leg, Eigen::Vector2d(hip.x(), hip.y() + k.geometry().abad_offset));
    a.stance_toe_speed = std::max(a.stance_toe_speed, stroke.norm() * command.f / params.duty_cycle);
    for (int i = 0; i < samples; ++i) {
      const double phase = i / double(samples);
      const TrajectorySample s = trajectory.sample(phase);
      a.min_u = std::min(a.min_u, s.u);
      a.max_u = std::max(a.max_u, s.u);
      const ToeTarget t = trajectory.target(phase, command.f, stroke, k.geometry().abad_offset);
      const VirtualVector x = k.virtualFromToe(t.position);
      a.min_leg_length = std::min(a.min_leg_length, x(kVirtualR));
      a.max_leg_length = std::max(a.max_leg_length, x(kVirtualR));
      LegJointVector q;
      if (!k.jointAngles(x, &q).ok()) continue;  // reported by the workspace check
      const LegJointVector qd = k.jacobian(q).inverse() * k.virtualRateFromToe(x, t.velocity);
      a.peak_joint_speed = a.peak_joint_speed.cwiseMax(qd.cwiseAbs());
    }
  }
  return a;
}

}  // namespace llama_controller

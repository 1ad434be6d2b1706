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
  a.stance_toe_speed = params.stroke_length * command.f / params.duty_cycle;
  a.min_leg_length = a.min_u = std::numeric_limits<double>::infinity();
  a.max_leg_length = a.max_u = -std::numeric_limits<double>::infinity();
  const ToeTrajectory trajectory(params.shape());
  for (Leg leg : llama_description::kAllLegs) {
    const LegKinematics k(description.legs[static_cast<int>(leg)]);
    for (int i = 0; i < samples; ++i) {
      const double phase = i / double(samples);
      const TrajectorySample s = trajectory.sample(phase);
      a.min_u = std::min(a.min_u, s.u);
      a.max_u = std::max(a.max_u, s.u);
      const ToeTarget t = trajectory.target(phase, command.f, command.dy, dySign(leg), k.geometry().abad_offset);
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

#include "llama_controller/trot_controller.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace llama_controller {
namespace {

using llama_description::jointIndex;
using llama_description::kAllLegs;
using llama_description::LegJoint;
using llama_description::RobotDescription;

const GaitParams& validated(const GaitParams& params) {
  const Status s = params.validate();
  if (!s.ok()) throw std::invalid_argument("TrotController: " + s.error);
  return params;
}

// Phase samples per cycle for the workspace check, besides the three points.
constexpr int kWorkspaceSamples = 400;
// The turn's and the sidestep's fore-aft stroke correction removes this fraction of the last stride's
// forward drift per stride: it settles within a few strides and never overshoots.
constexpr double kDriftCorrectionGain = 0.5;
// ... and is at most this fraction of L_stroke.
constexpr double kDriftCorrectionLimit = 0.25;

}  // namespace

double lateralReference(const GaitCommand& command) {
  return command.gait == Gait::kSidestep ? 2.0 * command.lateral * command.f : 0.0;
}

TrunkMotion trunkMotion(const RobotState& state) {
  const Eigen::Matrix3d rot = state.base_orientation.toRotationMatrix();
  TrunkMotion m;
  m.roll = std::atan2(rot(2, 1), rot(2, 2));
  m.pitch = -std::asin(std::clamp(rot(2, 0), -1.0, 1.0));
  m.angular_velocity = rot.transpose() * state.base_angular_velocity;
  m.linear_velocity = rot.transpose() * state.base_linear_velocity;
  return m;
}

Eigen::Vector3d trunkFeedbackOffset(const GaitParams& params, const Eigen::Vector3d& hip, const TrunkMotion& m,
                                    double lateral_reference) {
  // Height of the hip above the trunk's level pose, small angles: y sin(roll) - x sin(pitch).
  const double height = hip.y() * m.roll - hip.x() * m.pitch;
  const double height_rate = hip.y() * m.angular_velocity.x() - hip.x() * m.angular_velocity.y();
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  offset.y() = params.lateral_velocity_gain * (m.linear_velocity.y() - lateral_reference);
  // A toe target lower in the hip frame is a longer leg: it lifts a hip that is low.
  offset.z() = params.attitude_gain * height + params.attitude_damping * height_rate;
  return offset;
}

TrotController::TrotController(const RobotDescription& description, const GaitParams& params)
    : TrotController(description, params, params.initialCommand()) {}

TrotController::TrotController(const RobotDescription& description, const GaitParams& params,
                               const GaitCommand& initial)
    : params_(validated(params)),
      gains_(params.gains()),
      trajectory_(params.shape()),
      schedule_(params.startup_duration, initial),
      legs_{LegKinematics(description.legs[0]), LegKinematics(description.legs[1]), LegKinematics(description.legs[2]),
            LegKinematics(description.legs[3])} {}

void TrotController::reset(const RobotState& state) {
  schedule_.reset(state.time);
  status_.fill(LegStatus());
  yaw_integral_ = stride_duration_ = stride_yaw_rate_ = forward_integral_ = drift_correction_ = 0.0;
  reference_start_ = reference_end_ = 0.0;
  last_time_ = state.time;
  started_ = true;
}

void TrotController::setCommand(const GaitCommand& command) {
  // The clamped command is always finite with f > 0, so the schedule accepts it.
  schedule_.setCommand(clampToDomain(command, &command_warning_));
}

ToeTarget TrotController::legTarget(Leg leg, double leg_phase, const LegKinematics& kinematics) const {
  const double offset = kinematics.geometry().abad_offset;
  ToeTarget target;
  if (schedule_.inStartup()) {
    target.position = trajectory_.standPoint(offset);
    target.stance = true;
    return target;
  }
  const double stride_phase = schedule_.stridePhase();
  const GaitCommand& command = schedule_.activeCommand();
  const Eigen::Vector3d& hip = kinematics.geometry().abad_origin;
  const double stroke_scale = innerStrokeScale(trajectory_.shape(), command.f, command.dy, stride_yaw_rate_,
                                               params_.inner_stroke_gain, hip.y() + offset, hip.x());
  const Eigen::Vector2d toe(hip.x(), hip.y() + offset);
  const Eigen::Vector2d stroke =
      legStroke(trajectory_.shape(), command, leg, toe, stroke_scale) + Eigen::Vector2d(drift_correction_, 0.0);
  target = trajectory_.target(leg_phase, command.f, stroke, offset);
  if (schedule_.strideIndex() == 1) {
    // Amplitude ramp a = stride phase over the first stride (da/dt = f).
    const Eigen::Vector3d stand = trajectory_.standPoint(offset);
    const Eigen::Vector3d excursion = target.position - stand;
    target.position = stand + stride_phase * excursion;
    target.velocity = stride_phase * target.velocity + command.f * excursion;
  }
  return target;
}

void TrotController::updateDriftCorrection(double forward_velocity) {
  const GaitCommand& command = schedule_.activeCommand();
  if (command.gait == Gait::kTrot || schedule_.strideIndex() <= 1) {
    drift_correction_ = 0.0;  // the trot's stroke is the paper's; stride 1 (the ramp) starts from rest
    return;
  }
  // A trunk carried by the planted toes moves 2 f stroke per second (two sweeps per stride).
  const double limit = kDriftCorrectionLimit * params_.stroke_length;
  drift_correction_ =
      std::clamp(drift_correction_ - kDriftCorrectionGain * forward_velocity / (2.0 * command.f), -limit, limit);
}

JointVector TrotController::update(const RobotState& state, double /*dt*/) {
  if (!started_) reset(state);
  const TrunkMotion motion = trunkMotion(state);
  // Mean yaw rate per stride, for the inner stroke (rectangle rule on the update steps).
  yaw_integral_ += motion.angular_velocity.z() * (state.time - last_time_);
  forward_integral_ += motion.linear_velocity.x() * (state.time - last_time_);
  stride_duration_ += state.time - last_time_;
  last_time_ = state.time;
  if (schedule_.advance(state.time) > 0) {
    stride_yaw_rate_ = stride_duration_ > 0.0 ? yaw_integral_ / stride_duration_ : 0.0;
    const double forward_velocity = stride_duration_ > 0.0 ? forward_integral_ / stride_duration_ : 0.0;
    yaw_integral_ = stride_duration_ = forward_integral_ = 0.0;
    updateDriftCorrection(forward_velocity);
    reference_start_ = reference_end_;
    reference_end_ = lateralReference(schedule_.activeCommand());
  }
  // Over a stride whose command changed, the reference moves linearly to the new one, so no target jumps.
  const double lateral_reference = reference_start_ + schedule_.stridePhase() * (reference_end_ - reference_start_);
  JointVector torques;
  for (Leg leg : kAllLegs) {
    const int i = static_cast<int>(leg);
    const int first = jointIndex(leg, LegJoint::kHipAbad);
    const LegKinematics& kinematics = legs_[i];
    LegStatus& s = status_[i];

    Eigen::Matrix3d jacobian;
    kinematics.evaluate(state.q.segment<3>(first), &s.measured, &jacobian);
    s.measured_rate = jacobian * state.qd.segment<3>(first);

    s.phase = legPhase(leg, schedule_.stridePhase(), params_.duty_cycle);
    ToeTarget target = legTarget(leg, s.phase, kinematics);
    if (!schedule_.inStartup())
      target.position += trunkFeedbackOffset(params_, kinematics.geometry().abad_origin, motion, lateral_reference);
    s.stance = target.stance;
    s.clamped = false;
    // Keep the target below the hip by at least the shortest reachable leg, so
    // that the branch of virtualFromToe() is the physical one.
    if (target.position.z() > -kinematics.minLength()) {
      target.position.z() = -kinematics.minLength();
      target.velocity.z() = 0.0;
      s.clamped = true;
    }
    s.toe_target = target.position;
    s.toe_target_velocity = target.velocity;
    s.desired = kinematics.virtualFromToe(target.position);
    s.desired_rate = kinematics.virtualRateFromToe(s.desired, target.velocity);
    const double r = s.desired(kVirtualR);
    if (r < kinematics.minLength() || r > kinematics.maxLength()) {
      s.desired(kVirtualR) = std::clamp(r, kinematics.minLength(), kinematics.maxLength());
      s.desired_rate(kVirtualR) = 0.0;
      s.clamped = true;
    }
    s.force = virtualPdForce(gains_, s.desired, s.desired_rate, s.measured, s.measured_rate);
    torques.segment<3>(first) = jacobian.transpose() * s.force;
  }
  return torques;
}

JointVector TrotController::standingJointAngles() const {
  JointVector q = JointVector::Zero();
  for (Leg leg : kAllLegs) {
    const LegKinematics& kinematics = legs_[static_cast<int>(leg)];
    VirtualVector x = kinematics.virtualFromToe(trajectory_.standPoint(kinematics.geometry().abad_offset));
    x(kVirtualR) = std::clamp(x(kVirtualR), kinematics.minLength(), kinematics.maxLength());
    LegJointVector leg_q = LegJointVector::Zero();
    kinematics.jointAngles(x, &leg_q);  // @pre: reachable (checkWorkspace())
    q.segment<3>(jointIndex(leg, LegJoint::kHipAbad)) = leg_q;
  }
  return q;
}

Status TrotController::checkWorkspace(const RobotDescription& description, const GaitParams& params) {
  const Status valid = params.validate();
  if (!valid.ok()) return valid;
  const ToeTrajectory trajectory(params.shape());
  for (Leg leg : kAllLegs) {
    const LegKinematics kinematics(description.legs[static_cast<int>(leg)]);
    const double offset = kinematics.geometry().abad_offset;
    auto reachable = [&](const Eigen::Vector3d& toe, const std::string& where) {
      LegJointVector q;
      Status s = toe.z() <= -kinematics.minLength() ? kinematics.jointAngles(kinematics.virtualFromToe(toe), &q)
                                                    : Status::failure("toe less than the shortest leg below the hip");
      if (s.ok()) return s;
      return Status::failure(std::string("leg ") + llama_description::legPrefix(leg) + " " + where + ": " + s.error);
    };
    Status s = reachable(trajectory.standPoint(offset), "standing");
    if (!s.ok()) return s;
    std::vector<double> phases = {trajectory.touchdownPhase(), trajectory.liftoffPhase(), trajectory.apexPhase()};
    for (int k = 0; k < kWorkspaceSamples; ++k) phases.push_back(k / double(kWorkspaceSamples));
    const Eigen::Vector3d& hip = kinematics.geometry().abad_origin;
    const Eigen::Vector2d toe(hip.x(), hip.y() + offset);
    // (command, stroke scale): the trot's outer stroke and its shortest inner one (yaw rate at the bound of
    // innerStrokeScale()), then the other gaits at their bounds.
    std::vector<std::pair<GaitCommand, double>> cases;
    for (double dy : {kControlDomain.dy.min, 0.0, kControlDomain.dy.max}) {
      cases.push_back({GaitCommand::trot(params.frequency, dy), 1.0});
      cases.push_back({GaitCommand::trot(params.frequency, dy),
                       innerStrokeScale(params.shape(), params.frequency, dy, dy > 0.0 ? HUGE_VAL : -HUGE_VAL,
                                        params.inner_stroke_gain, toe.y(), toe.x())});
    }
    for (double yaw : {kControlDomain.yaw.min, kControlDomain.yaw.max})
      cases.push_back({GaitCommand::turn(params.frequency, yaw), 1.0});
    for (double lateral : {kControlDomain.lateral.min, kControlDomain.lateral.max})
      cases.push_back({GaitCommand::sidestep(params.frequency, lateral), 1.0});
    for (const auto& [command, stroke_scale] : cases) {
      const Eigen::Vector2d stroke = legStroke(params.shape(), command, leg, toe, stroke_scale);
      for (double phase : phases) {
        const ToeTarget t = trajectory.target(phase, params.frequency, stroke, offset);
        std::ostringstream where;
        where << "at leg phase " << phase << " of the " << llama_world::gaitName(command.gait) << " (dy " << command.dy
              << ", yaw " << command.yaw << ", lateral " << command.lateral << ", stroke scale " << stroke_scale << ")";
        s = reachable(t.position, where.str());
        if (!s.ok()) return s;
      }
    }
  }
  return Status::success();
}

}  // namespace llama_controller

// A leg held off the ground steps in R under the controller: the response is the
// one the radial gains predict for the leg's effective radial mass.
//
// The plant is the sagittal two-link leg (hip pitch, knee) of one LLAMA leg with
// the thigh, shank and foot inertias of the URDF, its hip fixed in space, no
// ground, no gravity (gravity would only shift the equilibrium by m g / K_R,
// under a millimetre), ab/ad locked. The real TrotController (in its start-up
// stance, target R = L_nom) closes the loop at the simulator's 0.5 ms step with
// torques held over the step. The prediction is the 1-DoF model
// m R'' + B_R R' + K_R R = 0 with m the leg's inertia along R at the target pose,
// Lambda_RR of the operational-space inertia Lambda = (J M^-1 J^T)^-1.
#include <gtest/gtest.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/LU>
#include <cmath>
#include <complex>
#include <fstream>
#include <sstream>

#include "llama_controller/trot_controller.h"
#include "test_util.h"

namespace llama_controller {
namespace {

using llama_description::jointIndex;
using llama_description::JointVector;
using llama_description::LegJoint;

constexpr double kDt = 0.0005;      // control step [s]
constexpr int kSubsteps = 10;       // plant integration steps per control step
constexpr double kStep = 0.03;      // step in R [m]
constexpr double kDuration = 0.25;  // [s]

/// A rigid body in the sagittal (x, z) plane of its link frame.
struct PlanarBody {
  double mass = 0.0;
  Eigen::Vector2d com = Eigen::Vector2d::Zero();  //!< (x, z) in the link frame [m]
  double inertia = 0.0;                           //!< about y through the com [kg m^2]
};

PlanarBody merge(const PlanarBody& a, const PlanarBody& b) {
  PlanarBody m;
  m.mass = a.mass + b.mass;
  m.com = (a.mass * a.com + b.mass * b.com) / m.mass;
  m.inertia = a.inertia + a.mass * (a.com - m.com).squaredNorm() + b.inertia + b.mass * (b.com - m.com).squaredNorm();
  return m;
}

/// The link's inertial block, shifted by @p offset (x, z) of its frame in the body's frame.
PlanarBody bodyOf(const urdf::ModelInterface& model, const std::string& link, const Eigen::Vector2d& offset) {
  const auto l = model.getLink(link);
  EXPECT_TRUE(l && l->inertial) << link;
  const auto& in = *l->inertial;
  double roll, pitch, yaw;
  in.origin.rotation.getRPY(roll, pitch, yaw);
  EXPECT_EQ(roll, 0.0);  // iyy is then the sagittal inertia
  EXPECT_EQ(pitch, 0.0);
  return {in.mass, offset + Eigen::Vector2d(in.origin.position.x, in.origin.position.z), in.iyy};
}

/// Sagittal dynamics M(q) q'' + c(q, q') = tau of the fixed-hip leg, q = (pitch, knee).
class SagittalLeg {
 public:
  SagittalLeg(const PlanarBody& thigh, const PlanarBody& shank, double thigh_length)
      : thigh_(thigh), shank_(shank), l1_(thigh_length) {}

  Eigen::Matrix2d massMatrix(const Eigen::Vector2d& q) const {
    // d/dtheta of Ry(theta) (x, z), in (x, z) components.
    auto dRot = [](double theta, const Eigen::Vector2d& p) {
      return Eigen::Vector2d(-p.x() * std::sin(theta) + p.y() * std::cos(theta),
                             -p.x() * std::cos(theta) - p.y() * std::sin(theta));
    };
    const Eigen::Vector2d knee(0.0, -l1_);
    Eigen::Matrix2d j1 = Eigen::Matrix2d::Zero(), j2;
    j1.col(0) = dRot(q(0), thigh_.com);
    j2.col(0) = dRot(q(0), knee) + dRot(q(0) + q(1), shank_.com);
    j2.col(1) = dRot(q(0) + q(1), shank_.com);
    Eigen::Matrix2d m = thigh_.mass * j1.transpose() * j1 + shank_.mass * j2.transpose() * j2;
    m(0, 0) += thigh_.inertia + shank_.inertia;
    m(0, 1) += shank_.inertia;
    m(1, 0) += shank_.inertia;
    m(1, 1) += shank_.inertia;
    return m;
  }

  /// q'' for joint torques @p tau; Coriolis and centrifugal terms from the
  /// Christoffel symbols of M (derivatives by central differences).
  Eigen::Vector2d acceleration(const Eigen::Vector2d& q, const Eigen::Vector2d& qd, const Eigen::Vector2d& tau) const {
    const double h = 1e-6;
    Eigen::Matrix2d dm[2];
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector2d e = h * Eigen::Vector2d::Unit(k);
      dm[k] = (massMatrix(q + e) - massMatrix(q - e)) / (2 * h);
    }
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j)
        for (int k = 0; k < 2; ++k) c(i) += (dm[k](i, j) - 0.5 * dm[i](j, k)) * qd(j) * qd(k);
    return massMatrix(q).lu().solve(tau - c);
  }

 private:
  PlanarBody thigh_, shank_;
  double l1_;
};

/// Step response e(t) = (R_target - R) / step of m x'' + b x' + k x = 0 from rest.
double predictedError(double m, double b, double k, double t) {
  const std::complex<double> root = std::sqrt(std::complex<double>(b * b - 4 * k * m));
  const std::complex<double> s1 = (-b + root) / (2 * m), s2 = (-b - root) / (2 * m);
  return std::real((s1 * std::exp(s2 * t) - s2 * std::exp(s1 * t)) / (s1 - s2));
}

class LegStepTest : public ::testing::Test {
 protected:
  void SetUp() override {
    description_ = loadDescription();
    std::ifstream in(description_.urdf_file);
    std::stringstream text;
    text << in.rdbuf();
    model_ = urdf::parseURDF(text.str());
    ASSERT_TRUE(model_);
  }

  SagittalLeg legModel(Leg leg) const {
    const std::string p = llama_description::legPrefix(leg);
    const auto foot_joint = model_->getJoint(p + "_foot_fixed");
    const auto& fo = foot_joint->parent_to_joint_origin_transform.position;
    const PlanarBody thigh = bodyOf(*model_, p + "_thigh", Eigen::Vector2d::Zero());
    const PlanarBody shank = merge(bodyOf(*model_, p + "_shank", Eigen::Vector2d::Zero()),
                                   bodyOf(*model_, p + "_foot", Eigen::Vector2d(fo.x, fo.z)));
    return SagittalLeg(thigh, shank, description_.legs[static_cast<int>(leg)].thigh_length);
  }

  struct Response {
    std::vector<double> time, error, phi;
  };

  /// Simulates the step and returns the normalised R error and phi over time.
  Response simulate(const GaitParams& params, Leg leg, double* effective_mass) const {
    TrotController controller(description_, params);
    const LegKinematics& kin = controller.legKinematics(leg);
    const SagittalLeg plant = legModel(leg);
    const int first = jointIndex(leg, LegJoint::kHipAbad);

    // Effective radial mass at the target pose (R = L_nom, phi = psi = 0).
    LegJointVector target_q;
    EXPECT_TRUE(kin.jointAngles({params.nominal_leg_length, 0.0, 0.0}, &target_q).ok());
    const Eigen::Matrix2d m = plant.massMatrix(target_q.tail<2>());
    const Eigen::Matrix2d j = kin.jacobian(target_q).block<2, 2>(kVirtualR, 1);
    const Eigen::Matrix2d lambda = (j * m.inverse() * j.transpose()).inverse();
    *effective_mass = lambda(0, 0);

    LegJointVector start_q;
    EXPECT_TRUE(kin.jointAngles({params.nominal_leg_length - kStep, 0.0, 0.0}, &start_q).ok());
    Eigen::Vector2d q = start_q.tail<2>(), qd = Eigen::Vector2d::Zero();
    RobotState state;
    state.q = controller.standingJointAngles();
    Response r;
    const int steps = static_cast<int>(std::lround(kDuration / kDt));
    for (int k = 0; k <= steps; ++k) {
      state.time = k * kDt;
      state.q.segment<3>(first) = LegJointVector(0.0, q(0), q(1));
      state.qd.segment<3>(first) = LegJointVector(0.0, qd(0), qd(1));
      const JointVector tau_all = controller.update(state, kDt);
      EXPECT_TRUE(controller.inStartup());
      const VirtualVector x = kin.virtualCoordinates(state.q.segment<3>(first));
      r.time.push_back(state.time);
      r.error.push_back((params.nominal_leg_length - x(kVirtualR)) / kStep);
      r.phi.push_back(x(kVirtualPhi));
      const Eigen::Vector2d tau = tau_all.segment<2>(first + 1);
      // RK4 with the torque held over the control step.
      const double h = kDt / kSubsteps;
      for (int s = 0; s < kSubsteps; ++s) {
        const Eigen::Vector2d k1v = plant.acceleration(q, qd, tau), k1x = qd;
        const Eigen::Vector2d k2v = plant.acceleration(q + 0.5 * h * k1x, qd + 0.5 * h * k1v, tau),
                              k2x = qd + 0.5 * h * k1v;
        const Eigen::Vector2d k3v = plant.acceleration(q + 0.5 * h * k2x, qd + 0.5 * h * k2v, tau),
                              k3x = qd + 0.5 * h * k2v;
        const Eigen::Vector2d k4v = plant.acceleration(q + h * k3x, qd + h * k3v, tau), k4x = qd + h * k3v;
        q += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
        qd += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
      }
    }
    return r;
  }

  /// Time at which the error first falls to exp(-1).
  static double settleTime(const std::vector<double>& time, const std::vector<double>& error) {
    for (size_t i = 1; i < error.size(); ++i) {
      if (error[i] <= std::exp(-1.0)) {
        const double a = (error[i - 1] - std::exp(-1.0)) / (error[i - 1] - error[i]);
        return time[i - 1] + a * (time[i] - time[i - 1]);
      }
    }
    return INFINITY;
  }

  void checkStep(const GaitParams& params) {
    for (Leg leg : {Leg::kFrontLeft, Leg::kRearRight}) {
      double mass = 0.0;
      const Response r = simulate(params, leg, &mass);
      const double zeta = params.b_r / (2.0 * std::sqrt(params.k_r * mass));
      RecordProperty("effective_radial_mass_kg", std::to_string(mass));
      // Table II's radial damping makes the swing leg's radial mode overdamped.
      EXPECT_GT(zeta, 1.0) << "m = " << mass;
      std::vector<double> predicted;
      double worst = 0.0, min_error = 1.0, max_phi = 0.0;
      for (size_t i = 0; i < r.time.size(); ++i) {
        predicted.push_back(predictedError(mass, params.b_r, params.k_r, r.time[i]));
        worst = std::max(worst, std::abs(r.error[i] - predicted.back()));
        min_error = std::min(min_error, r.error[i]);
        max_phi = std::max(max_phi, std::abs(r.phi[i]));
      }
      const double t_sim = settleTime(r.time, r.error), t_pred = settleTime(r.time, predicted);
      EXPECT_NEAR(t_sim, t_pred, 0.05 * t_pred) << "m = " << mass << " zeta = " << zeta;
      EXPECT_LT(worst, 0.03) << "largest deviation from the prediction, in units of the step";
      EXPECT_GT(min_error, -0.01) << "overshoot";
      EXPECT_LT(max_phi, 0.05) << "phi held while R moves";
      std::printf(
          "[ leg %s ] K_R %.0f B_R %.0f: m_eff %.3f kg, zeta %.2f, 1/e time sim %.2f ms, "
          "predicted %.2f ms, worst deviation %.3f, max |phi| %.4f rad\n",
          llama_description::legPrefix(leg), params.k_r, params.b_r, mass, zeta, 1e3 * t_sim, 1e3 * t_pred, worst,
          max_phi);
    }
  }

  llama_description::RobotDescription description_;
  urdf::ModelInterfaceSharedPtr model_;
};

GaitParams standingOnly() {
  GaitParams p;
  p.startup_duration = 10.0;  // stays in the start-up stance for the whole step
  return p;
}

TEST_F(LegStepTest, TableIIGainsGiveThePredictedRadialResponse) { checkStep(standingOnly()); }

TEST_F(LegStepTest, SofterSpringMoreDampingSlowsItAsPredicted) {
  GaitParams p = standingOnly();
  p.k_r = 10000.0;
  p.b_r = 1000.0;
  checkStep(p);
}

}  // namespace
}  // namespace llama_controller

#pragma once

#include <Eigen/Core>
#include <string>

#include "sbmpo_planner/options.h"
#include "sbmpo_planner/types.h"

namespace sbmpo_planner {

/// Mean outcome of one stride predicted for a control (the outputs of Section III-A).
struct Prediction {
  double omega = 0.0;  //!< mean yaw rate [rad/s]
  double vx = 0.0;     //!< mean forward velocity, body frame [m/s]
  double vy = 0.0;     //!< mean lateral velocity, body frame [m/s]
  double power = 0.0;  //!< mean electrical power [W]
  /// Ground speed |(vx, vy)| [m/s].
  double speed() const { return std::hypot(vx, vy); }
};

/// One propagated stride: the end pose and the quantities the costs need.
struct Stride {
  GaitCommand control;
  Prediction prediction;
  Pose2D end;
  double duration = 0.0;  //!< t = 1 / f [s]
  double energy = 0.0;    //!< P t, one term of Eq. 1 [J]
  double length = 0.0;    //!< distance travelled |v| t [m] (arc length for kArc, chord for kPaper)
};

/// Pose change of a stride after the fraction @p s in [0, 1] of its duration, in the frame of the
/// stride's start pose: (dx, dy, dtheta). s = 1 gives the end pose of Model::propagate().
Eigen::Vector3d strideOffset(const Prediction& p, double duration, double s, Propagation mode);

/// Stride model: control -> mean body velocities and power, plus the Eq. 6-8 propagation.
/// Implementations must be immutable after construction (the planner shares them across threads).
class Model {
 public:
  explicit Model(Propagation propagation = Propagation::kPaper) : propagation_(propagation) {}
  virtual ~Model() = default;

  /// @pre domain().contains(u) (callers check; never extrapolate).
  virtual Prediction predict(const GaitCommand& u) const = 0;
  /// The controls the model is valid for.
  virtual const ControlDomain& domain() const = 0;
  /// One line naming the model (file, kind).
  virtual std::string describe() const = 0;

  /// A lower bound of P / |v| [J/m] over every control of domain(), i.e. the least energy any
  /// stride spends per metre of ground covered (the E_min / V_min of Eq. 2). The default takes the
  /// minimum over a dense 401 x 401 grid and subtracts twice the largest sampled slope times the
  /// half grid spacing (exact for functions whose slope stays below twice the sampled maximum);
  /// models that know their structure override it with a certified bound. Never negative.
  virtual double energyPerMetreLowerBound() const;

  /// Eq. 6-8 (or the arc, see Propagation) with stride time t = 1 / f. @pre domain().contains(u).
  Stride propagate(const Pose2D& s, const GaitCommand& u) const;
  /// Same, from a prediction already at hand.
  Stride propagate(const Pose2D& s, const GaitCommand& u, const Prediction& p) const;

  Propagation propagation() const { return propagation_; }

 private:
  Propagation propagation_;
};

/// A smooth closed-form model used by tests and benchmarks of the pure planner (not LLAMA's):
///   vx = a f (1 - b dy^2),  vy = c dy,  omega = k f dy,  P = p0 + p1 f^2 + p2 f dy^2.
/// With the defaults, f = 4.74 Hz runs at 1.55 m/s and about 1.1 kW (Section II-B-2), and the
/// energy per metre P / v is lowest near f = 3.65 Hz, dy = 0.
struct AnalyticModelParams {
  double a = 0.33;     //!< [m]  (forward stride length at dy = 0)
  double b = 8.0;      //!< [1/m^2]
  double c = 0.2;      //!< [1/s]
  double k = 1.5;      //!< [rad/m]
  double p0 = 400.0;   //!< [W]
  double p1 = 30.0;    //!< [W s^2]
  double p2 = 3000.0;  //!< [W s / m^2]
  ControlDomain domain;
};

class AnalyticModel : public Model {
 public:
  explicit AnalyticModel(const AnalyticModelParams& params = {}, Propagation propagation = Propagation::kPaper)
      : Model(propagation), params_(params) {}
  Prediction predict(const GaitCommand& u) const override;
  const ControlDomain& domain() const override { return params_.domain; }
  std::string describe() const override { return "analytic test model"; }
  const AnalyticModelParams& params() const { return params_; }

 private:
  AnalyticModelParams params_;
};

}  // namespace sbmpo_planner

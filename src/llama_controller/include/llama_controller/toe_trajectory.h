#pragma once

#include <Eigen/Core>

#include "llama_description/robot_description.h"
#include "llama_world/gait_command.h"

namespace llama_controller {

using llama_description::Leg;
using llama_world::Gait;
using llama_world::GaitCommand;

/// The 3-point trajectory of one toe over one gait cycle, normalised: fore-aft
/// coordinate u in units of L_stroke (+ = forward), lift h in units of L_off.
struct TrajectorySample {
  double u = 0.0;       //!< [-] in [-1/2, 1/2] during stance
  double h = 0.0;       //!< [-] 0 on the ground line, 1 at the apex
  double du = 0.0;      //!< du / d(leg phase) [-/cycle]
  double dh = 0.0;      //!< dh / d(leg phase) [-/cycle]
  bool stance = false;  //!< leg phase in [0, DC)
};

/// Toe target in the hip frame (base_link axes, origin at the ab/ad joint).
struct ToeTarget {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  //!< [m]
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  //!< [m/s]
  bool stance = false;
};

/// Shape parameters of Fig. 3b.
struct TrajectoryShape {
  double stroke_length = 0.156;      //!< L_stroke [m]
  double nominal_leg_length = 0.40;  //!< L_nom [m]
  double flight_offset = 0.169;      //!< L_off [m]
  double duty_cycle = 0.40;          //!< DC [-], stance fraction of the cycle
};

/// 3-point toe trajectory (Fig. 3b), a function of the leg phase
/// theta in [0, 1) (0 = touchdown):
///  - touchdown (u, h) = (+1/2, 0), lift-off (-1/2, 0), apex (0, 1);
///  - stance, theta in [0, DC): straight ground line, u = 1/2 - theta/DC
///    (constant toe speed L_stroke f / DC backwards), h = 0;
///  - flight, theta in [DC, 1): two cubic Hermite segments, lift-off -> apex
///    -> touchdown, each half of the flight time. u leaves lift-off and enters
///    touchdown with the stance slope -1/DC (velocity continuous at both
///    stance ends) and crosses the apex with the mean flight slope 1/(1 - DC);
///    h has zero slope at all three points.
/// Position and velocity are continuous over the whole cycle.
/// In the hip frame the toe is
///   x = L_stroke u,  y = o + s DY L_stroke u,  z = -L_nom + L_off h,
/// with o the leg's abad_offset and s = +1 for front legs, -1 for rear legs
/// (see dySign()). DY is a dimensionless turn gain: the toe moves DY metres
/// sideways per metre of stroke, i.e. the stance line is turned by atan(DY) in
/// the horizontal plane (6.8 deg at the control domain's |DY| = 0.12).
/// A stroke scale k (innerStrokeScale(), 1 by default) shortens the fore-aft
/// excursion alone: x = k L_stroke u, y and z unchanged; k = 1 is the above.
///
/// In general the horizontal part is a stroke vector d (legStroke(): the trunk's displacement over
/// the ground that one stance implies at that toe): x = d_x u, y = o + d_y u. The trot's is
/// trotStroke() = (k L_stroke, s DY L_stroke); the turn's and the sidestep's are in legStroke().
class ToeTrajectory {
 public:
  explicit ToeTrajectory(const TrajectoryShape& shape);

  /// Normalised sample; @p leg_phase is wrapped into [0, 1).
  TrajectorySample sample(double leg_phase) const;
  /// Toe position and velocity (velocity = frequency * d/d(phase)) for the stroke vector @p stroke [m].
  ToeTarget target(double leg_phase, double frequency, const Eigen::Vector2d& stroke, double lateral_offset) const;
  /// The same for the trot's stroke; @p stroke_scale: k above.
  ToeTarget target(double leg_phase, double frequency, double dy, double dy_sign, double lateral_offset,
                   double stroke_scale = 1.0) const;
  /// Standing point (u, h) = (0, 0): the toe straight below the hip pitch joint at L_nom.
  Eigen::Vector3d standPoint(double lateral_offset) const;
  /// Hip-frame position of normalised (u, h) for the stroke vector @p stroke [m].
  Eigen::Vector3d point(double u, double h, const Eigen::Vector2d& stroke, double lateral_offset) const;

  /// Leg phases of the three points.
  double touchdownPhase() const { return 0.0; }
  double liftoffPhase() const { return shape_.duty_cycle; }
  double apexPhase() const { return 0.5 * (1.0 + shape_.duty_cycle); }
  const TrajectoryShape& shape() const { return shape_; }

 private:
  TrajectoryShape shape_;
};

/// The trot's stroke vector of one leg: (k L_stroke, s DY L_stroke), @p dy_sign = s (dySign()), @p stroke_scale = k.
Eigen::Vector2d trotStroke(const TrajectoryShape& shape, double dy, double dy_sign, double stroke_scale = 1.0);
/// The stroke vector of @p leg under @p command (ToeTrajectory), whose standing toe is at @p toe (base_link x, y) [m]:
///  - trot: trotStroke() with the leg's dySign() and @p stroke_scale;
///  - turn: yaw (-toe_y, toe_x), the displacement of the trunk point above the toe in a rotation by `yaw`
///    about the trunk centre, so every planted toe sweeps the same angle and the trunk turns on the spot
///    (+ yaw: CCW, as + DY);
///  - sidestep: (0, lateral) for every leg.
Eigen::Vector2d legStroke(const TrajectoryShape& shape, const GaitCommand& command, Leg leg, const Eigen::Vector2d& toe,
                          double stroke_scale = 1.0);
/// +1 for the front legs, -1 for the rear legs: with DY > 0 the front toes
/// sweep right and the rear toes left during stance, which yaws the body left (CCW).
double dySign(Leg leg);
/// Stroke scale k of one leg in a turn (inner_stroke_gain, docs/controller.md "Inner stroke").
/// A planted toe at lateral position y (base_link) of a body that moves forward at v and
/// yaws at omega moves backwards in the body frame at v - omega y: in a turn the inner toes
/// must travel less than the outer ones, or the two toes of a diagonal pair scrub. The outer
/// toes keep L_stroke; the inner toes (the side DY turns to: left for DY > 0) get
///   k = 1 - gain * 2 omega_bar |y| DC / (L_stroke f),
///   omega_bar = clamp(sign(DY) * yaw_rate, 0, omega_dy),  omega_dy = |DY| L_stroke f / (DC |x_hip|),
/// i.e. the stroke of a toe that moves with the ground while the body yaws at omega_bar
/// (@p yaw_rate: the trunk's measured one, + = left), at most at the rate omega_dy that the
/// lateral sweep of DY implies. 1 for the outer legs, for DY = 0 and for gain = 0.
/// @p toe_y: the toe's signed lateral position (hip y + abad_offset) [m]; @p hip_x: the hip's x [m].
double innerStrokeScale(const TrajectoryShape& shape, double frequency, double dy, double yaw_rate, double gain,
                        double toe_y, double hip_x);
/// True for the diagonal pair FL + RR (pair A); FR + RL is pair B.
bool inPairA(Leg leg);
/// Leg phase at stride phase @p stride_phase in [0, 1). A stride starts when
/// pair A is at mid-stance and pair B at its apex -- the one instant of the
/// cycle at which every toe has u = 0, so that a change of DY (and of f) at the
/// boundary moves no target: pair A theta = stride_phase + DC/2, pair B
/// theta = stride_phase + DC/2 + 1/2 (mod 1).
double legPhase(Leg leg, double stride_phase, double duty_cycle);

}  // namespace llama_controller

#pragma once

#include "stride_model/stride_source.h"

namespace stride_model {

/// PROVISIONAL stand-in for simulated strides: a documented analytic relation with seeded
/// noise, used only until the simulator with the trot controller can collect real strides.
/// Its data is labelled source "synthetic-provisional". Steady stride at control (f, dy):
///
///   omega = k_omega f dy
///   vx    = k_v L_stroke f (1 - c_turn (omega / omega_ref)^2)
///   vy    = -c_drift vx omega
///   P     = P_0 + P_f (f / f_ref)^2 + P_turn sqrt(omega^2 + eps^2)
///
/// with omega_ref = k_omega f_ref dy_ref (the fastest turn of the domain). The first stride after
/// a command change is the mean of the old and new steady strides (a transient); start-up
/// strides ramp vx up linearly and are flagged. Noise is Gaussian, per stride.
struct SyntheticRelation {
  double k_omega = 2.0;                //!< yaw per stride per metre of dy [rad/m]
  double stroke = 0.156;               //!< L_stroke of Table II [m]
  double k_v = 1.55 / (0.156 * 4.74);  //!< so that vx = 1.55 m/s straight at 4.74 Hz (Sec. II-B)
  double c_turn = 0.3;                 //!< relative forward-speed drop at the fastest turn
  double f_ref = 4.74;                 //!< [Hz]
  double dy_ref = 0.12;                //!< [-]
  double c_drift = 0.05;               //!< outward lateral drift [s]
  double p0 = 400.0;                   //!< standing/support power [W]
  double p_f = 720.0;  //!< frequency-dependent power at f_ref [W]; p0 + p_f + p_turn eps = 1140 W straight at 4.74 Hz
                       //!< (Sec. II-B)
  double p_turn = 200.0;          //!< turning power [W s/rad]
  double eps_omega = 0.1;         //!< smooths |omega| near 0 [rad/s]
  double noise_omega = 0.02;      //!< [rad/s] standard deviation
  double noise_vx = 0.02;         //!< relative
  double noise_vy = 0.005;        //!< [m/s]
  double noise_power = 0.02;      //!< relative
  double noise_duration = 0.005;  //!< relative
  double stand_time = 1.0;        //!< standing before the first stride [s]

  /// Noise-free steady stride at (f, dy): omega, vx, vy, power.
  Eigen::Vector4d steady(double f, double dy) const;
};

class SyntheticStrideSource : public StrideSource {
 public:
  explicit SyntheticStrideSource(SyntheticRelation relation = SyntheticRelation()) : relation_(relation) {}
  Status run(const RunSpec& spec, const StrideSink& sink) override;
  std::string source() const override { return "synthetic-provisional"; }
  const SyntheticRelation& relation() const { return relation_; }

 private:
  SyntheticRelation relation_;
};

}  // namespace stride_model

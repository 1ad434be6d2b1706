#pragma once

#include <array>
#include <string>

#include "llama_controller/controller.h"
#include "llama_controller/toe_trajectory.h"
#include "llama_controller/virtual_pd.h"
#include "llama_description/params.h"

namespace llama_controller {

/// Closed interval [min, max].
struct Bounds {
  double min = 0.0;
  double max = 0.0;
  bool contains(double value) const { return value >= min && value <= max; }
};

/// Gait parameters of the trot controller. Defaults: Table II values, DY = 0,
/// 1 s standing start-up (Fig. 4 caption), and the trunk feedback of config/gait.yaml.
struct GaitParams {
  double stroke_length = 0.156;      //!< L_stroke [m]
  double nominal_leg_length = 0.40;  //!< L_nom [m]
  double flight_offset = 0.169;      //!< L_off [m], apex lift above the ground line
  double frequency = 4.74;           //!< f [Hz], command of the first stride
  double duty_cycle = 0.40;          //!< DC [-], stance fraction of the cycle (Table II: 40 %)
  double k_r = 16000.0;              //!< K_R [N/m]
  double k_phi = 695.0;              //!< K_phi [N m/rad]
  double k_psi = 500.0;              //!< K_psi [N m/rad]
  double b_r = 500.0;                //!< B_R [N s/m]
  double b_phi = 13.25;              //!< B_phi [N m s/rad]
  double b_psi = 49.8;               //!< B_psi [N m s/rad]
  double dy = 0.0;                   //!< DY [-] (turn gain, toe_trajectory.h), command of the first stride
  double startup_duration = 1.0;     //!< [s] standing at L_nom before the first stride
  // Trunk feedback (beyond the paper, whose trot is open loop; all 0 gives the paper's controller;
  // trunkFeedbackOffset(), trot_controller.h).
  double lateral_velocity_gain = 0.2;  //!< [s] toe targets shifted sideways by this times the trunk's lateral velocity
  double attitude_gain = 0.3;      //!< [-] leg length changed by this times each hip's height error from roll and pitch
  double attitude_damping = 0.02;  //!< [s] the same on the roll and pitch rates
  // Turning, beyond the paper's trajectory (every toe travels L_stroke there; 0 gives it): the inner toes'
  // stroke shortened by this times the amount that stops the diagonal pairs scrubbing (innerStrokeScale()).
  double inner_stroke_gain = 1.0;  //!< [-] 1: the inner toes move with the ground at the trunk's yaw rate

  /// Every value finite and inside its bound of gaitParamTable().
  Status validate() const;
  GaitCommand initialCommand() const { return {frequency, dy}; }
  VirtualGains gains() const;
  TrajectoryShape shape() const;
};

/// The bounds every gait file must respect: Table II for the 11 optimised
/// parameters, the control domain for dy, [0, 10] s for the start-up and ranges for the trunk
/// feedback gains (0 switches each off).
/// A gait file may narrow a bound (e.g. for the optimiser), never widen it.
struct GaitParamInfo {
  const char* key;             //!< YAML key
  double GaitParams::*member;  //!< the field it sets
  Bounds bounds;               //!< allowed range
  bool optimised;              //!< one of the 11 Table II parameters
};
constexpr int kNumGaitParams = 17;
/// All parameters in YAML order (the 11 optimised ones first).
const std::array<GaitParamInfo, kNumGaitParams>& gaitParamTable();

/// The bounds read from a gait file, in gaitParamTable() order.
using GaitBounds = std::array<Bounds, kNumGaitParams>;

/// Control domain of the high-level command (Section III-A, DESIGN.md), per gait: f for every gait,
/// then each gait's own parameter (docs/controller.md "Gaits").
struct ControlDomain {
  Bounds frequency{2.5, 4.74};  //!< f [Hz]
  Bounds dy{-0.12, 0.12};       //!< DY [-] (trot)
  Bounds yaw{-0.30, 0.30};      //!< toe sweep rotation [rad] (turn)
  Bounds lateral{-0.08, 0.08};  //!< lateral toe sweep [m] (sidestep)
};
constexpr ControlDomain kControlDomain{};

/// The one parameter of a gait besides f.
struct GaitParameter {
  const char* key;              //!< "dy", "yaw" or "lateral"
  double GaitCommand::*member;  //!< its field
  Bounds bounds;                //!< its control domain
};
/// The parameter of @p gait, one of the kNumGaits gaits.
GaitParameter gaitParameter(Gait gait);
using llama_world::isGait;

/// Fails with a message naming the field when @p command is outside its gait's control domain, not
/// finite, sets the parameter of another gait, or names no gait (for the planner and the stride
/// model, which reject).
Status checkInDomain(const GaitCommand& command);
/// Clamps @p command into its gait's control domain (for the simulator's command topic, which
/// clamps and warns). A NaN component is replaced by the default command's value (f = 4.74 Hz,
/// parameter 0), another gait's parameter is cleared, and a command that names no gait becomes a
/// trot. @p warning (may be null) is set to a one-line description of what was changed, or cleared
/// when nothing was.
GaitCommand clampToDomain(const GaitCommand& command, std::string* warning);

/// Loads a gait file. Each key of gaitParamTable() must be present as
/// `key: {value: V, min: A, max: B}`; unknown or missing keys, non-finite
/// numbers, min > max, bounds wider than gaitParamTable()'s and values outside
/// the file's bounds are errors naming the key. Outputs are unchanged on failure.
Status loadGaitParams(const std::string& yaml_file, GaitParams* params);
Status loadGaitParams(const std::string& yaml_file, GaitParams* params, GaitBounds* bounds);
/// Writes @p params with @p bounds in the format loadGaitParams() reads (every key
/// as `key: {value: V, min: A, max: B}`, gaitParamTable() order), each number in the
/// shortest form that reads back as the same double.
/// @p header (may be empty) is written first, each line prefixed with "# ".
/// Fails, naming the key, when a value lies outside its bound, or when the file
/// cannot be written.
Status saveGaitParams(const std::string& yaml_file, const GaitParams& params, const GaitBounds& bounds,
                      const std::string& header = "");
/// The bounds of gaitParamTable() (the widest a gait file may have).
GaitBounds defaultGaitBounds();
/// The installed config/gait.yaml (Table II).
std::string defaultGaitFile();

}  // namespace llama_controller

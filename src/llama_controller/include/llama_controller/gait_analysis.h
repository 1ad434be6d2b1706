#pragma once

#include "llama_controller/gait_params.h"
#include "llama_controller/leg_kinematics.h"
#include "llama_description/robot_description.h"

namespace llama_controller {

/// What following the toe trajectory exactly would ask of the legs (for
/// calibration: compare with the motors' speed limit).
struct GaitAnalysis {
  Status workspace;                 //!< TrotController::checkWorkspace()
  double min_leg_length = 0.0;      //!< smallest target R over a cycle [m]
  double max_leg_length = 0.0;      //!< largest target R [m]
  double min_u = 0.0, max_u = 0.0;  //!< fore-aft excursion in units of L_stroke (flight overshoots +-1/2)
  double stance_toe_speed =
      0.0;  //!< largest |stroke vector| f / DC over the legs [m/s] (trot, DY = 0: L_stroke f / DC)
  /// Largest |qdot| over a cycle and over all legs, per joint (ab/ad, pitch, knee) [rad/s].
  LegJointVector peak_joint_speed = LegJointVector::Zero();
  double joint_velocity_limit = 0.0;  //!< URDF (no-load speed / gear ratio) [rad/s]
};

/// Samples one gait cycle of every leg at @p samples phases with @p command (any gait; the trot's
/// outer stroke) at full amplitude; joint speeds are J^-1 times the target rates.
GaitAnalysis analyseGait(const llama_description::RobotDescription& description, const GaitParams& params,
                         const GaitCommand& command, int samples = 2000);

}  // namespace llama_controller

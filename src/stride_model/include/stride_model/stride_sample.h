#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace stride_model {

/// Planar pose (REP-103).
struct Pose2 {
  double x = 0.0;      //!< [m]
  double y = 0.0;      //!< [m]
  double theta = 0.0;  //!< yaw [rad]
  bool operator==(const Pose2& o) const { return x == o.x && y == o.y && theta == o.theta; }
};

/// One finished stride: the ROS-free twin of llama_msgs/StrideReport.
struct StrideSample {
  double stamp = 0.0;        //!< end of the stride, sim time [s]
  std::uint32_t index = 0;   //!< stride counter since the controller started
  bool startup = false;      //!< start-up transient, never used for training
  /// Strides since the gait last changed (llama_msgs/StrideReport): 0 for the first stride of a new
  /// command and for the first after the start-up.
  std::uint32_t strides_since_change = 0;
  double f = 0.0;            //!< commanded stride frequency [Hz]
  double dy = 0.0;           //!< commanded turn gain [m]
  double duration = 0.0;     //!< measured stride duration [s]
  Pose2 start_pose;          //!< trunk pose at the stride start (odom)
  Pose2 end_pose;            //!< trunk pose at the stride end (odom)
  double vx = 0.0;           //!< mean forward velocity, body frame of the start pose [m/s]
  double vy = 0.0;           //!< mean lateral velocity, body frame of the start pose [m/s]
  double omega = 0.0;        //!< mean yaw rate [rad/s]
  double power = 0.0;        //!< mean total electrical power of the 12 motors [W]
  double energy = 0.0;       //!< electrical energy of the stride [J]
};

/// Why samples were left out of a training set.
struct SampleFilterReport {
  std::size_t kept = 0;
  std::size_t startup = 0;         //!< flagged start-up strides
  std::size_t settling = 0;        //!< strides_since_change below the settling count
  std::size_t non_finite = 0;      //!< a control or an output is NaN/inf
  std::size_t out_of_domain = 0;   //!< control outside the model's control domain
};

/// Training inputs (f, dy) and targets (omega, vx, vy, power) as matrix columns.
struct TrainingData {
  Eigen::Matrix2Xd inputs;   //!< rows f [Hz], dy [m]
  Eigen::Matrix4Xd targets;  //!< rows omega [rad/s], vx [m/s], vy [m/s], power [W]
  std::size_t size() const { return static_cast<std::size_t>(inputs.cols()); }
};

/// Keeps the strides usable for training: not start-up, settled (strides_since_change at least
/// @p settle_strides), finite, control inside [f_min, f_max] x [dy_min, dy_max]. Order is preserved.
TrainingData selectTrainingData(const std::vector<StrideSample>& samples, double f_min, double f_max,
                                double dy_min, double dy_max, int settle_strides, SampleFilterReport* report);

/// FNV-1a (64 bit) over the IEEE-754 bytes, least significant first, of
/// f, dy, omega, vx, vy, power of every column in order; "fnv1a64:" + 16 hex digits.
std::string datasetHash(const TrainingData& data);

}  // namespace stride_model

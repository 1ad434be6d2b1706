#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "stride_model/stride_model.h"

namespace stride_model {

/// A constant command held for a number of strides.
struct Segment {
  llama_world::GaitCommand command;  //!< of any gait
  int strides = 0;                   //!< > 0
};

/// One data-collection run: the robot starts standing, trots through @p segments in order and
/// reports every stride. The first @p startup_strides strides are the start-up transient and
/// are reported with startup = true (they count towards the first segment).
struct RunSpec {
  int id = 0;        //!< position in the plan; names the run's part file
  std::string kind;  //!< "sweep" (one constant command) or "random" (commands change)
  int startup_strides = 0;
  std::vector<Segment> segments;
  std::uint64_t seed = 0;  //!< for sources with randomness of their own
  int totalStrides() const;
  /// e.g. "run 3 sweep f=2.5 dy=-0.06", "run 90 sweep turn f=3 yaw=0.1" or "run 80 random 19 segments".
  std::string describe() const;
};

/// The data-collection plan of Section III-A plus command-changing runs, for one gait or several.
struct CollectParams {
  /// Gaits swept. The trot's sweep is the sweep_dy grid; another gait's has as many values, evenly
  /// over its domain.
  std::vector<Gait> gaits = {Gait::kTrot};
  /// Gaits the random runs draw from (uniformly, per segment); empty: `gaits`. With several, the
  /// random runs hold the switches between gaits (their transition energies).
  std::vector<Gait> random_gaits;
  const std::vector<Gait>& randomGaits() const { return random_gaits.empty() ? gaits : random_gaits; }
  std::vector<double> sweep_f = {2.5, 3.0, 3.5, 4.0, 4.5, 4.74};  //!< [Hz]
  double sweep_dy_min = -0.12;                                    //!< [-]
  double sweep_dy_max = 0.12;                                     //!< [-]
  double sweep_dy_step = 0.02;                                    //!< [-]
  int sweep_strides = 80;                                         //!< strides per sweep run after the start-up
  int random_runs = 22;                                           //!< runs whose command changes every few strides
  int random_strides = 80;                                        //!< strides per random run after the start-up
  int segment_min_strides = 2;  //!< a random command is held this many strides at least
  int segment_max_strides = 5;  //!< ... and at most
  int startup_strides = 3;      //!< flagged start-up strides at the start of every run
  std::uint64_t seed = 7;       //!< random runs' commands and per-run seeds
  GaitDomains domains;          //!< random commands are drawn uniformly from their gait's domain
  Status validate() const;
};

/// Reads a flat YAML map of CollectParams (keys as the member names, gaits as a list of names, plus
/// f_min, f_max, dy_min, dy_max, yaw_min, yaw_max, lateral_min, lateral_max for the domains);
/// absent keys keep their value; unknown keys and bad values are errors.
Status loadCollectParams(const std::string& yaml_file, CollectParams* params);

/// Sweep runs (per gait in `gaits` order: every sweep_f x every value of the gait's grid, in that
/// order), then random runs. Deterministic for given params; a trot-only plan draws exactly the
/// random numbers it drew before the gaits. @pre params.validate().ok()
std::vector<RunSpec> makeRunPlan(const CollectParams& params);

}  // namespace stride_model

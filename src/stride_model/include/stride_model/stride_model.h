#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "llama_description/params.h"
#include "llama_world/gait_command.h"
#include "stride_model/detail/mlp_kernel.h"
#include "stride_model/mlp.h"
#include "stride_model/normalization.h"

namespace stride_model {

using llama_description::Status;
using llama_world::Gait;

/// Outputs of the network, in this order everywhere (rows of batched outputs, model file).
enum class Output { kOmega = 0, kVx = 1, kVy = 2, kPower = 3 };
constexpr int kNumOutputs = 4;
/// "omega", "vx", "vy", "power".
const char* outputName(int index);

/// Predicted mean outcome of one stride (Section III-A outputs).
struct Prediction {
  double omega;  //!< mean yaw rate [rad/s]
  double vx;     //!< mean forward velocity, body frame [m/s]
  double vy;     //!< mean lateral velocity, body frame [m/s]
  double power;  //!< mean electrical power of the 12 motors [W]
};

/// The controls the model was trained for (Section III-A); closed intervals. The second input is
/// the gait's parameter (GaitCommand::parameter()): DY for the trot, yaw for the turn, lateral for
/// the sidestep; dy_min/dy_max bound it whatever the gait (the model file names it by the gait).
struct ControlDomain {
  double f_min = 2.5;       //!< [Hz]
  double f_max = 4.74;      //!< [Hz]
  double dy_min = -0.12;    //!< the gait's parameter [-, rad, m]
  double dy_max = 0.12;     //!< ...
  Gait gait = Gait::kTrot;  //!< the gait the model predicts
  /// True when f in [f_min, f_max] and dy in [dy_min, dy_max] (NaN is outside).
  bool contains(double f, double dy) const { return f >= f_min && f <= f_max && dy >= dy_min && dy <= dy_max; }
  /// Finite bounds with min < max, and one of the gaits.
  Status validate() const;
  /// One line naming the bounds, e.g. "f in [2.5, 4.74] Hz, dy in [-0.12, 0.12]" or
  /// "turn: f in [2.5, 4.74] Hz, yaw in [-0.3, 0.3]".
  std::string describe() const;
};

/// The control domain of every gait, for the files that span gaits (the collection plan, the
/// training parameters); the defaults are the controller's (llama_controller::kControlDomain).
struct GaitDomains {
  double f_min = 2.5;   //!< [Hz]
  double f_max = 4.74;  //!< [Hz]
  /// [min, max] of each gait's parameter, in Gait order: dy, yaw [rad], lateral [m].
  std::array<std::array<double, 2>, llama_world::kNumGaits> parameter{{{-0.12, 0.12}, {-0.30, 0.30}, {-0.08, 0.08}}};
  /// The domain of @p gait. @pre a known gait
  ControlDomain of(Gait gait) const;
};

/// Which outputs a model of @p gait fits (order of Output). The others the gait does not drive:
/// what they measure is stride-to-stride noise about a constant, so the model predicts their mean
/// over the training data and leaves them out of the fit and of its overall R^2. The trot fits all
/// four; the turn omega and power (its trunk stays put: vx, vy); the sidestep omega, vy and power
/// (its heading and its fore-aft position stay: vx).
std::array<bool, kNumOutputs> fittedOutputs(Gait gait);

/// Coefficient of determination per output and their mean over the fitted outputs ("overall").
struct R2Scores {
  std::array<double, kNumOutputs> per_output{{0.0, 0.0, 0.0, 0.0}};  //!< order of Output
  double overall = 0.0;  //!< mean of per_output over the fitted outputs (fittedOutputs())
};

/// Where a model came from and how well it fits; stored in the model file.
struct ModelMetadata {
  std::string source;       //!< "simulation", "synthetic-provisional", ... (data provenance)
  std::size_t samples = 0;  //!< strides used (after excluding start-up strides)
  std::size_t train_samples = 0;
  std::size_t validation_samples = 0;
  std::size_t test_samples = 0;
  double r2_validation = 0.0;  //!< overall R^2 on the validation split
  R2Scores r2_train, r2_val, r2_test;
  std::string dataset_hash;             //!< datasetHash() of the samples used, "fnv1a64:..."
  std::uint64_t seed = 0;               //!< split and weight-initialisation seed
  std::string training_date;            //!< ISO 8601 UTC, e.g. "2024-05-01T12:00:00Z"
  int epochs = 0;                       //!< LM epochs run
  int best_epoch = 0;                   //!< epoch whose weights were kept (lowest validation error)
  std::string stop_reason;              //!< why training stopped
  std::vector<std::string> data_files;  //!< bag file names the samples came from
};

/// The learned stride model: (f, DY) -> (omega, vx, vy, P) with input/output normalisation.
/// Immutable once built; thread-safe for concurrent const use. predict() and predictBatch() run a
/// plain-array kernel (AVX-512 or AVX2+FMA where the CPU has it) of the same network that network()
/// evaluates with Eigen; both use detail::sigmoid and agree to rounding (~1e-15 relative).
class StrideModel {
 public:
  using Jacobian = Eigen::Matrix<double, kNumOutputs, 2>;

  /// A model with zero weights (predicts the output offsets); mainly for containers.
  StrideModel();
  /// @p input_norm / @p output_norm map raw <-> network units (normalised = (raw - offset) / scale).
  StrideModel(const StrideMlp& network, const Normalization<2>& input_norm,
              const Normalization<kNumOutputs>& output_norm, const ControlDomain& domain, ModelMetadata metadata);

  /// Reads a model file (JSON). On failure @p model is unchanged and the error names the problem
  /// (file, field, expected vs found).
  static Status load(const std::string& file, StrideModel* model);
  /// Same as load() from JSON text; @p origin names the source in error messages.
  static Status parse(const std::string& json_text, const std::string& origin, StrideModel* model);
  /// Writes the model file (JSON, doubles in shortest round-trip form: load(save(m)) == m bit-exact).
  /// Refuses non-finite numbers. Written to FILE.tmp then renamed, so a crash leaves no half file.
  Status save(const std::string& file) const;
  /// The JSON text save() writes.
  std::string toJson() const;

  /// @pre domain().contains(f, dy) (not checked; use predictChecked() for untrusted input).
  Prediction predict(double f, double dy) const;
  /// predict() after checking the domain; out-of-domain controls are refused, never extrapolated.
  Status predictChecked(double f, double dy, Prediction* out) const;
  /// Columns (f, dy) of @p controls -> columns (omega, vx, vy, P) of @p out (resized if needed).
  /// @pre every column inside domain().
  void predictBatch(const Eigen::Ref<const Eigen::Matrix2Xd>& controls, Eigen::Matrix4Xd* out) const;
  /// d(omega, vx, vy, P) / d(f, dy) in raw units at (f, dy). @pre domain().contains(f, dy).
  Jacobian jacobian(double f, double dy) const;

  const ControlDomain& domain() const { return domain_; }
  const ModelMetadata& metadata() const { return metadata_; }
  const StrideMlp& network() const { return network_; }
  const Normalization<2>& inputNormalization() const { return input_norm_; }
  const Normalization<kNumOutputs>& outputNormalization() const { return output_norm_; }

 private:
  StrideMlp network_;
  Normalization<2> input_norm_;
  Normalization<kNumOutputs> output_norm_;
  ControlDomain domain_;
  ModelMetadata metadata_;
  // The hot path: the same network as plain arrays, evaluated by the fastest kernel of this CPU.
  detail::PackedStrideMlp packed_;
  detail::PredictKernel kernel_;
};

namespace detail {
/// The network and normalisation in the prediction kernels' layout.
PackedStrideMlp packStrideMlp(const StrideMlp& network, const Normalization<2>& input_norm,
                              const Normalization<kNumOutputs>& output_norm);
}  // namespace detail

/// The installed default model: <share>/stride_model/models/default.json.
std::string defaultModelFile();
/// The installed model of @p gait: defaultModelFile() for the trot, models/turn.json, models/sidestep.json.
std::string defaultModelFile(Gait gait);

}  // namespace stride_model

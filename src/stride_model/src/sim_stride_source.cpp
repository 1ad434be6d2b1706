#include "stride_model/sim_stride_source.h"

namespace stride_model {

// llama_bullet_sim offers no headless run-with-stride-callback API yet; the simulator
// integration replaces this body with a StrideSource that drives it.
Status makeSimulatorStrideSource(std::unique_ptr<StrideSource>* /*source*/) {
  return Status::failure(
      "simulator not available yet: stride_model is not linked against a headless llama_bullet_sim "
      "stride API (use --source synthetic for the provisional synthetic data set)");
}

}  // namespace stride_model

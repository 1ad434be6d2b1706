#pragma once

#include <functional>
#include <memory>
#include <string>

#include "llama_description/params.h"
#include "stride_model/run_plan.h"
#include "stride_model/stride_sample.h"

namespace stride_model {

using llama_description::Status;

/// Receives each finished stride; a failure (e.g. a full disk) makes the source stop the run.
using StrideSink = std::function<Status(const StrideRecord&)>;

/// Something that produces strides for a run plan entry: the headless simulator with the trot
/// controller (to be provided by the simulator integration) or the synthetic relation.
/// One instance is used by one thread at a time; collect creates one per worker.
class StrideSource {
 public:
  virtual ~StrideSource() = default;
  /// Runs @p spec from a standing start and hands every stride, in order, to @p sink
  /// (start-up strides included, flagged). Returns the first error of the run or of the sink.
  virtual Status run(const RunSpec& spec, const StrideSink& sink) = 0;
  /// Provenance written into the data set and the model metadata, e.g. "simulation".
  virtual std::string source() const = 0;
};

/// Creates one source per worker thread, or fails with a reason.
using StrideSourceFactory = std::function<Status(std::unique_ptr<StrideSource>*)>;

}  // namespace stride_model
